// SRDF reading: the published SRDFs of example-robot-data parse to the
// counts grep finds in them and name only links and joints of their URDFs
// (Talos' whole-robot SRDF read with its one-arm URDF: with the warnings
// srdfdom and Pinocchio would give); malformed files fail with a message that
// names the file, the line and the element; names the URDF lacks are
// skipped with one warning line each, naming the file, the line and the
// element.
#include <unistd.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <cctype>

#include "ltlmp/motion/errors.hpp"
#include "ltlmp/motion/planning_group.hpp"
#include "ltlmp/motion/robot_model.hpp"
#include "ltlmp/motion/srdf.hpp"

namespace fs = std::filesystem;
using namespace ltlmp::motion;
using Catch::Contains;

namespace {

fs::path srdf_robots() { return fs::path(LTLMP_SOURCE_DIR) / "data/robots/example-robot-data/robots"; }

struct UrdfNames {
  std::vector<std::string> links, joints;
};

UrdfNames srdf_urdf_names(const fs::path& urdf) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf.string());
  REQUIRE(model);
  UrdfNames n;
  for (const auto& link : model->links_) n.links.push_back(link.first);
  for (const auto& joint : model->joints_) n.joints.push_back(joint.first);
  return n;
}

// A directory of its own per process: catch_discover_tests runs every test
// case as a process of its own, perhaps side by side.
class TempDir {
 public:
  TempDir() : dir_(fs::temp_directory_path() / ("ltlmp_srdf_test_" + std::to_string(::getpid()))) {
    fs::create_directories(dir_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }

 private:
  fs::path dir_;
};

// The published Panda URDF, for the bad-name cases below.
const UrdfInfo& panda() {
  static const UrdfInfo info = RobotModel::inspect(srdf_robots() / "panda_description/urdf/panda.urdf");
  return info;
}

// The file read and checked against the Panda; its warnings in `warnings`.
Srdf against_panda(const fs::path& file, std::vector<std::string>& warnings) {
  Srdf s = read_srdf(file);
  warnings = check_srdf(s, panda());
  return s;
}

// Every line "FILE: line N: <element ...>: ..." with FILE the SRDF's path.
// (No std::regex: GCC 12 warns of its insides under the sanitizers.)
bool well_formed(const std::vector<std::string>& warnings, const fs::path& file) {
  const std::string head = file.string() + ": line ";
  return std::all_of(warnings.begin(), warnings.end(), [&](const std::string& w) {
    if (w.rfind(head, 0) != 0) return false;
    std::size_t i = head.size();
    const std::size_t digits = i;
    while (i < w.size() && std::isdigit(static_cast<unsigned char>(w[i]))) ++i;
    return i > digits && w[digits] != '0' && w.compare(i, 3, ": <") == 0 && i + 3 < w.size() &&
           std::islower(static_cast<unsigned char>(w[i + 3]));
  });
}

}  // namespace

TEST_CASE("every published SRDF parses to the counts grep finds", "[srdf]") {
  struct Counts {
    std::size_t groups, disabled, group_states;
  };
  // grep -o '<group ' / '<disable_collisions' / '<group_state' on the files,
  // less the <group name=> subgroup references inside groups.
  const std::map<std::string, Counts> expected = {
      {"baxter_description/srdf/baxter_manipulation.srdf", {1, 398, 1}},
      {"panda_description/srdf/panda.srdf", {3, 35, 1}},
      {"pr2_description/srdf/pr2.srdf", {11, 1163, 2}},
      {"pr2_description/srdf/pr2_manipulation.srdf", {11, 1199, 2}},
      {"talos_data/srdf/talos.srdf", {12, 459, 1}},
      {"ur_description/srdf/ur3_gripper.srdf", {0, 17, 0}},
      {"ur_description/srdf/ur5.srdf", {0, 10, 0}},
      {"ur_description/srdf/ur5_gripper.srdf", {0, 17, 0}},
      {"ur_description/srdf/ur5_joint_limited_robot.srdf", {0, 13, 0}},
  };
  REQUIRE(fs::is_directory(srdf_robots()));
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(srdf_robots()))
    if (e.path().extension() == ".srdf") found.push_back(fs::relative(e.path(), srdf_robots()).generic_string());
  std::sort(found.begin(), found.end());
  std::vector<std::string> listed;
  for (const auto& [rel, counts] : expected) listed.push_back(rel);
  // A new SRDF in the tree must be added to the table, not silently skipped.
  CHECK(found == listed);

  for (const auto& [rel, counts] : expected) {
    INFO(rel);
    const Srdf s = read_srdf(srdf_robots() / rel);
    CHECK(s.file == srdf_robots() / rel);
    CHECK(s.groups.size() == counts.groups);
    CHECK(s.disabled.size() == counts.disabled);
    CHECK(s.group_states.size() == counts.group_states);
    CHECK(s.warnings.empty());  // nothing the file alone shows (no state without a group, no joint twice)
  }
}

TEST_CASE("panda.srdf: groups and default state and end effector and disabled pairs", "[srdf]") {
  const Srdf s = read_srdf(srdf_robots() / "panda_description/srdf/panda.srdf");
  CHECK(s.robot_name == "panda");

  REQUIRE(s.group("arm") != nullptr);
  CHECK(s.group("arm")->joints == std::vector<std::string>{"panda_joint1", "panda_joint2", "panda_joint3",
                                                           "panda_joint4", "panda_joint5", "panda_joint6",
                                                           "panda_joint7"});
  CHECK(s.group("arm")->line == 3);
  REQUIRE(s.group("hand") != nullptr);
  CHECK(s.group("hand")->joints == std::vector<std::string>{"panda_finger_joint1"});
  REQUIRE(s.group("arm_and_hand") != nullptr);
  CHECK(s.group("arm_and_hand")->subgroups == std::vector<std::string>{"arm", "hand"});
  CHECK(s.group("arm_and_hand")->joints.empty());
  CHECK(s.group("nope") == nullptr);

  const SrdfGroupState* home = s.group_state("default");
  REQUIRE(home != nullptr);
  CHECK(home->group == "arm_and_hand");
  CHECK(home->joints.size() == 8);
  CHECK(home->joints.at("panda_joint4") == Approx(-2.35619));
  CHECK(home->joints.at("panda_joint6") == Approx(1.5707));
  CHECK(home->joints.at("panda_finger_joint1") == Approx(0.001));
  CHECK(s.group_state("nope") == nullptr);

  REQUIRE(s.end_effectors.size() == 1);
  CHECK(s.end_effectors[0].name == "end_effector");
  CHECK(s.end_effectors[0].parent_link == "panda_hand_tcp");
  CHECK(s.end_effectors[0].group == "arm");
  CHECK(s.end_effectors[0].parent_group.empty());

  REQUIRE(s.disabled.size() == 35);
  CHECK(s.disabled.front().link1 == "panda_hand");
  CHECK(s.disabled.front().link2 == "panda_leftfinger");
  CHECK(s.disabled.front().reason == "Adjacent");
  CHECK(s.disabled.front().line == 35);
  CHECK(s.disabled.back().link1 == "panda_link7");
  CHECK(s.disabled.back().link2 == "panda_rightfinger");
  CHECK(s.virtual_joints.empty());
  CHECK(s.passive_joints.empty());
}

TEST_CASE("pr2.srdf: chains and virtual and passive joints and end effectors", "[srdf]") {
  const Srdf s = read_srdf(srdf_robots() / "pr2_description/srdf/pr2.srdf");
  CHECK(s.robot_name == "pr2");
  REQUIRE(s.group("left_arm") != nullptr);
  using Chain = std::pair<std::string, std::string>;
  CHECK(s.group("left_arm")->chains == std::vector<Chain>{{"torso_lift_link", "l_wrist_roll_link"}});
  CHECK(s.group("right_gripper")->links.size() == 9);
  REQUIRE(s.virtual_joints.size() == 1);
  CHECK(s.virtual_joints[0] == std::pair<std::string, std::string>{"world_joint", "planar"});
  CHECK(s.passive_joints == std::vector<std::string>{"world_joint"});
  REQUIRE(s.end_effectors.size() == 2);
  CHECK(s.end_effectors[0].parent_link == "r_wrist_roll_link");
  CHECK(s.end_effectors[0].group == "right_gripper");
  REQUIRE(s.group_state("tuck_left_arm") != nullptr);
  CHECK(s.group_state("tuck_left_arm")->joints.at("l_upper_arm_roll_joint") == Approx(1.78907));

  // whole_body = base + arms (left_arm + right_arm) + torso.
  const Srdf::Expanded whole = s.expand("whole_body");
  CHECK(whole.chains ==
        std::vector<Chain>{{"torso_lift_link", "l_wrist_roll_link"}, {"torso_lift_link", "r_wrist_roll_link"}});
  CHECK(whole.joints == std::vector<std::string>{"world_joint", "torso_lift_joint"});
  CHECK(whole.links.empty());
}

TEST_CASE("published SRDFs name only links and joints of their URDFs", "[srdf]") {
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"panda_description/srdf/panda.srdf", "panda_description/urdf/panda.urdf"},
      {"ur_description/srdf/ur5.srdf", "ur_description/urdf/ur5_robot.urdf"},
      {"ur_description/srdf/ur5_gripper.srdf", "ur_description/urdf/ur5_gripper.urdf"},
      {"ur_description/srdf/ur5_joint_limited_robot.srdf", "ur_description/urdf/ur5_joint_limited_robot.urdf"},
      // The PR2's groups name its virtual joint "world_joint", which the
      // URDF does not have: check_srdf counts virtual joints as joints.
      {"pr2_description/srdf/pr2.srdf", "pr2_description/urdf/pr2.urdf"},
      {"pr2_description/srdf/pr2_manipulation.srdf", "pr2_description/urdf/pr2.urdf"},
  };
  for (const auto& [srdf, urdf] : pairs) {
    INFO(srdf << " against " << urdf);
    Srdf s = read_srdf(srdf_robots() / srdf);
    const std::size_t groups = s.groups.size(), pairs_read = s.disabled.size();
    CHECK(check_srdf(s, RobotModel::inspect(srdf_robots() / urdf)).empty());
    CHECK(s.warnings.empty());
    CHECK(s.skipped.empty());
    CHECK(s.groups.size() == groups);
    CHECK(s.disabled.size() == pairs_read);
  }
}

TEST_CASE("baxter_manipulation.srdf prefixes its joint names with baxter/ unlike baxter.urdf", "[srdf]") {
  // The published pair disagrees: the SRDF's group "whole_body" and state
  // "neutral" name "baxter/head_pan", ..., the URDF "head_pan", .... Its
  // collision pairs do name the URDF's links.
  const UrdfNames n = srdf_urdf_names(srdf_robots() / "baxter_description/urdf/baxter.urdf");
  const UrdfInfo info = RobotModel::inspect(srdf_robots() / "baxter_description/urdf/baxter.urdf");
  const fs::path file = srdf_robots() / "baxter_description/srdf/baxter_manipulation.srdf";
  const Srdf s = read_srdf(file);
  // strip_robot_prefix reads them as the URDF's names: 19 in the group,
  // 19 in the state; the links were right already. One warning each.
  Srdf fixed = s;
  CHECK(strip_robot_prefix(fixed, n.links, n.joints) == 38);
  REQUIRE(fixed.warnings.size() == 2);
  CHECK_THAT(fixed.warnings[0], Catch::StartsWith(file.string() + ": line 17: <group name='whole_body'>: 19 names written "
                                                                  "'baxter/NAME' read as the URDF's 'head_pan', 'left_s0'"));
  CHECK_THAT(fixed.warnings[1], Catch::StartsWith(file.string() + ": line 38: <group_state name='neutral' "
                                                                  "group='whole_body'>: 19 names written 'baxter/NAME'"));
  CHECK(fixed.expand("whole_body").joints.front() == "head_pan");
  CHECK(fixed.group_state("neutral")->joints.count("right_s0") == 1);
  CHECK(fixed.group_state("neutral")->joint_lines.at("right_s0") > 38);
  // check_srdf does the same itself, and nothing else is wrong.
  Srdf checked = s;
  CHECK(check_srdf(checked, info) == fixed.warnings);
  CHECK(checked.skipped.empty());
  CHECK(checked.group("whole_body")->joints.size() == 19);
  CHECK(checked.group_state("neutral")->joints.size() == 19);
}

TEST_CASE("expand() flattens subgroups", "[srdf]") {
  const Srdf s = read_srdf(srdf_robots() / "panda_description/srdf/panda.srdf");
  const Srdf::Expanded e = s.expand("arm_and_hand");
  CHECK(e.joints == std::vector<std::string>{"panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4",
                                             "panda_joint5", "panda_joint6", "panda_joint7", "panda_finger_joint1"});
  CHECK(e.links.empty());
  CHECK(e.chains.empty());
  CHECK(s.expand("hand").joints == std::vector<std::string>{"panda_finger_joint1"});
  REQUIRE_THROWS_AS(s.expand("nope"), GeometryError);
  REQUIRE_THROWS_WITH(s.expand("nope"), Contains("panda.srdf: no group 'nope'"));

  TempDir tmp;
  // A group reached along two paths is no cycle, and its names come once.
  const Srdf diamond = read_srdf(tmp.write("diamond.srdf", R"(<robot name="r">
  <group name="base"><joint name="j1"/><link name="l1"/></group>
  <group name="left"><group name="base"/><joint name="j2"/></group>
  <group name="right"><group name="base"/><chain base_link="l0" tip_link="l1"/></group>
  <group name="both"><group name="left"/><group name="right"/><joint name="j1"/></group>
</robot>)"));
  const Srdf::Expanded both = diamond.expand("both");
  CHECK(both.joints == std::vector<std::string>{"j1", "j2"});
  CHECK(both.links == std::vector<std::string>{"l1"});
  CHECK(both.chains == std::vector<std::pair<std::string, std::string>>{{"l0", "l1"}});
}

TEST_CASE("read_srdf accepts what MoveIt accepts", "[srdf]") {
  TempDir tmp;
  const Srdf s = read_srdf(tmp.write("extras.srdf", R"(<?xml version="1.0"?>
<robot name="r">
  <virtual_joint name="world" type="Planar" parent_frame="odom" child_link="base"/>
  <group name=" arm ">
    <joint name="j1"/>
    <passive_joint name="ignored, not a group child"/>
  </group>
  <group_state name="start" group="arm">
    <joint name="world" value="1.5 -2 0.25"/>
    <joint name="j1" value=" +0.5 "/>
  </group_state>
  <end_effector name="tool" parent_link="l1" group="arm" parent_group="arm"/>
  <enable_collisions link1="l1" link2="l2" reason="needed"/>
  <disable_collisions link1="l1" link2="l2"/>
  <link_sphere_approximation link="l1"><sphere center="0 0 0" radius="0.1"/></link_sphere_approximation>
  <gripper name="g" clearance="0.03"><position>0 0 0</position><link name="l1"/></gripper>
  <something_newer/>
</robot>)"));
  REQUIRE(s.groups.size() == 1);
  CHECK(s.groups[0].name == "arm");  // trimmed, as MoveIt does
  CHECK(s.group("arm")->joints == std::vector<std::string>{"j1"});
  CHECK(s.virtual_joints == std::vector<std::pair<std::string, std::string>>{{"world", "planar"}});
  CHECK(s.passive_joints.empty());
  REQUIRE(s.group_state("start") != nullptr);
  CHECK(s.group_state("start")->joints.at("world") == 1.5);  // the first of a multi-dof value
  CHECK(s.group_state("start")->joints.at("j1") == 0.5);
  CHECK(s.end_effectors.at(0).parent_group == "arm");
  REQUIRE(s.disabled.size() == 1);  // enable_collisions records nothing
  CHECK(s.disabled[0].reason.empty());
  // Its names are a URDF's with links base, l1, l2 and joint j1: "world" is
  // the virtual joint; nothing to warn of.
  UrdfInfo urdf;
  urdf.root = "base";
  urdf.links = {{"base", "", {}}, {"l1", "j1", {}}, {"l2", "", {}}};
  urdf.joints.push_back({"j1", "revolute", "base", "l1", true, -1.0, 1.0, "", 1.0, 0.0});
  Srdf checked = s;
  CHECK(check_srdf(checked, urdf).empty());
  CHECK(checked.warnings.empty());
}

TEST_CASE("read_srdf rejects malformed files naming the file and line and element", "[srdf]") {
  TempDir tmp;
  SECTION("missing file") {
    const fs::path dir = tmp.write("present.srdf", "<robot name='r'/>").parent_path();
    REQUIRE_THROWS_AS(read_srdf(dir / "absent.srdf"), GeometryError);
    REQUIRE_THROWS_WITH(read_srdf(dir / "absent.srdf"), "SRDF '" + (dir / "absent.srdf").string() + "' not found");
    REQUIRE_THROWS_WITH(read_srdf(dir), "SRDF '" + dir.string() + "' not found");  // a directory is no file
    CHECK_NOTHROW(read_srdf(dir / "present.srdf"));
  }
  SECTION("not XML") {
    // tinyxml2 names the line of the element left open.
    const auto f = tmp.write("broken.srdf", "<robot name=\"r\">\n  <group name=\"a\">\n</robot>\n");
    REQUIRE_THROWS_WITH(read_srdf(f),
                        Contains("broken.srdf: line 2: not XML") && Contains("XML_ERROR_MISMATCHED_ELEMENT"));
    REQUIRE_THROWS_WITH(read_srdf(tmp.write("empty.srdf", "")), Contains("empty.srdf: not XML"));
  }
  SECTION("wrong root") {
    const auto f = tmp.write("root.srdf", "<?xml version=\"1.0\"?>\n<robots name=\"r\"/>\n");
    REQUIRE_THROWS_WITH(read_srdf(f), Contains("root.srdf: line 2: root element is <robots>, not <robot>"));
  }
  SECTION("missing attribute") {
    const auto f = tmp.write("missing.srdf", R"(<robot name="r">
  <disable_collisions link1="a" link2="b"/>
  <disable_collisions link1="a"/>
</robot>)");
    REQUIRE_THROWS_WITH(read_srdf(f),
                        Contains("missing.srdf: line 3: <disable_collisions>: missing attribute 'link2'"));
    const auto chain = tmp.write("chain.srdf", R"(<robot name="r">
  <group name="arm">
    <chain base_link="a"/>
  </group>
</robot>)");
    REQUIRE_THROWS_WITH(read_srdf(chain),
                        Contains("chain.srdf: line 3: <group name='arm'>: <chain>: missing attribute 'tip_link'"));
    REQUIRE_THROWS_WITH(read_srdf(tmp.write("noname.srdf", "<robot/>")),
                        Contains("noname.srdf: line 1: <robot>: missing attribute 'name'"));
    REQUIRE_THROWS_WITH(read_srdf(tmp.write("ee.srdf", "<robot name='r'><end_effector name='e' group='g'/></robot>")),
                        Contains("ee.srdf: line 1: <end_effector>: missing attribute 'parent_link'"));
    REQUIRE_THROWS_WITH(read_srdf(tmp.write("blank.srdf", "<robot name='r'><passive_joint name='  '/></robot>")),
                        Contains("blank.srdf: line 1: <passive_joint>: attribute 'name' is empty"));
    REQUIRE_THROWS_WITH(read_srdf(tmp.write("enable.srdf", "<robot name='r'><enable_collisions link2='b'/></robot>")),
                        Contains("enable.srdf: line 1: <enable_collisions>: missing attribute 'link1'"));
    REQUIRE_THROWS_WITH(read_srdf(tmp.write("novalue.srdf",
                                            "<robot name='r'><group_state name='s' group='g'><joint name='j'/>"
                                            "</group_state></robot>")),
                        Contains("novalue.srdf: line 1: <group_state name='s'>: <joint>: missing attribute 'value'"));
  }
  SECTION("group_state value not a finite number") {
    for (const std::string value : {"abc", "1.5x", "nan", "inf", "1e999", "", " ", "0.1 oops", "1,5"}) {
      INFO("value '" << value << "'");
      const auto f = tmp.write("value.srdf",
                               "<robot name=\"r\">\n  <group_state name=\"s\" group=\"g\">\n"
                               "    <joint name=\"j\" value=\"" +
                                   value + "\"/>\n  </group_state>\n</robot>\n");
      const std::string trimmed = value == " " ? "" : value;
      const bool empty = trimmed.empty();
      REQUIRE_THROWS_WITH(read_srdf(f),
                          Contains("value.srdf: line 3: <group_state name='s'>: ") &&
                              Contains(empty ? std::string("<joint>: attribute 'value' is empty")
                                             : "<joint name='j'>: value '" + trimmed + "' is not a finite number"));
    }
  }
  SECTION("a second group of a name is a warning (the first is kept)") {
    const auto f = tmp.write("dup.srdf", "<robot name='r'>\n<group name='arm'><joint name='a'/></group>\n"
                                         "<group name='arm'/>\n</robot>");
    const Srdf s = read_srdf(f);
    CHECK(s.warnings == std::vector<std::string>{f.string() + ": line 3: <group name='arm'>: a second group of this "
                                                              "name (the first at line 2); this one is skipped"});
    REQUIRE(s.groups.size() == 1);
    CHECK(s.groups[0].joints == std::vector<std::string>{"a"});
  }
  SECTION("virtual joint of an unknown type") {
    const auto f = tmp.write("vj.srdf",
                             "<robot name='r'><virtual_joint name='w' type='revolute' parent_frame='odom' "
                             "child_link='base'/></robot>");
    REQUIRE_THROWS_WITH(read_srdf(f), Contains("vj.srdf: line 1: <virtual_joint name='w'>: type 'revolute'"));
  }
}

TEST_CASE("check_srdf skips what the URDF lacks, one warning line each naming the file, the line and the element",
          "[srdf]") {
  TempDir tmp;
  std::vector<std::string> w;
  SECTION("unknown links in disable_collisions") {
    const auto f = tmp.write("pairs.srdf", R"(<robot name="panda">
  <disable_collisions link1="panda_link0" link2="panda_link1" reason="Adjacent"/>
  <disable_collisions link1="panda_hand" link2="nope" reason="Never"/>
  <disable_collisions link1="nix" link2="nada"/>
</robot>)");
    const Srdf s = against_panda(f, w);
    CHECK(w == std::vector<std::string>{
                   f.string() + ": line 3: <disable_collisions link1='panda_hand' link2='nope'>: unknown link 'nope'; "
                                "pair skipped",
                   f.string() + ": line 4: <disable_collisions link1='nix' link2='nada'>: unknown links 'nix' and "
                                "'nada'; pair skipped"});
    CHECK(s.warnings == w);
    REQUIRE(s.disabled.size() == 1);
    CHECK(s.disabled[0].link2 == "panda_link1");
  }
  SECTION("unknown joints in group_state; a state left with none") {
    const auto f = tmp.write("state.srdf", R"(<robot name="panda">
  <group name="arm"><joint name="panda_joint1"/></group>
  <group_state name="home" group="arm">
    <joint name="panda_joint1" value="0"/>
    <joint name="panda_joint9" value="0"/>
  </group_state>
  <group_state name="gone" group="arm"><joint name="j9" value="1"/></group_state>
</robot>)");
    const Srdf s = against_panda(f, w);
    const std::string gone = f.string() + ": line 7: <group_state name='gone' group='arm'>: none of its joints is in "
                                          "the URDF; state skipped";
    CHECK(w == std::vector<std::string>{
                   f.string() + ": line 5: <group_state name='home' group='arm'>: <joint name='panda_joint9'>: unknown "
                                "joint 'panda_joint9'; skipped",
                   f.string() + ": line 7: <group_state name='gone' group='arm'>: <joint name='j9'>: unknown joint "
                                "'j9'; skipped",
                   gone});
    REQUIRE(s.group_state("home") != nullptr);
    CHECK(s.group_state("home")->joints == std::map<std::string, double>{{"panda_joint1", 0.0}});
    CHECK(s.group_state("gone") == nullptr);
    REQUIRE(s.skipped_element(SrdfSkipped::Kind::group_state, "gone") != nullptr);
    CHECK(s.skipped_element(SrdfSkipped::Kind::group_state, "gone")->reason == gone);
    CHECK(s.skipped_element(SrdfSkipped::Kind::group, "gone") == nullptr);
  }
  SECTION("a group_state of an unknown group is read as a state of no group (as Pinocchio reads it)") {
    const auto f = tmp.write("stategroup.srdf",
                             "<robot name='panda'><group_state name='home' group='legs'>"
                             "<joint name='panda_joint1' value='0.5'/></group_state></robot>");
    const Srdf s = against_panda(f, w);
    CHECK(w == std::vector<std::string>{f.string() + ": line 1: <group_state name='home' group='legs'>: unknown group "
                                                     "'legs'; its joints are read by name (a state of no group)"});
    REQUIRE(s.group_state("home") != nullptr);
    CHECK(s.group_state("home")->group.empty());
    CHECK(s.group_state("home")->joints.at("panda_joint1") == 0.5);
  }
  SECTION("unknown links and groups of end effectors") {
    const auto f = tmp.write("ee.srdf", R"(<robot name="panda">
  <group name="hand"><joint name="panda_finger_joint1"/></group>
  <end_effector name="tool" parent_link="panda_hand" group="gripper"/>
  <end_effector name="tip" parent_link="panda_hand_tip" group="hand"/>
  <end_effector name="other" parent_link="panda_hand" group="hand" parent_group="arm"/>
  <end_effector name="kept" parent_link="panda_hand" group="hand"/>
</robot>)");
    const Srdf s = against_panda(f, w);
    CHECK(w == std::vector<std::string>{
                   f.string() + ": line 3: <end_effector name='tool' group='gripper'>: unknown group 'gripper'; end "
                                "effector skipped",
                   f.string() + ": line 4: <end_effector name='tip' parent_link='panda_hand_tip'>: unknown link "
                                "'panda_hand_tip'; end effector skipped",
                   f.string() + ": line 5: <end_effector name='other' parent_group='arm'>: unknown group 'arm'; end "
                                "effector skipped"});
    REQUIRE(s.end_effectors.size() == 1);
    CHECK(s.end_effectors[0].name == "kept");
    CHECK(s.skipped_element(SrdfSkipped::Kind::end_effector, "tip") != nullptr);
  }
  SECTION("unknown names in groups; a group left with nothing, or with nothing in the file") {
    const auto f = tmp.write("names.srdf", R"(<robot name="panda">
  <group name="arm">
    <joint name="panda_joint1"/>
    <joint name="j9"/>
    <link name="l9"/>
    <chain base_link="panda_link0" tip_link="x"/>
    <chain base_link="panda_link2" tip_link="panda_link1"/>
  </group>
  <group name="ghost"><joint name="j8"/><link name="l8"/></group>
  <group name="empty"/>
  <passive_joint name="j9"/>
</robot>)");
    const Srdf s = against_panda(f, w);
    const std::string ghost = f.string() + ": line 9: <group name='ghost'>: nothing of it is left (see the warnings "
                                           "above); group skipped";
    CHECK(w == std::vector<std::string>{
                   f.string() + ": line 4: <group name='arm'>: <joint name='j9'>: unknown joint 'j9'; skipped",
                   f.string() + ": line 5: <group name='arm'>: <link name='l9'>: unknown link 'l9'; skipped",
                   f.string() + ": line 6: <group name='arm'>: <chain base_link='panda_link0' tip_link='x'>: unknown "
                                "link 'x'; chain skipped",
                   f.string() + ": line 7: <group name='arm'>: <chain base_link='panda_link2' tip_link='panda_link1'>: "
                                "'panda_link1' is not below 'panda_link2' in the URDF; chain skipped",
                   f.string() + ": line 9: <group name='ghost'>: <joint name='j8'>: unknown joint 'j8'; skipped",
                   f.string() + ": line 9: <group name='ghost'>: <link name='l8'>: unknown link 'l8'; skipped",
                   ghost,
                   f.string() + ": line 10: <group name='empty'>: no joint, link, chain or subgroup; group skipped",
                   f.string() + ": line 11: <passive_joint name='j9'>: unknown joint 'j9'; skipped"});
    REQUIRE(s.group("arm") != nullptr);
    CHECK(s.group("arm")->joints == std::vector<std::string>{"panda_joint1"});
    CHECK(s.group("arm")->joint_lines == std::vector<int>{3});
    CHECK(s.group("arm")->chains.empty());
    CHECK(s.group("ghost") == nullptr);
    CHECK(s.passive_joints.empty());
    // Using a skipped group says why it was skipped.
    REQUIRE_THROWS_WITH(s.expand("ghost"), "group 'ghost' was skipped: " + ghost);
    REQUIRE_THROWS_WITH(planning_chain(s, panda(), "ghost"), "group 'ghost' was skipped: " + ghost);
  }
  SECTION("a joint or link listed twice in a group is kept once") {
    const auto f = tmp.write("twice.srdf", R"(<robot name="panda">
  <group name="arm">
    <joint name="panda_joint1"/>
    <joint name="panda_joint2"/>
    <joint name="panda_joint1"/>
    <link name="panda_link1"/>
    <link name="panda_link1"/>
  </group>
</robot>)");
    const Srdf s = read_srdf(f);
    CHECK(s.warnings == std::vector<std::string>{
                            f.string() + ": line 5: <group name='arm'>: <joint name='panda_joint1'>: listed twice (first "
                                         "at line 3); kept once",
                            f.string() + ": line 7: <group name='arm'>: <link name='panda_link1'>: listed twice (first "
                                         "at line 6); kept once"});
    CHECK(s.group("arm")->joints == std::vector<std::string>{"panda_joint1", "panda_joint2"});
    CHECK(s.group("arm")->links == std::vector<std::string>{"panda_link1"});
  }
  SECTION("a group_state without a group; a joint listed twice in a state (the last value wins)") {
    const auto f = tmp.write("nogroup.srdf", R"(<robot name="panda">
  <group_state name="half_sitting">
    <joint name="panda_joint1" value="0.25"/>
    <joint name="panda_joint1" value="0.5"/>
    <joint name="panda_joint2" value="-0.5"/>
  </group_state>
</robot>)");
    const Srdf s = read_srdf(f);
    CHECK(s.warnings == std::vector<std::string>{
                            f.string() + ": line 2: <group_state name='half_sitting'>: no group attribute; its joints "
                                         "are read by name (a state of no group)",
                            f.string() + ": line 4: <group_state name='half_sitting'>: <joint name='panda_joint1'>: "
                                         "listed twice (first at line 3); the last value, 0.5, is used"});
    REQUIRE(s.group_state("half_sitting") != nullptr);
    CHECK(s.group_state("half_sitting")->group.empty());
    CHECK(s.group_state("half_sitting")->joints.at("panda_joint1") == 0.5);
    CHECK(s.group_state("half_sitting")->joint_lines.at("panda_joint1") == 4);
    Srdf checked = s;
    CHECK(check_srdf(checked, panda()).empty());  // nothing more: the state of no group stays
    CHECK(checked.warnings == s.warnings);
    CHECK(checked.group_state("half_sitting")->joints.size() == 2);
  }
  SECTION("unknown subgroups, and subgroups that were skipped, are left out; a group left with none is skipped") {
    const auto f = tmp.write("sub.srdf", R"(<robot name="panda">
  <group name="arm"><joint name="panda_joint1"/></group>
  <group name="both"><group name="arm"/><group name="hand"/></group>
  <group name="legs"><joint name="leg_joint"/></group>
  <group name="walk"><group name="legs"/></group>
  <group name="all"><group name="walk"/><group name="arm"/></group>
</robot>)");
    const Srdf s = against_panda(f, w);
    CHECK(w == std::vector<std::string>{
                   f.string() + ": line 4: <group name='legs'>: <joint name='leg_joint'>: unknown joint 'leg_joint'; "
                                "skipped",
                   f.string() + ": line 3: <group name='both'>: <group name='hand'>: unknown group 'hand'; skipped",
                   f.string() + ": line 4: <group name='legs'>: nothing of it is left (see the warnings above); group "
                                "skipped",
                   f.string() + ": line 5: <group name='walk'>: <group name='legs'>: group 'legs' was skipped; left out",
                   f.string() + ": line 5: <group name='walk'>: nothing of it is left (see the warnings above); group "
                                "skipped",
                   f.string() + ": line 6: <group name='all'>: <group name='walk'>: group 'walk' was skipped; left "
                                "out"});
    CHECK(s.group("both")->subgroups == std::vector<std::string>{"arm"});
    CHECK(s.group("all")->subgroups == std::vector<std::string>{"arm"});
    CHECK(s.expand("all").joints == std::vector<std::string>{"panda_joint1"});
    // expand() without the check still finds the unknown one.
    REQUIRE_THROWS_WITH(read_srdf(f).expand("both"),
                        Contains("sub.srdf: line 3: <group name='both'>: unknown subgroup 'hand'"));
  }
  SECTION("a subgroup cycle is warned of, and an error where the group is used") {
    const auto f = tmp.write("cycle.srdf", R"(<robot name="panda">
  <group name="a"><group name="b"/></group>
  <group name="b"><joint name="panda_joint1"/><group name="c"/></group>
  <group name="c"><group name="a"/></group>
  <group name="self"><group name="self"/></group>
</robot>)");
    const Srdf s = against_panda(f, w);
    REQUIRE(w.size() == 4);
    CHECK(w[0] == f.string() + ": line 4: <group name='c'>: subgroup cycle 'a' -> 'b' -> 'c' -> 'a'; group 'a' cannot "
                               "be used");
    CHECK_THAT(w[1], Contains("subgroup cycle 'b' -> 'c' -> 'a' -> 'b'; group 'b' cannot be used"));
    CHECK_THAT(w[3], Contains("line 5: <group name='self'>: subgroup cycle 'self' -> 'self'; group 'self' cannot be used"));
    REQUIRE_THROWS_AS(s.expand("a"), GeometryError);
    REQUIRE_THROWS_WITH(s.expand("a"),
                        Contains("cycle.srdf: line 4: <group name='c'>: subgroup cycle 'a' -> 'b' -> 'c' -> 'a'"));
    REQUIRE_THROWS_WITH(s.expand("b"), Contains("subgroup cycle 'b' -> 'c' -> 'a' -> 'b'"));
    REQUIRE_THROWS_WITH(s.expand("self"), Contains("line 5: <group name='self'>: subgroup cycle 'self' -> 'self'"));
  }
  SECTION("a struct built in code has no lines to name") {
    Srdf s;
    s.file = "built.srdf";
    s.disabled.push_back({"panda_link0", "nope", "", 0});
    CHECK(check_srdf(s, panda()) ==
          std::vector<std::string>{"built.srdf: <disable_collisions link1='panda_link0' link2='nope'>: unknown link "
                                   "'nope'; pair skipped"});
    CHECK(s.disabled.empty());
  }
}

TEST_CASE("check_srdf reads a chain whose base the URDF lacks from the URDF's root, when that moves the same joints",
          "[srdf]") {
  TempDir tmp;
  const UrdfInfo arm = RobotModel::inspect(srdf_robots() / "talos_data/robots/talos_left_arm.urdf");
  REQUIRE(arm.root == "arm_left_1_link");
  const auto f = tmp.write("chains.srdf", R"(<robot name="talos">
  <group name="other_joints">
    <joint name="arm_left_3_joint"/>
    <chain base_link="torso_2_link" tip_link="wrist_left_ft_tool_link"/>
  </group>
  <group name="chain_only"><chain base_link="torso_2_link" tip_link="arm_left_4_link"/></group>
  <group name="no_joint"><chain base_link="torso_2_link" tip_link="arm_left_1_link"/></group>
</robot>)");
  Srdf s = read_srdf(f);
  const auto w = check_srdf(s, arm);
  const std::string other = f.string() +
                            ": line 4: <group name='other_joints'>: <chain base_link='torso_2_link' "
                            "tip_link='wrist_left_ft_tool_link'>: unknown link 'torso_2_link'; the chain from the "
                            "URDF's root 'arm_left_1_link' to 'wrist_left_ft_tool_link' moves 'arm_left_2_joint', "
                            "'arm_left_3_joint', 'arm_left_4_joint', 'arm_left_5_joint', 'arm_left_6_joint', "
                            "'arm_left_7_joint', not the group's joints 'arm_left_3_joint': group skipped";
  CHECK(w == std::vector<std::string>{
                 other,
                 f.string() + ": line 6: <group name='chain_only'>: <chain base_link='torso_2_link' "
                              "tip_link='arm_left_4_link'>: unknown link 'torso_2_link'; read from the URDF's root "
                              "'arm_left_1_link' (the chain from the URDF's root 'arm_left_1_link' to 'arm_left_4_link' "
                              "moves 'arm_left_2_joint', 'arm_left_3_joint', 'arm_left_4_joint')",
                 f.string() + ": line 7: <group name='no_joint'>: <chain base_link='torso_2_link' "
                              "tip_link='arm_left_1_link'>: unknown link 'torso_2_link'; the chain from the URDF's root "
                              "'arm_left_1_link' to 'arm_left_1_link' moves no joint: group skipped"});
  CHECK(s.group("other_joints") == nullptr);
  REQUIRE(s.skipped_element(SrdfSkipped::Kind::group, "other_joints") != nullptr);
  CHECK(s.skipped_element(SrdfSkipped::Kind::group, "other_joints")->reason == other);
  using Chain = std::pair<std::string, std::string>;
  REQUIRE(s.group("chain_only") != nullptr);
  CHECK(s.group("chain_only")->chains == std::vector<Chain>{{"arm_left_1_link", "arm_left_4_link"}});
  CHECK(planning_chain(s, arm, "chain_only").joints ==
        std::vector<std::string>{"arm_left_2_joint", "arm_left_3_joint", "arm_left_4_joint"});
}

TEST_CASE("talos.srdf, written for the whole humanoid, reads with the URDF of the left arm alone", "[srdf]") {
  const fs::path file = srdf_robots() / "talos_data/srdf/talos.srdf";
  const UrdfInfo arm = RobotModel::inspect(srdf_robots() / "talos_data/robots/talos_left_arm.urdf");
  Srdf s = read_srdf(file);
  CHECK(s.warnings.empty());
  const auto w = check_srdf(s, arm);
  CHECK(w == s.warnings);
  CHECK(well_formed(w, file));
  auto has = [&](const std::string& line) {
    const bool found = std::find(w.begin(), w.end(), file.string() + ": " + line) != w.end();
    if (!found) UNSCOPED_INFO("missing: " << line);
    return found;
  };
  // Today's refusal, now a warning: the legs, the torso and the right arm
  // are not in this URDF.
  CHECK(has("line 12: <group name='r_leg'>: <chain base_link='base_link' tip_link='right_sole_link'>: unknown links "
            "'base_link' and 'right_sole_link'; chain skipped"));
  CHECK(has("line 5: <group name='r_leg'>: <joint name='leg_right_1_joint'>: unknown joint 'leg_right_1_joint'; "
            "skipped"));
  CHECK(has("line 4: <group name='r_leg'>: nothing of it is left (see the warnings above); group skipped"));
  // The left arm: its chain starts at the torso, which this URDF lacks; from
  // the URDF's root it moves exactly the group's other known joints.
  CHECK(has("line 37: <group name='l_arm'>: <joint name='arm_left_1_joint'>: unknown joint 'arm_left_1_joint'; "
            "skipped"));
  CHECK(has("line 46: <group name='l_arm'>: <chain base_link='torso_2_link' tip_link='wrist_left_ft_tool_link'>: "
            "unknown link 'torso_2_link'; read from the URDF's root 'arm_left_1_link' (the chain from the URDF's root "
            "'arm_left_1_link' to 'wrist_left_ft_tool_link' moves 'arm_left_2_joint', 'arm_left_3_joint', "
            "'arm_left_4_joint', 'arm_left_5_joint', 'arm_left_6_joint', 'arm_left_7_joint', the group's other "
            "joints)"));
  CHECK(has("line 59: <group name='all'>: <group name='r_arm'>: group 'r_arm' was skipped; left out"));
  CHECK(has("line 65: <group name='all_legs'>: nothing of it is left (see the warnings above); group skipped"));
  CHECK(has("line 104: <group_state name='half_sitting' group='all'>: <joint name='root_joint'>: unknown joint "
            "'root_joint'; skipped"));
  CHECK(has("line 101: <passive_joint name='gripper_right_motor_single_joint'>: unknown joint "
            "'gripper_right_motor_single_joint'; skipped"));
  CHECK(has("line 196: <disable_collisions link1='arm_left_1_link' link2='arm_right_1_link'>: unknown link "
            "'arm_right_1_link'; pair skipped"));

  std::vector<std::string> groups, skipped;
  for (const auto& g : s.groups) groups.push_back(g.name);
  for (const auto& k : s.skipped)
    if (k.kind == SrdfSkipped::Kind::group) skipped.push_back(k.name);
  CHECK(groups == std::vector<std::string>{"l_arm", "all", "all_arms", "all_arms_torso", "l_arm_torso"});
  CHECK(skipped == std::vector<std::string>{"r_leg", "l_leg", "r_arm", "head", "torso", "all_legs", "r_arm_torso"});
  // The feet's end effectors name links of the legs.
  CHECK(s.skipped_element(SrdfSkipped::Kind::end_effector, "r_foot") != nullptr);
  CHECK(s.end_effectors.empty());
  const PlanningChain c = planning_chain(s, arm, "l_arm");
  CHECK(c.base == "arm_left_1_link");
  CHECK(c.tip == "wrist_left_ft_tool_link");
  CHECK(c.joints == std::vector<std::string>{"arm_left_2_joint", "arm_left_3_joint", "arm_left_4_joint",
                                             "arm_left_5_joint", "arm_left_6_joint", "arm_left_7_joint"});
  for (const char* g : {"all", "all_arms", "all_arms_torso", "l_arm_torso"})
    CHECK(planning_chain(s, arm, g).joints == c.joints);
  // The state keeps the arm's joints (Pinocchio reads them by name).
  REQUIRE(s.group_state("half_sitting") != nullptr);
  CHECK(s.group_state("half_sitting")->joints.size() == 6);
  CHECK(s.group_state("half_sitting")->joints.at("arm_left_4_joint") == Approx(-0.525366));
  CHECK(s.passive_joints.size() == 6);  // the left gripper's
  for (const auto& p : s.disabled) {
    CHECK(arm.link(p.link1) != nullptr);
    CHECK(arm.link(p.link2) != nullptr);
  }
  CHECK(s.disabled.size() < 459);
  CHECK(s.disabled.size() + static_cast<std::size_t>(std::count_if(w.begin(), w.end(), [](const std::string& x) {
          return x.find("<disable_collisions") != std::string::npos;
        })) == 459);
}
