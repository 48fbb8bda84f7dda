# `ltlmp scene init` (docs/scene-init.md): a scenario written for a robot
# description. Above the motion layer and the planner (it checks that its
# tasks have guides); one idea per file.
file(GLOB LTLMP_SCENEINIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
ltlmp_add_library(sceneinit
  SOURCES ${LTLMP_SCENEINIT_SOURCES}
  PUBLIC_DEPS ltlmp::motion
  PRIVATE_DEPS ltlmp::planner ltlmp::scene Eigen3::Eigen fmt::fmt)
