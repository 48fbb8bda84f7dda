# Third-party packages, found once for the build tree and again (through
# ltlmpConfig.cmake) by projects that use an installed ltlmp. find_package
# only: nothing is downloaded.
include(CMakeFindDependencyMacro)
find_dependency(fmt)
find_dependency(nlohmann_json 3.10)
find_dependency(Eigen3 3.3 NO_MODULE)
find_dependency(yaml-cpp)
find_dependency(Boost 1.74)
# ltlmp::motion links FCL, urdfdom and OMPL privately; a static
# libltlmp_motion still needs them at link time (OMPL comes in through the
# exported ltlmp::ltlmp_ompl, which names its libraries by path).
find_dependency(fcl)
find_dependency(urdfdom)
find_dependency(assimp)
find_dependency(Qhull)
find_dependency(tinyxml2)
# ltlmp::sweep writes Planner Arena's database with SQLite (privately).
find_dependency(SQLite3)
