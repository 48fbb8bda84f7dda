# One executable, `ltlmp`; each subcommand lives in its own cmd_*.cpp and
# registers itself (see command.hpp), so adding a subcommand touches no other
# file.
file(GLOB LTLMP_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ltlmp/cmd_*.cpp)
find_package(CLI11 REQUIRED)
# `view` and `--html` need ltlmp::viewer (LTLMP_BUILD_VIEWER).
set(have_viewer 0)
if(TARGET ltlmp::viewer)
  set(have_viewer 1)
else()
  list(FILTER LTLMP_COMMAND_SOURCES EXCLUDE REGEX "cmd_view\\.cpp$")
endif()
add_executable(ltlmp ltlmp/main.cpp ltlmp/command.cpp ltlmp/task_input.cpp ltlmp/html_output.cpp ltlmp/plan_input.cpp
               ltlmp/output.cpp ltlmp/interrupt.cpp
               ${LTLMP_COMMAND_SOURCES})
target_compile_definitions(ltlmp PRIVATE LTLMP_HAVE_VIEWER=${have_viewer})
# Unity batches (LTLMP_UNITY): the commands share CLI11 and the libraries' headers.
set_target_properties(ltlmp PROPERTIES UNITY_BUILD ${LTLMP_UNITY} UNITY_BUILD_BATCH_SIZE ${LTLMP_UNITY_BATCH})
target_link_libraries(ltlmp PRIVATE ltlmp_warnings ltlmp_sanitizers CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json)
foreach(lib IN LISTS LTLMP_LIBRARIES)
  if(TARGET ltlmp::${lib})
    target_link_libraries(ltlmp PRIVATE ltlmp::${lib})
  endif()
endforeach()
install(TARGETS ltlmp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
