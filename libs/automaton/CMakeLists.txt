ltlmp_add_library(automaton
  SOURCES src/dfa.cpp
  PUBLIC_DEPS ltlmp::ltl)
