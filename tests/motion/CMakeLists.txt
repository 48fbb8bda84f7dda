find_package(urdfdom REQUIRED)
ltlmp_add_test(test_motion LABELS motion
  SOURCES test_kinematics.cpp test_world.cpp test_collision.cpp test_backends.cpp test_roadmap.cpp
    test_mesh.cpp test_mesh_scene.cpp test_srdf.cpp test_resources.cpp test_robots.cpp test_arms.cpp test_continuous.cpp test_reach.cpp
    test_reach_map.cpp test_spheres.cpp test_sphere_scene.cpp test_point_cloud.cpp
  LIBS ltlmp::motion urdfdom::urdfdom_model)
