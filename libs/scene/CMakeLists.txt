ltlmp_add_library(scene
  SOURCES src/scenario.cpp src/load.cpp src/relevance.cpp
  PUBLIC_DEPS ltlmp::ltl
  PRIVATE_DEPS yaml-cpp Boost::headers $<BUILD_INTERFACE:ltlmp_detail>)
