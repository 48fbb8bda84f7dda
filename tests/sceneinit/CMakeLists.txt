file(GLOB LTLMP_SCENEINIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
ltlmp_add_test(test_sceneinit LABELS sceneinit SOURCES ${LTLMP_SCENEINIT_TESTS}
               LIBS ltlmp::sceneinit ltlmp::motion ltlmp::planner nlohmann_json::nlohmann_json)
# The *_cli_test.cpp cases run the real executable.
add_dependencies(test_sceneinit ltlmp)
target_compile_definitions(test_sceneinit PRIVATE LTLMP_EXE="$<TARGET_FILE:ltlmp>")
