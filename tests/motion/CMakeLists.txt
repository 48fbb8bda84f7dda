ltlmp_add_test(test_motion LABELS motion
  SOURCES test_kinematics.cpp test_world.cpp test_collision.cpp test_backends.cpp test_roadmap.cpp
  LIBS ltlmp::motion)
