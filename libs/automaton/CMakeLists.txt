ltlmp_add_library(automaton
  SOURCES src/dfa.cpp src/dd.cpp src/progression.cpp src/translate.cpp src/minimize.cpp
          src/hoa_write.cpp src/dot_write.cpp src/hoa_read.cpp
  PUBLIC_DEPS ltlmp::ltl)
