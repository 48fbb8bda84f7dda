file(GLOB LTLMP_PLANNER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
ltlmp_add_test(test_planner LABELS planner SOURCES ${LTLMP_PLANNER_TESTS}
               LIBS ltlmp::planner nlohmann_json::nlohmann_json)
# The *_cli_test.cpp cases run the real executable.
add_dependencies(test_planner ltlmp)
target_compile_definitions(test_planner PRIVATE LTLMP_EXE="$<TARGET_FILE:ltlmp>")
