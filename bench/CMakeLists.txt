find_package(benchmark REQUIRED)

# ltlmp_add_bench(NAME SOURCES src... LIBS lib...)
function(ltlmp_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark_main
                        ltlmp_warnings ltlmp_sanitizers)
  target_compile_definitions(${name} PRIVATE LTLMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

foreach(dir IN LISTS LTLMP_LIBRARIES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
