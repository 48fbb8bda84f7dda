ltlmp_add_test(test_bgl LABELS bgl SOURCES test_bgl.cpp LIBS ltlmp::bgl ltlmp::product)
