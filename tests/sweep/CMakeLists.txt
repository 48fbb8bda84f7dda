file(GLOB LTLMP_SWEEP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
ltlmp_add_test(test_sweep LABELS sweep SOURCES ${LTLMP_SWEEP_TESTS}
               LIBS ltlmp::sweep nlohmann_json::nlohmann_json SQLite::SQLite3)
# The *_cli_test.cpp cases run the real executable.
add_dependencies(test_sweep ltlmp)
target_compile_definitions(test_sweep PRIVATE LTLMP_EXE="$<TARGET_FILE:ltlmp>")
