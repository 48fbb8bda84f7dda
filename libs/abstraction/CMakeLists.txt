ltlmp_add_library(abstraction
  SOURCES src/packing.cpp src/manipulation.cpp src/naive.cpp src/multi_arm.cpp
  PUBLIC_DEPS ltlmp::scene ltlmp::search)
