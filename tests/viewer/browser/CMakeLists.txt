# The viewer's pages in headless chromium (label viewer; not unit, so the
# ASan preset leaves them out). Chromium is found at run time: without it the
# cases print "skipped: chromium not found" and CTest reports them skipped.
add_executable(test_viewer_browser browser_test.cpp cdp.cpp)
target_link_libraries(test_viewer_browser PRIVATE ltlmp::motion ltlmp::planner ltlmp::scene ltlmp::viewer
                      nlohmann_json::nlohmann_json Catch2::Catch2WithMain ltlmp_warnings ltlmp_sanitizers)
target_include_directories(test_viewer_browser PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(test_viewer_browser PRIVATE
  LTLMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LTLMP_BINARY_DIR="${PROJECT_BINARY_DIR}"
  LTLMP_EXE="$<TARGET_FILE:ltlmp>")
add_dependencies(test_viewer_browser ltlmp)
catch_discover_tests(test_viewer_browser TEST_PREFIX "test_viewer_browser: " DISCOVERY_TIMEOUT 60 EXTRA_ARGS --warn NoTests
                     PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: chromium not found" TIMEOUT 300)
set_property(DIRECTORY APPEND PROPERTY LABELS viewer browser)
