ltlmp_add_library(abstraction
  SOURCES src/packing.cpp src/manipulation.cpp src/naive.cpp
  PUBLIC_DEPS ltlmp::scene ltlmp::search)
