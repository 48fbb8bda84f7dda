# Thesis Table 5.1 end to end with motions is a sweep now (bench/sweep/table51.yaml,
# `ltlmp sweep`, docs/benchmarking.md); bench/plot/table51_e2e.py reads its records.

# One planner::task_plan call, the C++ baseline of the Python overhead bench
# (bench/python/overhead.py, docs/python.md).
ltlmp_add_bench(bench_task_plan_call SOURCES bench_task_plan_call.cpp LIBS ltlmp::planner ltlmp::scene)
