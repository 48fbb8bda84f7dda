# The synergistic layer (thesis Ch. 4): guides -> motion queries -> plans,
# the front door (request.hpp) and the plans' validation; the plan file's
# format is ltlmp::plan_file. Sources are globbed: one idea per file.
file(GLOB LTLMP_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
ltlmp_add_library(planner
  SOURCES ${LTLMP_PLANNER_SOURCES}
  PUBLIC_DEPS ltlmp::plan_file ltlmp::product ltlmp::motion ltlmp::scene ltlmp::abstraction ltlmp::automaton
  PRIVATE_DEPS nlohmann_json::nlohmann_json fmt::fmt)
