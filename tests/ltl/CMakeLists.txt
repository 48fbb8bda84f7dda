ltlmp_add_test(test_ltl LABELS ltl
  SOURCES test_parse.cpp test_formula.cpp test_diagnostics.cpp test_semantics.cpp
  LIBS ltlmp::ltl)
# ltlmp_add_test's LABELS do not reach the discovered tests yet (Catch2 v2's
# catch_discover_tests splits a list-valued property); label the directory.
set_property(DIRECTORY APPEND PROPERTY LABELS unit ltl)
