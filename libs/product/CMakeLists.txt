# Mostly templates over the abstraction. find_guide() is compiled here for
# the manipulation abstraction at every node width and the naive and
# multi-arm ones at four (dispatch.hpp; one file each: they build in
# parallel), so that the CLI and the planner do not instantiate the searches.
ltlmp_add_library(product
  SOURCES src/dispatch.cpp src/schedule.cpp src/task_tables.cpp src/carry_tables.cpp
          src/guide_manipulation_w1.cpp src/guide_manipulation_w2.cpp
          src/guide_manipulation_w3.cpp src/guide_manipulation_w4.cpp
          src/guide_manipulation_w8.cpp src/guide_manipulation_w16.cpp
          src/guide_naive_w1.cpp src/guide_naive_w2.cpp src/guide_naive_w4.cpp
          src/guide_naive_w16.cpp
          src/guide_multi_w1.cpp src/guide_multi_w2.cpp src/guide_multi_w4.cpp src/guide_multi_w16.cpp
  PUBLIC_DEPS ltlmp::abstraction ltlmp::automaton ltlmp::search ltlmp::bgl)
