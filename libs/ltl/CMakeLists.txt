ltlmp_add_library(ltl
  SOURCES src/formula.cpp src/parse.cpp src/print.cpp src/nnf.cpp src/task_file.cpp)
