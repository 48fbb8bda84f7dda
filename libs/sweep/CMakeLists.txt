# Benchmark sweeps (docs/benchmarking.md): sweep files expanded into runs and
# shards, the runs executed in-process, one fsync'd JSON record per run,
# shards merged and checked, OMPL benchmark logs and Planner Arena's SQLite
# database. Above planner/: it only composes what the planner offers.
file(GLOB LTLMP_SWEEP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
ltlmp_add_library(sweep
  SOURCES ${LTLMP_SWEEP_SOURCES}
  PUBLIC_DEPS ltlmp::planner nlohmann_json::nlohmann_json
  PRIVATE_DEPS ltlmp::motion ltlmp::scene yaml-cpp fmt::fmt SQLite::SQLite3 $<BUILD_INTERFACE:ltlmp_detail>)
target_compile_definitions(ltlmp_sweep PRIVATE LTLMP_VERSION="${PROJECT_VERSION}")
# The git revision records carry (provenance.hpp), refreshed at every build;
# the header is rewritten only when the revision changes.
set(ltlmp_revision_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(ltlmp_sweep_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${ltlmp_revision_dir}/revision.hpp
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/LtlmpRevision.cmake
  BYPRODUCTS ${ltlmp_revision_dir}/revision.hpp
  COMMENT "ltlmp's git revision for sweep records" VERBATIM)
add_dependencies(ltlmp_sweep ltlmp_sweep_revision)
target_include_directories(ltlmp_sweep PRIVATE $<BUILD_INTERFACE:${ltlmp_revision_dir}>)
