ltlmp_add_bench(bench_motion SOURCES bench_motion.cpp LIBS ltlmp::motion)
