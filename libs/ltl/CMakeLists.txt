ltlmp_add_library(ltl
  SOURCES src/formula.cpp src/parse.cpp src/print.cpp src/nnf.cpp src/task_file.cpp
  PRIVATE_DEPS $<BUILD_INTERFACE:ltlmp_detail>)
