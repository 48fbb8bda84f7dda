// package://, file:// and relative resource paths (docs/robots.md).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "ltlmp/motion/errors.hpp"
#include "ltlmp/motion/resources.hpp"
#include "ltlmp/motion/robot_model.hpp"

using namespace ltlmp::motion;
namespace fs = std::filesystem;

namespace {
// A fresh folder per test case (CTest runs cases in parallel).
fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ltlmp_resources_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
void touch(const fs::path& p, const std::string& text = "x") {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}
}  // namespace

TEST_CASE("package URIs resolve through the scenario's packages, search folders and package.xml", "[resources]") {
  const fs::path d = scratch("pkg");
  touch(d / "a" / "robo" / "meshes" / "l.stl");
  touch(d / "b" / "other_name" / "package.xml", "<package><name> robo2 </name></package>");
  touch(d / "b" / "other_name" / "m.stl");
  touch(d / "c" / "package.xml", "<package>\n  <name>robo3</name>\n</package>");
  touch(d / "c" / "x" / "y.obj");
  const fs::path urdf = d / "desc" / "r.urdf";
  touch(urdf);

  PackagePaths p;
  p.search = {d / "a", d / "b", d / "c"};
  CHECK(resolve_resource("package://robo/meshes/l.stl", urdf, p) == d / "a" / "robo" / "meshes" / "l.stl");
  CHECK(resolve_resource("package://robo2/m.stl", urdf, p) == d / "b" / "other_name" / "m.stl");
  CHECK(resolve_resource("package://robo3/x/y.obj", urdf, p) == d / "c" / "x" / "y.obj");
  // An explicit package folder wins and is relative to the file naming it.
  touch(d / "desc" / "mine" / "meshes" / "l.stl");
  p.packages["robo"] = "mine";
  CHECK(resolve_resource("package://robo/meshes/l.stl", urdf, p) == d / "desc" / "mine" / "meshes" / "l.stl");

  // Plain and file:// paths.
  touch(d / "desc" / "meshes" / "rel.stl");
  CHECK(resolve_resource("meshes/rel.stl", urdf, p) == d / "desc" / "meshes" / "rel.stl");
  CHECK(resolve_resource("file://" + (d / "a" / "robo" / "meshes" / "l.stl").string(), urdf, p) ==
        d / "a" / "robo" / "meshes" / "l.stl");
  fs::remove_all(d);
}

TEST_CASE("unresolvable resources name the URI and every place looked in", "[resources]") {
  const fs::path d = scratch("bad");
  touch(d / "a" / "robo" / "meshes" / "l.stl");
  const fs::path urdf = d / "r.urdf";
  PackagePaths p;
  p.search = {d / "a", d / "nowhere"};
  REQUIRE_THROWS_WITH(resolve_resource("package://robo/meshes/missing.stl", urdf, p),
                      Catch::Contains("package://robo/meshes/missing.stl") && Catch::Contains("file not found") &&
                          Catch::Contains((d / "a" / "robo" / "meshes" / "missing.stl").string()));
  REQUIRE_THROWS_WITH(resolve_resource("package://ghost/x.stl", urdf, p),
                      Catch::Contains("unknown package 'ghost'") && Catch::Contains((d / "a").string()) &&
                          Catch::Contains((d / "nowhere").string()));
  REQUIRE_THROWS_WITH(resolve_resource("package://ghost/x.stl", urdf, PackagePaths{}),
                      Catch::Contains("--package-path") && Catch::Contains("ROS_PACKAGE_PATH"));
  REQUIRE_THROWS_WITH(resolve_resource("meshes/none.stl", urdf, p),
                      Catch::Contains((d / "meshes" / "none.stl").string()));
  REQUIRE_THROWS_AS(resolve_resource("package:///x.stl", urdf, p), GeometryError);
  fs::remove_all(d);
}

TEST_CASE("ROS_PACKAGE_PATH entries are search folders", "[resources]") {
  const fs::path d = scratch("ros");
  touch(d / "one" / "robo" / "f.stl");
  ::setenv("ROS_PACKAGE_PATH", ((d / "zero").string() + "::" + (d / "one").string()).c_str(), 1);
  PackagePaths p;
  p.add_ros_package_path();
  ::unsetenv("ROS_PACKAGE_PATH");
  REQUIRE(p.search.size() == 2);
  CHECK(resolve_resource("package://robo/f.stl", d / "r.urdf", p) == d / "one" / "robo" / "f.stl");
  fs::remove_all(d);
}

TEST_CASE("URDFs as published: a slash too many after package:// is read, with a warning, no link is an error",
          "[resources]") {
  const fs::path d = scratch("published");
  touch(d / "pkgs" / "robo" / "meshes" / "l.stl");
  PackagePaths p;
  p.search = {d / "pkgs"};
  const fs::path urdf = d / "r.urdf";
  // example-robot-data's talos_full_v2.urdf writes package:///example-robot-data/...,
  // which Pinocchio reads as package://example-robot-data/...
  CHECK(resolve_resource("package:///robo/meshes/l.stl", urdf, p) == d / "pkgs" / "robo" / "meshes" / "l.stl");
  touch(urdf, R"(<robot name="r"><link name="base"/>
  <link name="arm"><collision><geometry><mesh filename="package:///robo/meshes/l.stl"/></geometry></collision></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>)");
  const UrdfInfo info = RobotModel::inspect(urdf);
  CHECK(info.warnings == std::vector<std::string>{urdf.string() + ": link 'arm': <mesh filename='package:///robo/meshes/"
                                                                 "l.stl'>: no package name after 'package://'; read as "
                                                                 "'package://robo/meshes/l.stl' (as Pinocchio reads it)"});
  // An empty xacro wrapper (example-robot-data's ur3.urdf) holds no robot.
  touch(d / "empty.urdf", "<?xml version=\"1.0\"?>\n<robot xmlns:xacro=\"http://wiki.ros.org/xacro\">\n</robot>\n");
  REQUIRE_THROWS_WITH(RobotModel::inspect(d / "empty.urdf"),
                      "robot URDF '" + (d / "empty.urdf").string() + "' defines no <link>: there is no robot in it");
  fs::remove_all(d);
}
