find_package(Catch2 2.13 REQUIRED)
include(Catch)

# ltlmp_add_test(NAME LABELS label... SOURCES src... LIBS lib...)
#
# One Catch2 executable; each TEST_CASE becomes a CTest test carrying the
# given labels plus "unit" (the set the asan preset runs), so that
# `ctest -L automaton` runs one module's tests alone.
function(ltlmp_add_test name)
  cmake_parse_arguments(ARG "" "" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} Catch2::Catch2WithMain
                        ltlmp_warnings ltlmp_sanitizers)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)
  # Unity batches (LTLMP_UNITY): Catch2 v2 is one 17,000-line header that
  # every test file parses, beside fmt and the libraries' headers. Helpers
  # in a test file's anonymous namespace share a batch with the others':
  # give them names of their own.
  set_target_properties(${name} PROPERTIES UNITY_BUILD ${LTLMP_UNITY} UNITY_BUILD_BATCH_SIZE ${LTLMP_UNITY_BATCH})
  target_compile_definitions(${name} PRIVATE
    LTLMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LTLMP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # Seed sweeps (statistical claims) are measured in the release build; the
  # sanitizer build runs a few seeds of each, for memory errors.
  if(LTLMP_SANITIZE)
    target_compile_definitions(${name} PRIVATE LTLMP_SANITIZED=1)
  endif()
  # --warn NoTests: a test whose name Catch2 cannot match as a filter (a ';'
  # splits it in CTest) fails instead of passing with no test run.
  catch_discover_tests(${name} TEST_PREFIX "${name}: " DISCOVERY_TIMEOUT 60 EXTRA_ARGS --warn NoTests)
  # Catch2 v2's catch_discover_tests flattens a list-valued property, so the
  # labels go on the calling directory, whose tests all inherit them.
  set_property(DIRECTORY APPEND PROPERTY LABELS unit ${ARG_LABELS})
endfunction()

# One directory per library (and one for the CLI); a directory that does not
# exist yet is skipped.
set(LTLMP_TEST_DIRS "" CACHE STRING "Build only these test directories (default: all)")
set(test_dirs ${LTLMP_LIBRARIES} cli install sweep_shell fuzz concurrency)
if(LTLMP_TEST_DIRS)
  set(test_dirs ${LTLMP_TEST_DIRS})
endif()
foreach(dir IN LISTS test_dirs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
