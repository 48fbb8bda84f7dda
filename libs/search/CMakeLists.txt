# Header-only: the engine is a template over the graph, heuristic and priority.
ltlmp_add_library(search PUBLIC_DEPS Boost::headers)
