ltlmp_add_bench(bench_automaton SOURCES bench_automaton.cpp LIBS ltlmp::automaton)
