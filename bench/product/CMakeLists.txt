# Task-planning columns of thesis Tables 5.1 and 5.2 (docs/results.md).
ltlmp_add_bench(bench_task_planning SOURCES bench_task_planning.cpp LIBS ltlmp::product)
