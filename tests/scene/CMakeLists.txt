ltlmp_add_test(test_scene LABELS scene SOURCES test_scene.cpp LIBS ltlmp::scene)
