# Thesis Table 5.1 end to end, with motions: a driver (not a google-benchmark
# suite: each run is a whole planning problem with its own seed) that writes
# one JSON line per run; bench/plot/table51_e2e.py turns them into the table
# of docs/results.md.
add_executable(table51_e2e table51_e2e.cpp)
target_link_libraries(table51_e2e PRIVATE ltlmp::planner ltlmp::motion ltlmp::scene nlohmann_json::nlohmann_json
                      fmt::fmt ltlmp_warnings ltlmp_sanitizers)
target_compile_definitions(table51_e2e PRIVATE LTLMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# One planner::task_plan call, the C++ baseline of the Python overhead bench
# (bench/python/overhead.py, docs/python.md).
ltlmp_add_bench(bench_task_plan_call SOURCES bench_task_plan_call.cpp LIBS ltlmp::planner ltlmp::scene)
