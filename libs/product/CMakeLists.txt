# Header-only: the product is a template over the abstraction.
ltlmp_add_library(product PUBLIC_DEPS ltlmp::abstraction ltlmp::automaton ltlmp::search)
