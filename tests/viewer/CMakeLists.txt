# ltlmp::viewer: the replay data (unit) and, in browser/, the page in a real
# headless chromium (label viewer, not unit: the ASan preset skips it).
add_subdirectory(browser)
file(GLOB LTLMP_VIEWER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
ltlmp_add_test(test_viewer LABELS viewer SOURCES ${LTLMP_VIEWER_TESTS}
               LIBS ltlmp::viewer nlohmann_json::nlohmann_json)
# mesh_test.cpp tests the library's internal base64 encoder (src/base64.hpp).
target_include_directories(test_viewer PRIVATE ${PROJECT_SOURCE_DIR}/libs/viewer/src)
add_dependencies(test_viewer ltlmp)
target_compile_definitions(test_viewer PRIVATE LTLMP_EXE="$<TARGET_FILE:ltlmp>")
