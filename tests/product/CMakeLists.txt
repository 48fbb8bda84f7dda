ltlmp_add_test(test_product LABELS product
  SOURCES test_product.cpp test_admissible.cpp test_anchor.cpp
  LIBS ltlmp::product)
