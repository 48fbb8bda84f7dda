# Small programs to copy (docs/extending.md): each builds against an
# installed ltlmp with find_package and links only the modules it uses.
# tests/install builds and runs them in CI (ctest -L install).
#
#   cmake -S docs/examples -B build/examples -DCMAKE_PREFIX_PATH=/your/prefix && cmake --build build/examples
cmake_minimum_required(VERSION 3.22)
project(ltlmp_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(ltlmp REQUIRED)

# LTL -> DFA alone: translate, step a word, accept.
add_executable(automaton_alone automaton_alone.cpp)
target_link_libraries(automaton_alone PRIVATE ltlmp::automaton)

# A search strategy of one's own (beam search) on the product.
add_executable(beam_search beam_search.cpp)
target_link_libraries(beam_search PRIVATE ltlmp::product ltlmp::scene)

# A heuristic of one's own, in A* on the product.
add_executable(custom_heuristic custom_heuristic.cpp)
target_link_libraries(custom_heuristic PRIVATE ltlmp::product ltlmp::scene)

# A motion backend of one's own (straight lines only) in the synergistic loop.
add_executable(straight_line_backend straight_line_backend.cpp)
target_link_libraries(straight_line_backend PRIVATE ltlmp::planner ltlmp::motion)
