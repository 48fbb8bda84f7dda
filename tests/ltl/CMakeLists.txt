ltlmp_add_test(test_ltl LABELS ltl
  SOURCES test_parse.cpp test_formula.cpp test_diagnostics.cpp test_semantics.cpp
          test_task_file.cpp
  LIBS ltlmp::ltl)
