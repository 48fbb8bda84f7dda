// SRDF reading: the published SRDFs of example-robot-data parse to the
// counts grep finds in them and name only links and joints of their URDFs;
// malformed or inconsistent files fail with a message that names the file,
// the line and the element.
#include <unistd.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "ltlmp/motion/errors.hpp"
#include "ltlmp/motion/srdf.hpp"

namespace fs = std::filesystem;
using namespace ltlmp::motion;
using Catch::Contains;

namespace {

fs::path robots() { return fs::path(LTLMP_SOURCE_DIR) / "data/robots/example-robot-data/robots"; }

struct UrdfNames {
  std::vector<std::string> links, joints;
};

UrdfNames urdf_names(const fs::path& urdf) {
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

// The panda's names, enough for the bad-name cases below.
const std::vector<std::string> panda_links = {"panda_link0", "panda_link1", "panda_hand", "panda_leftfinger"};
const std::vector<std::string> panda_joints = {"panda_joint1", "panda_joint2", "panda_finger_joint1"};

void check_against_panda(const fs::path& file) { check_srdf(read_srdf(file), panda_links, panda_joints); }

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
      {"ur_description/srdf/ur3_gripper.srdf", {0, 17, 0}},
      {"ur_description/srdf/ur5.srdf", {0, 10, 0}},
      {"ur_description/srdf/ur5_gripper.srdf", {0, 17, 0}},
      {"ur_description/srdf/ur5_joint_limited_robot.srdf", {0, 13, 0}},
  };
  REQUIRE(fs::is_directory(robots()));
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(robots()))
    if (e.path().extension() == ".srdf") found.push_back(fs::relative(e.path(), robots()).generic_string());
  std::sort(found.begin(), found.end());
  std::vector<std::string> listed;
  for (const auto& [rel, counts] : expected) listed.push_back(rel);
  // A new SRDF in the tree must be added to the table, not silently skipped.
  CHECK(found == listed);

  for (const auto& [rel, counts] : expected) {
    INFO(rel);
    const Srdf s = read_srdf(robots() / rel);
    CHECK(s.file == robots() / rel);
    CHECK(s.groups.size() == counts.groups);
    CHECK(s.disabled.size() == counts.disabled);
    CHECK(s.group_states.size() == counts.group_states);
  }
}

TEST_CASE("panda.srdf: groups and default state and end effector and disabled pairs", "[srdf]") {
  const Srdf s = read_srdf(robots() / "panda_description/srdf/panda.srdf");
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
  const Srdf s = read_srdf(robots() / "pr2_description/srdf/pr2.srdf");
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
    const UrdfNames n = urdf_names(robots() / urdf);
    CHECK_NOTHROW(check_srdf(read_srdf(robots() / srdf), n.links, n.joints));
  }
}

TEST_CASE("baxter_manipulation.srdf prefixes its joint names with baxter/ unlike baxter.urdf", "[srdf]") {
  // The published pair disagrees: the SRDF's group "whole_body" and state
  // "neutral" name "baxter/head_pan", ..., the URDF "head_pan", .... Its
  // collision pairs do name the URDF's links.
  const UrdfNames n = urdf_names(robots() / "baxter_description/urdf/baxter.urdf");
  Srdf s = read_srdf(robots() / "baxter_description/srdf/baxter_manipulation.srdf");
  REQUIRE_THROWS_WITH(check_srdf(s, n.links, n.joints),
                      Contains("baxter_manipulation.srdf: line 17: <group name='whole_body'>: "
                               "<joint name='baxter/head_pan'>: unknown joint 'baxter/head_pan'"));
  // strip_robot_prefix reads them as the URDF's names: 19 in the group,
  // 19 in the state; the links were right already.
  Srdf fixed = s;
  CHECK(strip_robot_prefix(fixed, n.links, n.joints) == 38);
  CHECK_NOTHROW(check_srdf(fixed, n.links, n.joints));
  CHECK(fixed.expand("whole_body").joints.front() == "head_pan");
  CHECK(fixed.group_state("neutral")->joints.count("right_s0") == 1);
  s.groups.clear();
  s.group_states.clear();
  CHECK_NOTHROW(check_srdf(s, n.links, n.joints));
}

TEST_CASE("expand() flattens subgroups", "[srdf]") {
  const Srdf s = read_srdf(robots() / "panda_description/srdf/panda.srdf");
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
  CHECK_NOTHROW(check_srdf(s, {"base", "l1", "l2"}, {"j1"}));  // "world" is the virtual joint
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
  SECTION("duplicate group") {
    const auto f = tmp.write("dup.srdf", "<robot name='r'>\n<group name='arm'/>\n<group name='arm'/>\n</robot>");
    REQUIRE_THROWS_WITH(read_srdf(f),
                        Contains("dup.srdf: line 3: <group name='arm'>: duplicate group (first at line 2)"));
  }
  SECTION("virtual joint of an unknown type") {
    const auto f = tmp.write("vj.srdf",
                             "<robot name='r'><virtual_joint name='w' type='revolute' parent_frame='odom' "
                             "child_link='base'/></robot>");
    REQUIRE_THROWS_WITH(read_srdf(f), Contains("vj.srdf: line 1: <virtual_joint name='w'>: type 'revolute'"));
  }
}

TEST_CASE("check_srdf names the first unknown link or joint or group", "[srdf]") {
  TempDir tmp;
  SECTION("unknown link in disable_collisions") {
    const auto f = tmp.write("pairs.srdf", R"(<robot name="panda">
  <disable_collisions link1="panda_link0" link2="panda_link1" reason="Adjacent"/>
  <disable_collisions link1="panda_hand" link2="nope" reason="Never"/>
</robot>)");
    REQUIRE_THROWS_AS(check_against_panda(f), GeometryError);
    REQUIRE_THROWS_WITH(check_against_panda(f),
                        Contains("pairs.srdf: line 3: <disable_collisions link1='panda_hand' link2='nope'>: "
                                 "unknown link 'nope'"));
  }
  SECTION("unknown joint in group_state") {
    const auto f = tmp.write("state.srdf", R"(<robot name="panda">
  <group name="arm"><joint name="panda_joint1"/></group>
  <group_state name="home" group="arm">
    <joint name="panda_joint1" value="0"/>
    <joint name="panda_joint9" value="0"/>
  </group_state>
</robot>)");
    REQUIRE_THROWS_WITH(check_against_panda(f), Contains("state.srdf: line 3: <group_state name='home' group='arm'>: "
                                                         "<joint name='panda_joint9'>: unknown joint 'panda_joint9'"));
  }
  SECTION("unknown group in group_state") {
    const auto f = tmp.write("stategroup.srdf", "<robot name='panda'><group_state name='home' group='legs'/></robot>");
    REQUIRE_THROWS_WITH(check_against_panda(f), Contains("stategroup.srdf: line 1: <group_state name='home' "
                                                         "group='legs'>: unknown group 'legs'"));
  }
  SECTION("unknown group and parent link in end_effector") {
    const auto f = tmp.write("ee.srdf", R"(<robot name="panda">
  <group name="hand"><joint name="panda_finger_joint1"/></group>
  <end_effector name="tool" parent_link="panda_hand" group="gripper"/>
</robot>)");
    REQUIRE_THROWS_WITH(
        check_against_panda(f),
        Contains("ee.srdf: line 3: <end_effector name='tool' group='gripper'>: unknown group 'gripper'"));
    const auto link = tmp.write("eelink.srdf", R"(<robot name="panda">
  <group name="hand"><joint name="panda_finger_joint1"/></group>
  <end_effector name="tool" parent_link="panda_hand_tcp" group="hand" parent_group="arm"/>
</robot>)");
    REQUIRE_THROWS_WITH(check_against_panda(link), Contains("eelink.srdf: line 3: <end_effector name='tool' "
                                                            "parent_link='panda_hand_tcp'>: unknown link "
                                                            "'panda_hand_tcp'"));
    const auto parent = tmp.write("eeparent.srdf", R"(<robot name="panda">
  <group name="hand"><joint name="panda_finger_joint1"/></group>
  <end_effector name="tool" parent_link="panda_hand" group="hand" parent_group="arm"/>
</robot>)");
    REQUIRE_THROWS_WITH(check_against_panda(parent), Contains("<end_effector name='tool' parent_group='arm'>: "
                                                              "unknown group 'arm'"));
  }
  SECTION("unknown names in groups") {
    const auto chain = tmp.write("chain.srdf", R"(<robot name="panda">
  <group name="arm"><chain base_link="panda_link0" tip_link="x"/></group>
</robot>)");
    REQUIRE_THROWS_WITH(check_against_panda(chain),
                        Contains("chain.srdf: line 2: <group name='arm'>: <chain tip_link='x'>: unknown link 'x'"));
    const auto joint =
        tmp.write("joint.srdf", "<robot name='panda'><group name='arm'><joint name='j9'/></group></robot>");
    REQUIRE_THROWS_WITH(check_against_panda(joint),
                        Contains("<group name='arm'>: <joint name='j9'>: unknown joint 'j9'"));
    const auto link = tmp.write("link.srdf", "<robot name='panda'><group name='arm'><link name='l9'/></group></robot>");
    REQUIRE_THROWS_WITH(check_against_panda(link), Contains("<group name='arm'>: <link name='l9'>: unknown link 'l9'"));
    const auto passive = tmp.write("passive.srdf", "<robot name='panda'><passive_joint name='j9'/></robot>");
    REQUIRE_THROWS_WITH(check_against_panda(passive),
                        Contains("passive.srdf: <passive_joint name='j9'>: unknown joint 'j9'"));
  }
  SECTION("unknown subgroup") {
    const auto f = tmp.write("sub.srdf", R"(<robot name="panda">
  <group name="arm"><joint name="panda_joint1"/></group>
  <group name="both"><group name="arm"/><group name="hand"/></group>
</robot>)");
    REQUIRE_THROWS_WITH(check_against_panda(f),
                        Contains("sub.srdf: line 3: <group name='both'>: <group name='hand'>: unknown group 'hand'"));
    // expand() finds it too, without the URDF.
    REQUIRE_THROWS_WITH(read_srdf(f).expand("both"),
                        Contains("sub.srdf: line 3: <group name='both'>: unknown subgroup 'hand'"));
  }
  SECTION("subgroup cycle") {
    const auto f = tmp.write("cycle.srdf", R"(<robot name="panda">
  <group name="a"><group name="b"/></group>
  <group name="b"><joint name="panda_joint1"/><group name="c"/></group>
  <group name="c"><group name="a"/></group>
  <group name="self"><group name="self"/></group>
</robot>)");
    const Srdf s = read_srdf(f);
    REQUIRE_THROWS_AS(s.expand("a"), GeometryError);
    REQUIRE_THROWS_WITH(s.expand("a"),
                        Contains("cycle.srdf: line 4: <group name='c'>: subgroup cycle 'a' -> 'b' -> 'c' -> 'a'"));
    REQUIRE_THROWS_WITH(s.expand("b"), Contains("subgroup cycle 'b' -> 'c' -> 'a' -> 'b'"));
    REQUIRE_THROWS_WITH(s.expand("self"), Contains("line 5: <group name='self'>: subgroup cycle 'self' -> 'self'"));
    REQUIRE_THROWS_WITH(check_srdf(s, panda_links, panda_joints), Contains("cycle.srdf: line 4: <group name='c'>"));
  }
  SECTION("a struct built in code has no lines to name") {
    Srdf s;
    s.file = "built.srdf";
    s.disabled.push_back({"panda_link0", "nope", "", 0});
    REQUIRE_THROWS_WITH(check_srdf(s, panda_links, panda_joints),
                        "built.srdf: <disable_collisions link1='panda_link0' link2='nope'>: unknown link 'nope'");
  }
}
