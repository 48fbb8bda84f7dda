# Header-only: Boost.Graph's view of any search::ImplicitGraph, and BGL's A*
# and Dijkstra run on it (the `bgl-astar` and `bgl-dijkstra` strategies).
ltlmp_add_library(bgl PUBLIC_DEPS ltlmp::search Boost::headers)
