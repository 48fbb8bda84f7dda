cmake_minimum_required(VERSION 3.22)
project(ltlmp_consumer LANGUAGES CXX)
find_package(ltlmp REQUIRED)
# One module alone, as people embed it.
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ltlmp::automaton)
# Every other module, so that each installed target links.
add_executable(consumer_all all_modules.cpp)
target_link_libraries(consumer_all PRIVATE ltlmp::scene ltlmp::abstraction ltlmp::product ltlmp::bgl
                      ltlmp::search ltlmp::motion ltlmp::planner ltlmp::viewer)
