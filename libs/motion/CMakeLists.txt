# ltlmp::motion — robot models (URDF), FCL collision world, IK pre-images and
# the motion backends (OMPL and a scripted one). OMPL, FCL and urdfdom stay
# private: no public header names their types.
find_package(ompl REQUIRED)
find_package(fcl REQUIRED)
find_package(octomap REQUIRED)  # point-cloud obstacles: FCL's octrees are octomap's
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)     # mesh files: STL, Collada, OBJ
find_package(Qhull REQUIRED)      # convex hulls of meshes (reentrant qhull_r)
find_package(tinyxml2 REQUIRED)   # SRDF

# OMPL 1.5.2 exports variables only, and appends libboost_{serialization,
# filesystem,system}.so by absolute path (and ode) although libompl.so already
# links what it needs; those .so links exist only with extra -dev packages, so
# we keep OMPL's own library alone (docs: deps.md).
# Its headers come in as SYSTEM includes (private to ltlmp_motion) so that
# their warnings do not fail our -Werror build.
if(TARGET ompl::ompl)
  set(LTLMP_OMPL_LINK ompl::ompl)
else()
  set(LTLMP_OMPL_LIBS ${OMPL_LIBRARIES})
  list(FILTER LTLMP_OMPL_LIBS INCLUDE REGEX "libompl[^/]*$")
  # Exported (libraries only) so that a static ltlmp_motion links when installed.
  add_library(ltlmp_ompl INTERFACE)
  target_link_libraries(ltlmp_ompl INTERFACE ${LTLMP_OMPL_LIBS})
  install(TARGETS ltlmp_ompl EXPORT ltlmpTargets)
  set(LTLMP_OMPL_LINK ltlmp_ompl)
endif()

ltlmp_add_library(motion
  SOURCES
    src/resources.cpp
    src/mesh.cpp
    src/srdf.cpp
    src/planning_group.cpp
    src/robot_model.cpp
    src/urdf_tree.cpp
    src/ik.cpp
    src/shapes.cpp
    src/spheres.cpp
    src/sphere_scene.cpp
    src/point_cloud.cpp
    src/depth_camera.cpp
    src/world.cpp
    src/world_reader.cpp
    src/grasps.cpp
    src/gripper.cpp
    src/effector.cpp
    src/preimages.cpp
    src/reach.cpp
    src/reach_map.cpp
    src/collision.cpp
    src/controller.cpp
    src/ompl_backend.cpp
    src/scripted_backend.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS ${LTLMP_OMPL_LINK} fcl octomap urdfdom::urdfdom_model yaml-cpp assimp::assimp Qhull::qhull_r
               tinyxml2::tinyxml2 fmt::fmt nlohmann_json::nlohmann_json $<BUILD_INTERFACE:ltlmp_detail>)
if(NOT TARGET ompl::ompl)
  target_include_directories(ltlmp_motion SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
endif()
# The sphere checks' loops take square roots: without errno to set, GCC
# vectorizes them (docs/spheres.md "Checks").
set_source_files_properties(src/sphere_scene.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
