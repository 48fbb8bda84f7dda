# libFuzzer targets, one per reader (docs/reliability.md). Built by the
# `fuzz` preset with clang: our libraries get -fsanitize=fuzzer-no-link (the
# coverage that guides the fuzzer) with ASan and UBSan through
# ltlmp_sanitizers, each target links libFuzzer's main.
#
# The targets read only: the planner's plan file, validation and task
# translation, and the sweep file reader, are compiled here on their own,
# without the planner's search
# (the product's find_guide instantiations are minutes of compilation that
# no reader reaches), so `cmake --build --preset fuzz` builds what the
# targets need and nothing else.
set(planner_src ${PROJECT_SOURCE_DIR}/libs/planner/src)
add_library(ltlmp_fuzz_planner STATIC
  ${PROJECT_SOURCE_DIR}/libs/plan_file/src/plan_file.cpp ${planner_src}/validate.cpp ${planner_src}/validate_arms.cpp ${planner_src}/validate_motion.cpp
  ${planner_src}/validate_arm_motions.cpp
  ${planner_src}/task_dfa.cpp ${PROJECT_SOURCE_DIR}/libs/product/src/schedule.cpp
  ${PROJECT_SOURCE_DIR}/libs/sweep/src/sweep_file.cpp)
target_include_directories(ltlmp_fuzz_planner PUBLIC ${PROJECT_SOURCE_DIR}/libs/planner/include
                           ${PROJECT_SOURCE_DIR}/libs/plan_file/include
                           ${PROJECT_SOURCE_DIR}/libs/product/include ${PROJECT_SOURCE_DIR}/libs/sweep/include
                           ${PROJECT_SOURCE_DIR}/libs/detail/include)
target_link_libraries(ltlmp_fuzz_planner PUBLIC ltlmp::motion ltlmp::scene ltlmp::abstraction ltlmp::automaton
                      ltlmp::search ltlmp::bgl PRIVATE ltlmp_warnings ltlmp_sanitizers nlohmann_json::nlohmann_json
                      fmt::fmt yaml-cpp)

set(LTLMP_FUZZ_TARGETS formula hoa scenario geometry urdf srdf mesh cloud plan sweep)
set(LTLMP_FUZZ_TARGETS ${LTLMP_FUZZ_TARGETS} PARENT_SCOPE)
add_custom_target(ltlmp_fuzzers)
foreach(t IN LISTS LTLMP_FUZZ_TARGETS)
  add_executable(fuzz_${t} targets/${t}.cpp)
  target_compile_definitions(fuzz_${t} PRIVATE LTLMP_FUZZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(fuzz_${t} PRIVATE ltlmp_warnings ltlmp_fuzz_planner)
  target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
  add_dependencies(ltlmp_fuzzers fuzz_${t})
endforeach()
