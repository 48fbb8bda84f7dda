ltlmp_add_test(test_search LABELS search SOURCES test_search.cpp LIBS ltlmp::search)
