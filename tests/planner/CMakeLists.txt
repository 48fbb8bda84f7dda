file(GLOB LTLMP_PLANNER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(LTLMP_PLANNER_TESTS)
  ltlmp_add_test(test_planner LABELS planner SOURCES ${LTLMP_PLANNER_TESTS}
                 LIBS ltlmp::planner nlohmann_json::nlohmann_json)
endif()
