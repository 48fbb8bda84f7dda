ltlmp_add_test(test_abstraction LABELS abstraction SOURCES test_abstraction.cpp LIBS ltlmp::abstraction)
