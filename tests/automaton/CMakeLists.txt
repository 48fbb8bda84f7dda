ltlmp_add_test(test_automaton LABELS automaton
  SOURCES known_sizes_test.cpp property_test.cpp io_test.cpp dfa_test.cpp lazy_test.cpp budget_test.cpp
  LIBS ltlmp::automaton)
