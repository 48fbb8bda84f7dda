// Real robot descriptions (data/robots/example-robot-data: Panda, UR5, PR2,
// Baxter, Talos' left arm as published): every URDF loads with its SRDF and
// meshes (every SRDF with every URDF of its robot's folder, with the
// warnings srdfdom and Pinocchio would give), planning chains come from SRDF
// groups, hulls contain their meshes in collision checks, what leaves
// nothing to plan with is a GeometryError naming the element, and a
// group_state or home outside the joint limits is an error naming the joint.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <numbers>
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
  std::size_t warnings;  // check_srdf's
  std::vector<std::pair<std::string, std::size_t>> chains;  // SRDF groups that are planning chains, with their dof
};

}  // namespace

TEST_CASE("robots: every example-robot-data URDF loads with its SRDF and meshes", "[robots]") {
  const std::vector<Description> all = {
      {"panda_description/urdf/panda.urdf", "panda_description/srdf/panda.srdf", 13, 12, 9, 35, 0,
       {{"arm", 7}, {"hand", 1}, {"arm_and_hand", 8}}},
      {"panda_description/urdf/panda_collision.urdf", "panda_description/srdf/panda.srdf", 13, 12, 0, 35, 0,
       {{"arm", 7}, {"hand", 1}, {"arm_and_hand", 8}}},
      {"ur_description/urdf/ur5_robot.urdf", "ur_description/srdf/ur5.srdf", 11, 10, 7, 10, 0, {}},
      {"ur_description/urdf/ur5_gripper.urdf", "ur_description/srdf/ur5_gripper.srdf", 11, 10, 7, 17, 0, {}},
      {"ur_description/urdf/ur5_joint_limited_robot.urdf", "ur_description/srdf/ur5_joint_limited_robot.srdf", 11,
       10, 7, 13, 0, {}},
      {"pr2_description/urdf/pr2.urdf", "pr2_description/srdf/pr2.srdf", 82, 81, 31, 1163, 0,
       {{"left_arm", 7}, {"left_arm_and_torso", 8}, {"right_arm", 7}, {"right_arm_and_torso", 8}, {"head", 2},
        {"torso", 1}}},
      {"pr2_description/urdf/pr2.urdf", "pr2_description/srdf/pr2_manipulation.srdf", 82, 81, 31, 1199, 0,
       {{"left_arm", 7}, {"left_arm_and_torso", 8}, {"right_arm", 7}, {"right_arm_and_torso", 8}, {"head", 2},
        {"torso", 1}}},
      // Its SRDF prefixes the joints with "baxter/": one warning for the
      // group, one for the state.
      {"baxter_description/urdf/baxter.urdf", "baxter_description/srdf/baxter_manipulation.srdf", 57, 56, 2, 398, 2, {}},
      // The whole humanoid's SRDF with the left arm's URDF (docs/robots.md).
      {"talos_data/robots/talos_left_arm.urdf", "talos_data/srdf/talos.srdf", 17, 16, 15,
       113, 432,
       {{"l_arm", 6}, {"all", 6}, {"all_arms", 6}, {"all_arms_torso", 6}, {"l_arm_torso", 6}}},
      {"ur_description/urdf/ur3_gripper.urdf", "ur_description/srdf/ur3_gripper.srdf", 11, 10, 7, 17, 0, {}},
      // No SRDF published for these (scene init finds their arms in the URDF).
      {"ur_description/urdf/ur10_robot.urdf", "", 11, 10, 7, 0, 0, {}},
      {"tiago_description/robots/tiago.urdf", "", 78, 77, 32, 0, 0, {}},
      {"tiago_description/robots/tiago_dual.urdf", "", 130, 129, 59, 0, 0, {}},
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
    Srdf srdf;
    if (*d.srdf) {
      srdf = read_srdf(robots() / d.srdf);
      CHECK(check_srdf(srdf, info).size() == d.warnings);
      CHECK(srdf.disabled.size() == d.disabled);
    }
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

namespace {
// The published PR2 SRDF (its disabled pairs keep the home free), with
// `extra` elements before its end, which is on line extra_line().
struct Pr2Srdf {
  std::string text;
  std::size_t end_at = 0;
  Pr2Srdf() {
    std::ostringstream published;
    published << std::ifstream(robots() / "pr2_description/srdf/pr2.srdf").rdbuf();
    text = published.str();
    end_at = text.rfind("</robot>");
  }
  [[nodiscard]] std::string with(const std::string& extra) const {
    return text.substr(0, end_at) + extra + text.substr(end_at);
  }
  [[nodiscard]] std::string extra_line() const {
    return "line " + std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(end_at), '\n'));
  }
};
}  // namespace

TEST_CASE("robots: SRDF names the URDF lacks are warnings on the World, and what leaves nothing to plan with is an error",
          "[robots]") {
  Scratch s("srdf");
  const std::string urdf = robots().string() + "/pr2_description/urdf/pr2.urdf";
  const std::string pkgs = test::source("data/robots").string();
  // A scenario on the PR2 with this SRDF and these robot keys.
  auto scenario = [&](const std::string& name, const std::string& srdf_text, const std::string& robot_keys) {
    const auto srdf = s.write(name + ".srdf", srdf_text);
    return s.write(name + ".yaml", "name: t\nlocations:\n  - {name: A}\nobjects:\n  - {name: box, at: A}\n"
                                   "geometry:\n  packages: {example-robot-data: " + pkgs +
                                       "/example-robot-data}\n  robot:\n    urdf: " + urdf + "\n    srdf: " +
                                       srdf.string() + "\n" + robot_keys +
                                       "  locations:\n    A: {xyz: [0.0, -1.5, 0.3]}\n"
                                       "  objects:\n    box: {box: [0.05, 0.05, 0.1]}\n");
  };
  auto grouped = [&](const std::string& name, const std::string& srdf_text, const std::string& group) {
    return scenario(name, srdf_text, "    group: " + group + "\n");
  };
  LoadOptions lo;
  lo.compute_images = false;
  auto err = [&](const fs::path& scen) {
    return error_of([&] { (void)load_world(scen, lo); });
  };
  const Pr2Srdf pr2;
  const std::string at = pr2.extra_line();
  const std::string dir = s.dir.string() + "/";

  // Warnings, not errors: on the World, and the world loads.
  auto link = load_world(grouped("link", pr2.with("<disable_collisions link1='base_link' link2='r_thumb' reason='Never'/>"),
                                 "right_arm"),
                         lo);
  CHECK(link->warnings == std::vector<std::string>{dir + "link.srdf: " + at + ": <disable_collisions link1='base_link' "
                                                                            "link2='r_thumb'>: unknown link 'r_thumb'; pair skipped"});
  CHECK(link->robot.dof() == 7);
  auto joint = load_world(scenario("joint", pr2.with("<group_state name='s' group='right_arm'><joint name='r_elbow' "
                                                     "value='0'/><joint name='r_elbow_flex_joint' value='-0.5'/>"
                                                     "</group_state>"),
                                   "    group: right_arm\n    state: s\n"),
                          lo);
  CHECK(joint->warnings == std::vector<std::string>{dir + "joint.srdf: " + at + ": <group_state name='s' group='right_arm'>: "
                                                                             "<joint name='r_elbow'>: unknown joint 'r_elbow'; skipped"});
  CHECK(joint->home[3] == Approx(-0.5));  // r_elbow_flex_joint, the state's other joint
  auto ee = load_world(grouped("ee", pr2.with("<end_effector name='e' parent_link='r_wrist_roll_link' group='grip'/>"),
                               "right_arm"),
                       lo);
  CHECK(ee->warnings == std::vector<std::string>{dir + "ee.srdf: " + at + ": <end_effector name='e' group='grip'>: "
                                                                         "unknown group 'grip'; end effector skipped"});

  // Errors: a group or state that does not exist or was skipped (saying
  // why), a group that is no chain, a subgroup cycle in the group used.
  CHECK_THAT(err(grouped("group", pr2.text, "leg")),
             Contains("geometry.robot.group") && Contains("'leg' is not a group") && Contains("right_arm"));
  CHECK_THAT(err(grouped("skipped", pr2.with("<group name='leg'><joint name='knee'/></group>"), "leg")),
             Contains("geometry.robot.group: 'leg' was skipped: " + dir + "skipped.srdf: " + at +
                      ": <group name='leg'>: nothing of it is left (see the warnings above); group skipped"));
  CHECK_THAT(err(scenario("state", pr2.with("<group_state name='s' group='right_arm'><joint name='knee' value='0'/>"
                                            "</group_state>"),
                          "    group: right_arm\n    state: s\n")),
             Contains("geometry.robot.state: 's' was skipped: " + dir + "state.srdf: " + at +
                      ": <group_state name='s' group='right_arm'>: none of its joints is in the URDF; state skipped"));
  CHECK_THAT(err(scenario("nostate", pr2.text, "    group: right_arm\n    state: s\n")),
             Contains("geometry.robot.state: 's' is not a group_state of"));
  CHECK_THAT(err(grouped("chain", R"(<robot name='pr2'><group name="both"><joint name="r_shoulder_pan_joint"/>
               <joint name="l_shoulder_pan_joint"/></group></robot>)",
                         "both")),
             Contains("group 'both'") && Contains("not a chain"));
  CHECK_THAT(err(grouped("cycle", pr2.with("<group name='a'><group name='b'/></group>"
                                           "<group name='b'><group name='a'/><joint name='r_shoulder_pan_joint'/></group>"),
                         "a")),
             Contains("geometry.robot.group") && Contains("subgroup cycle 'a' -> 'b' -> 'a'"));

  // The right arm as published: loads with the rest of the robot frozen.
  const auto w = load_world(grouped("ok", pr2.text, "right_arm"), lo);
  CHECK(w->robot.dof() == 7);
  CHECK(w->robot.tool_link() == "r_wrist_roll_link");
  CHECK(w->robot.body_index("l_forearm_link") < w->robot.bodies().size());  // the other arm is a collision body
  CHECK(w->warnings.empty());
}

TEST_CASE("robots: a group_state or home outside the joint limits is an error naming the joint, the value and the limits",
          "[robots]") {
  Scratch s("limits");
  const std::string urdf = robots().string() + "/pr2_description/urdf/pr2.urdf";
  const std::string pkgs = test::source("data/robots").string();
  const std::string states = R"(
  <group_state name="wide" group="right_arm"><joint name="r_shoulder_pan_joint" value="3.2"/></group_state>
  <group_state name="other_arm" group="right_arm"><joint name="l_shoulder_pan_joint" value="-1"/></group_state>
  <group_state name="rolled" group="right_arm">
    <joint name="r_shoulder_pan_joint" value="0"/><joint name="r_shoulder_lift_joint" value="0"/>
    <joint name="r_upper_arm_roll_joint" value="0"/><joint name="r_elbow_flex_joint" value="-0.5"/>
    <joint name="r_forearm_roll_joint" value="4.8"/><joint name="r_wrist_flex_joint" value="-0.5"/>
    <joint name="r_wrist_roll_joint" value="-7"/>
  </group_state>
)";
  const auto srdf = s.write("states.srdf", Pr2Srdf().with(states));
  auto scenario = [&](const std::string& name, const std::string& robot_keys) {
    return s.write(name + ".yaml", "name: t\nlocations:\n  - {name: A}\nobjects:\n  - {name: box, at: A}\n"
                                   "geometry:\n  packages: {example-robot-data: " + pkgs +
                                       "/example-robot-data}\n  robot:\n    urdf: " + urdf + "\n    srdf: " +
                                       srdf.string() + "\n    group: right_arm\n" + robot_keys +
                                       "  locations:\n    A: {xyz: [0.0, -1.5, 0.3]}\n"
                                       "  objects:\n    box: {box: [0.05, 0.05, 0.1]}\n");
  };
  LoadOptions lo;
  lo.compute_images = false;
  auto err = [&](const std::string& name, const std::string& keys) {
    return error_of([&] { (void)load_world(scenario(name, keys), lo); });
  };
  // The state's value for a chain joint (the home it starts at), never clamped.
  CHECK_THAT(err("wide", "    state: wide\n"),
             Contains("geometry.robot.state: group_state 'wide' puts joint 'r_shoulder_pan_joint' at 3.2, outside its "
                      "limits [-2.2854, 0.714602]"));
  // A frozen joint's value (the other arm).
  CHECK_THAT(err("other", "    state: other_arm\n"),
             Contains("geometry.robot.state: group_state 'other_arm' puts joint 'l_shoulder_pan_joint' at -1, outside its "
                      "limits [-0.714602, 2.2854]"));
  // home: a state's name, or a list.
  CHECK_THAT(err("home_state", "    home: wide\n"), Contains("geometry.robot.home: group_state 'wide' puts joint"));
  CHECK_THAT(err("home_list", "    home: [0, 0, 0, -0.5, 0, -0.5, 0, 9]\n"), Contains("expected 7 numbers"));
  CHECK_THAT(err("home_list", "    home: [0, 0, 0, -2.5, 0, -0.5, 0]\n"),
             Contains("geometry.robot.home: joint 'r_elbow_flex_joint' at -2.5, outside its limits [-2.3213, 0]"));
  // Continuous joints (the forearm and wrist rolls) have no limits: a
  // vendor's 4.8 rad is read as 4.8 - 2 pi.
  for (const std::string keys : {"    state: rolled\n", "    home: rolled\n", "    home: [0, 0, 0, -0.5, 4.8, -0.5, -7]\n"}) {
    INFO(keys);
    const auto w = load_world(scenario("rolled", keys), lo);
    REQUIRE(w->home.size() == 7);
    CHECK(w->robot.joints()[4].wraps());
    CHECK(w->home[4] == Approx(4.8 - 2 * std::numbers::pi));
    CHECK(w->home[6] == Approx(-7 + 2 * std::numbers::pi));
    CHECK(w->home[3] == Approx(-0.5));
  }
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
