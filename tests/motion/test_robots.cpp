// Real robot descriptions (data/robots/example-robot-data: Panda, UR5, PR2,
// Baxter as published): every URDF loads with its SRDF and meshes, planning
// chains come from SRDF groups, hulls contain their meshes in collision
// checks, and every bad description is a GeometryError naming the element.
#include <catch2/catch.hpp>

#include <filesystem>
#include <functional>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <unistd.h>

#include "ltlmp/motion/collision.hpp"
#include "ltlmp/motion/errors.hpp"
#include "ltlmp/motion/mesh.hpp"
#include "ltlmp/motion/planning_group.hpp"
#include "ltlmp/motion/robot_model.hpp"
#include "ltlmp/motion/srdf.hpp"
#include "ltlmp/motion/world.hpp"
#include "support.hpp"

using namespace ltlmp::motion;
using Catch::Contains;
namespace fs = std::filesystem;

namespace {

fs::path robots() { return test::source("data/robots/example-robot-data/robots"); }

PackagePaths example_packages() {
  PackagePaths p;
  p.search.push_back(test::source("data/robots"));
  return p;
}

struct Description {
  const char* urdf;
  const char* srdf;
  std::size_t links, joints, meshes, disabled;
  std::vector<std::pair<std::string, std::size_t>> chains;  // SRDF groups that are planning chains, with their dof
};

}  // namespace

TEST_CASE("robots: every example-robot-data URDF loads with its SRDF and meshes", "[robots]") {
  const std::vector<Description> all = {
      {"panda_description/urdf/panda.urdf", "panda_description/srdf/panda.srdf", 13, 12, 9, 35,
       {{"arm", 7}, {"hand", 1}, {"arm_and_hand", 8}}},
      {"panda_description/urdf/panda_collision.urdf", "panda_description/srdf/panda.srdf", 13, 12, 0, 35,
       {{"arm", 7}, {"hand", 1}, {"arm_and_hand", 8}}},
      {"ur_description/urdf/ur5_robot.urdf", "ur_description/srdf/ur5.srdf", 11, 10, 7, 10, {}},
      {"ur_description/urdf/ur5_gripper.urdf", "ur_description/srdf/ur5_gripper.srdf", 11, 10, 7, 17, {}},
      {"ur_description/urdf/ur5_joint_limited_robot.urdf", "ur_description/srdf/ur5_joint_limited_robot.srdf", 11,
       10, 7, 13, {}},
      {"pr2_description/urdf/pr2.urdf", "pr2_description/srdf/pr2.srdf", 82, 81, 31, 1163,
       {{"left_arm", 7}, {"left_arm_and_torso", 8}, {"right_arm", 7}, {"right_arm_and_torso", 8}, {"head", 2},
        {"torso", 1}}},
      {"pr2_description/urdf/pr2.urdf", "pr2_description/srdf/pr2_manipulation.srdf", 82, 81, 31, 1199,
       {{"left_arm", 7}, {"left_arm_and_torso", 8}, {"right_arm", 7}, {"right_arm_and_torso", 8}, {"head", 2},
        {"torso", 1}}},
      {"baxter_description/urdf/baxter.urdf", "baxter_description/srdf/baxter_manipulation.srdf", 57, 56, 2, 398, {}},
  };
  // Every URDF in the tree is in the list.
  std::set<std::string> listed, found;
  for (const auto& d : all) listed.insert(d.urdf);
  for (const auto& e : fs::recursive_directory_iterator(robots()))
    if (e.path().extension() == ".urdf") found.insert(fs::relative(e.path(), robots()).string());
  CHECK(found == listed);

  const PackagePaths packages = example_packages();
  for (const auto& d : all) {
    INFO(d.urdf << " with " << d.srdf);
    const UrdfInfo info = RobotModel::inspect(robots() / d.urdf);
    CHECK(info.links.size() == d.links);
    CHECK(info.joints.size() == d.joints);
    Srdf srdf = read_srdf(robots() / d.srdf);
    strip_robot_prefix(srdf, info.link_names(), info.joint_names());
    REQUIRE_NOTHROW(check_srdf(srdf, info.link_names(), info.joint_names()));
    CHECK(srdf.disabled.size() == d.disabled);
    // Every mesh resolves through the package and reads with its scale.
    std::size_t meshes = 0;
    for (const auto& l : info.links)
      for (const auto& c : l.collisions)
        if (c.kind == "mesh") {
          const auto m = load_mesh(resolve_resource(c.uri, info.file, packages), c.scale);
          CHECK(m->triangles.size() > 0);
          CHECK(m->hull_triangles.size() >= 4);
          ++meshes;
        }
    CHECK(meshes == d.meshes);
    // Each planning group loads as the chain from the root to its tool,
    // with every other joint frozen and every other link a collision body.
    for (const auto& [group, dof] : d.chains) {
      INFO("group " << group);
      const PlanningChain c = planning_chain(srdf, info, group);
      RobotLoadOptions ro;
      ro.packages = packages;
      ro.group_joints = c.joints;
      const RobotModel m = RobotModel::load(robots() / d.urdf, info.root, c.tool, ro);
      CHECK(m.dof() == dof);
      std::size_t with_geometry = 0;
      for (const auto& l : info.links) with_geometry += l.collisions.empty() ? 0 : 1;
      CHECK(m.bodies().size() == with_geometry);
    }
  }
}

TEST_CASE("robots: Panda's hulls are checked where its meshes are (hull-free implies mesh-free)", "[robots]") {
  LoadOptions lo;
  lo.compute_images = false;
  const auto w = load_world(test::source("data/scenarios/panda_table.yaml"), lo);
  REQUIRE(w->robot.dof() == 7);
  REQUIRE(w->collision == MeshCheck::convex);
  CHECK(w->robot.tool_link() == "panda_hand_tcp");
  CollisionScene convex(*w, 0.0, MeshCheck::convex), exact(*w, 0.0, MeshCheck::exact);
  std::mt19937_64 rng(7);
  std::size_t exact_hits = 0, convex_hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const auto q = test::random_configuration(w->robot, rng);
    const bool e = exact.in_collision(q), c = convex.in_collision(q);
    exact_hits += e;
    convex_hits += c;
    if (e) CHECK(c);
  }
  CHECK(exact_hits > 100);  // the table, the wall and the arm itself are met often
  CHECK(convex_hits >= exact_hits);
}

TEST_CASE("robots: Panda's fingers come from its description", "[robots]") {
  LoadOptions lo;
  lo.compute_images = false;
  const auto w = load_world(test::source("data/scenarios/panda_table.yaml"), lo);
  REQUIRE(w->fingers);
  // SRDF state `default`: panda_finger_joint1 = 0.001 (joint2 mimics it),
  // the rubber tips' inner faces meet at q = 0; both open to 0.04.
  // (the tips reach 0.02 mm past the hand's axis: 2 x (0.001 - 0.00002)).
  CHECK(w->fingers->rest_opening == Approx(0.00196).margin(1e-6));
  CHECK(w->fingers->max_opening == Approx(0.07996).margin(1e-6));
  // The home is the SRDF's group_state `default`.
  const std::vector<double> neutral{0, -0.785398, 0, -2.35619, 0, 1.5707, 0.785398};
  REQUIRE(w->home.size() == neutral.size());
  for (std::size_t i = 0; i < neutral.size(); ++i) CHECK(w->home[i] == Approx(neutral[i]));
}

namespace {

struct Scratch {
  fs::path dir;
  explicit Scratch(const std::string& name)
      : dir(fs::temp_directory_path() / ("ltlmp_robots_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path p = dir / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
};

// A two-link arm whose second link is the mesh `uri`.
std::string mesh_urdf(const std::string& uri) {
  return R"(<robot name="m">
  <link name="base"/>
  <link name="arm"><collision><geometry><box size="0.1 0.1 0.3"/></geometry></collision></link>
  <link name="hand"><collision><geometry><mesh filename=")" +
         uri + R"("/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="arm"/><child link="hand"/><origin xyz="0 0 0.5"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
</robot>)";
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("robots: bad meshes and packages name the file, the link and every place looked in", "[robots]") {
  Scratch s("mesh");
  RobotLoadOptions ro;
  ro.packages.search.push_back(s.dir / "pkgs");
  auto load = [&](const fs::path& urdf) { (void)RobotModel::load(urdf, "base", "hand", ro); };

  const auto missing = s.write("missing.urdf", mesh_urdf("meshes/nothing.stl"));
  CHECK_THAT(error_of([&] { load(missing); }),
             Contains("missing.urdf") && Contains("link 'hand'") && Contains("meshes/nothing.stl") &&
                 Contains((s.dir / "meshes" / "nothing.stl").string()));

  s.write("meshes/garbage.stl", "this is not a mesh at all, just some words");
  const auto garbage = s.write("garbage.urdf", mesh_urdf("meshes/garbage.stl"));
  CHECK_THAT(error_of([&] { load(garbage); }), Contains("link 'hand'") && Contains("garbage.stl"));

  s.write("meshes/empty.stl", "");
  const auto empty = s.write("empty.urdf", mesh_urdf("meshes/empty.stl"));
  CHECK_THAT(error_of([&] { load(empty); }), Contains("link 'hand'") && Contains("empty.stl"));

  const auto unknown = s.write("unknown.urdf", mesh_urdf("package://nosuchpkg/meshes/a.stl"));
  CHECK_THAT(error_of([&] { load(unknown); }),
             Contains("link 'hand'") && Contains("unknown package 'nosuchpkg'") && Contains((s.dir / "pkgs").string()));

  // A real mesh behind a package: loads, and its hull is in the model.
  fs::create_directories(s.dir / "pkgs" / "mine" / "meshes");
  fs::copy_file(robots() / "panda_description/meshes/collision/hand.stl", s.dir / "pkgs/mine/meshes/hand.stl");
  const auto good = s.write("good.urdf", mesh_urdf("package://mine/meshes/hand.stl"));
  const RobotModel m = RobotModel::load(good, "base", "hand", ro);
  REQUIRE(m.bodies().size() == 2);
  CHECK(m.bodies()[m.body_index("hand")].shapes.at(0).kind == Shape::Kind::mesh);
}

TEST_CASE("robots: SRDF names the URDF lacks, and groups that are no chain, are errors in the scenario", "[robots]") {
  Scratch s("srdf");
  const std::string urdf = robots().string() + "/pr2_description/urdf/pr2.urdf";
  const std::string pkgs = test::source("data/robots").string();
  auto scenario = [&](const std::string& name, const std::string& srdf_text, const std::string& group) {
    const auto srdf = s.write(name + ".srdf", srdf_text);
    return s.write(name + ".yaml", "name: t\nlocations:\n  - {name: A}\nobjects:\n  - {name: box, at: A}\n"
                                   "geometry:\n  packages: {example-robot-data: " + pkgs +
                                       "/example-robot-data}\n  robot:\n    urdf: " + urdf + "\n    srdf: " +
                                       srdf.string() + "\n    group: " + group +
                                       "\n  locations:\n    A: {xyz: [0.0, -1.5, 0.3]}\n"
                                       "  objects:\n    box: {box: [0.05, 0.05, 0.1]}\n");
  };
  auto err = [&](const fs::path& scen) {
    return error_of([&] {
      LoadOptions lo;
      lo.compute_images = false;
      (void)load_world(scen, lo);
    });
  };
  const std::string arm = R"(<group name="arm"><chain base_link="torso_lift_link" tip_link="r_wrist_roll_link"/></group>)";
  CHECK_THAT(err(scenario("link", "<robot name='pr2'>" + arm +
                                      "<disable_collisions link1='base_link' link2='r_thumb' reason='Never'/></robot>",
                          "arm")),
             Contains("link.srdf") && Contains("<disable_collisions") && Contains("unknown link 'r_thumb'"));
  CHECK_THAT(err(scenario("joint", "<robot name='pr2'>" + arm +
                                       "<group_state name='s' group='arm'><joint name='r_elbow' value='0'/></group_state></robot>",
                          "arm")),
             Contains("joint.srdf") && Contains("<group_state name='s'") && Contains("unknown joint 'r_elbow'"));
  CHECK_THAT(err(scenario("group", "<robot name='pr2'>" + arm + "</robot>", "leg")),
             Contains("geometry.robot.group") && Contains("'leg' is not a group") && Contains("groups: arm"));
  CHECK_THAT(err(scenario("ee", "<robot name='pr2'>" + arm +
                                    "<end_effector name='e' parent_link='r_wrist_roll_link' group='grip'/></robot>",
                          "arm")),
             Contains("ee.srdf") && Contains("<end_effector name='e'") && Contains("unknown group 'grip'"));
  CHECK_THAT(err(scenario("chain", R"(<robot name='pr2'><group name="both"><joint name="r_shoulder_pan_joint"/>
               <joint name="l_shoulder_pan_joint"/></group></robot>)",
                          "both")),
             Contains("group 'both'") && Contains("not a chain"));
  // The right arm as published: loads with the rest of the robot frozen.
  std::ostringstream published;
  published << std::ifstream(robots() / "pr2_description/srdf/pr2.srdf").rdbuf();
  LoadOptions lo;
  lo.compute_images = false;
  const auto w = load_world(scenario("ok", published.str(), "right_arm"), lo);
  CHECK(w->robot.dof() == 7);
  CHECK(w->robot.tool_link() == "r_wrist_roll_link");
  CHECK(w->robot.body_index("l_forearm_link") < w->robot.bodies().size());  // the other arm is a collision body
}

TEST_CASE("robots: the PR2's linkage fingers map onto the fingers model, opening from the joint limits", "[robots]") {
  // The tips are the gripping links (their pads face each other); the
  // proximal finger links reach across the palm's axis near the knuckles,
  // so they stay at the frozen angle and are gripper links.
  Scratch s("pr2_fingers");
  const std::string pkgs = test::source("data/robots").string();
  const auto scen = s.write(
      "pr2.yaml", "name: t\nlocations:\n  - {name: A}\nobjects:\n  - {name: box, at: A}\ngeometry:\n"
                  "  packages: {example-robot-data: " + pkgs + "/example-robot-data}\n  robot:\n    urdf: " +
                      robots().string() + "/pr2_description/urdf/pr2.urdf\n    srdf: " + robots().string() +
                      "/pr2_description/srdf/pr2.srdf\n    group: right_arm\n    tool_link: r_gripper_tool_frame\n"
                      "    fixed_joints: {r_gripper_l_finger_joint: 0.25}\n"
                      "    fingers: {links: [r_gripper_l_finger_tip_link, r_gripper_r_finger_tip_link]}\n"
                      "    gripper_links: [r_gripper_l_finger_link, r_gripper_r_finger_link]\n"
                      "  grasp: {approach_axis: x, closing_axis: y}\n"
                      "  locations:\n    A: {xyz: [0.0, -1.5, 0.3]}\n  objects:\n    box: {box: [0.05, 0.05, 0.1]}\n");
  LoadOptions lo;
  lo.compute_images = false;
  const auto w = load_world(scen, lo);
  REQUIRE(w->fingers);
  CHECK(w->fingers->bodies.size() == 2);
  // Frozen half open (0.25 rad; the other finger and both tips mimic it);
  // the linkage opened to its limit (0.548 rad) parts the tips by about the
  // 9 cm the PR2 gripper opens.
  INFO("rest " << w->fingers->rest_opening << ", max " << w->fingers->max_opening);
  CHECK(w->fingers->rest_opening > 0.02);
  CHECK(w->fingers->max_opening > w->fingers->rest_opening + 0.02);
  CHECK(w->fingers->max_opening > 0.07);
  CHECK(w->fingers->max_opening < 0.11);
}
