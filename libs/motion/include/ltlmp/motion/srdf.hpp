#pragma once
// MoveIt's Semantic Robot Description Format (SRDF): planning groups, end
// effectors, named group states and the self-collision pairs to skip. Read
// with tinyxml2; the names are checked against the URDF by the caller
// (check_srdf). Published SRDFs are lax (an SRDF written for the whole robot
// read with a URDF of one arm, a group_state without its group): what MoveIt's
// srdfdom and Pinocchio read, ltlmp reads too, and what they would skip it
// skips, each with one warning line that names the file, the line and the
// element (Srdf::warnings, docs/robots.md "SRDF"). Only a file that cannot be
// read (missing, not XML, no <robot> root, a missing attribute, a value that
// is not a number) is an error.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ltlmp/motion/robot_model.hpp"

namespace ltlmp::motion {

struct SrdfGroup {
  std::string name;
  std::vector<std::pair<std::string, std::string>> chains;  // <chain base_link= tip_link=/>
  std::vector<std::string> joints;                          // <joint name=/>
  std::vector<std::string> links;                           // <link name=/>
  std::vector<std::string> subgroups;                       // <group name=/>
  int line = 0;  // of <group> in the SRDF (0: not read from a file), for messages
  // The line of each entry above, index for index (read_srdf fills them; a
  // group built in code may leave them short: messages then name `line`).
  std::vector<int> chain_lines, joint_lines, link_lines, subgroup_lines;
};

struct SrdfEndEffector {
  std::string name, parent_link, group, parent_group;  // parent_group may be empty
  int line = 0;
};

struct SrdfGroupState {
  // `group` is empty for a state of no group: one written without a group
  // attribute, or whose group the URDF has nothing of (check_srdf); its
  // joints are read by name, as Pinocchio reads every state.
  std::string name, group;
  std::map<std::string, double> joints;  // joint name -> value (first value of <joint value="...">)
  std::map<std::string, int> joint_lines;  // joint name -> line of its (last) <joint>; may be empty
  int line = 0;
};

struct SrdfPair {
  std::string link1, link2, reason;
  int line = 0;
};

// An element check_srdf left out, and why (its warning line), so that a
// scenario naming it can say why it is not there.
struct SrdfSkipped {
  enum class Kind { group, group_state, end_effector };
  Kind kind = Kind::group;
  std::string name;
  std::string reason;  // the warning that skipped it ("FILE: line N: <group name='x'>: ...; group skipped")
};

struct Srdf {
  std::filesystem::path file;
  std::string robot_name;
  std::vector<SrdfGroup> groups;
  std::vector<SrdfEndEffector> end_effectors;
  std::vector<SrdfGroupState> group_states;
  std::vector<SrdfPair> disabled;  // <disable_collisions link1= link2= reason=/>
  std::vector<std::string> passive_joints;
  std::vector<int> passive_joint_lines;  // index for index; may be short (then no line is named)
  std::vector<std::pair<std::string, std::string>> virtual_joints;  // name, type (ignored for planning)

  // What was read leniently or skipped, one line each, in the order found:
  // "FILE: line N: <element ...>: what was wrong; what was done". read_srdf
  // adds what the file alone shows (a group_state without a group, a joint
  // listed twice), strip_robot_prefix and check_srdf what the URDF shows.
  std::vector<std::string> warnings;
  // The groups, group states and end effectors check_srdf left out.
  std::vector<SrdfSkipped> skipped;
  // Why the group (group state, end effector) of that name was left out, or
  // nullptr when it was not.
  [[nodiscard]] const SrdfSkipped* skipped_element(SrdfSkipped::Kind kind, const std::string& name) const;

  [[nodiscard]] const SrdfGroup* group(const std::string& name) const;
  [[nodiscard]] const SrdfGroupState* group_state(const std::string& name) const;
  // Every joint and link of a group with its subgroups expanded (recursively;
  // a cycle is an error), and its chains' base and tip. Throws GeometryError
  // for an unknown group or subgroup.
  struct Expanded {
    std::vector<std::pair<std::string, std::string>> chains;
    std::vector<std::string> joints;
    std::vector<std::string> links;
  };
  [[nodiscard]] Expanded expand(const std::string& group) const;
};

// Parses an SRDF file. Throws GeometryError "FILE: line N: <element>: what"
// when the file is missing, not XML, has no <robot> root, an element lacks a
// required attribute, a group_state value is not a finite number, or a
// virtual joint has a type MoveIt cannot build. Warns (Srdf::warnings) of a
// group_state without a group attribute (read as a state of no group), a
// joint or link listed twice in a group (kept once) or a joint twice in a
// group_state (the last value wins), and a second group of a name (skipped).
[[nodiscard]] Srdf read_srdf(const std::filesystem::path& file);

// Reads the SRDF against its URDF as srdfdom and Pinocchio do: first
// strip_robot_prefix, then every name is checked, and what the URDF lacks is
// left out of `srdf` with one warning each (appended to srdf.warnings, and
// returned):
// - a group's unknown joint, link or subgroup (or a subgroup left out) is
//   skipped; a <chain> whose tip is unknown, or that is no chain of the URDF,
//   is skipped; a <chain> whose base_link is unknown is read from the URDF's
//   root when that chain moves exactly the group's other known movable
//   joints (or the group has none), else the group is skipped; a group left
//   with nothing is skipped (SrdfSkipped);
// - a group_state's unknown joint is skipped (a state left with no joint is
//   skipped); one whose group is unknown or skipped is read as a state of no
//   group (its joints by name, as Pinocchio does);
// - an end effector naming an unknown link or group, an unknown passive
//   joint, a disable_collisions pair naming an unknown link are skipped;
// - a subgroup cycle is warned of (expand() and planning_chain throw when
//   such a group is used).
// The SRDF's virtual joints count as joints, as MoveIt adds them to the model
// (the PR2's groups name its "world_joint"). `robot_name` mismatches are not
// warned of. Never throws for a name.
std::vector<std::string> check_srdf(Srdf& srdf, const UrdfInfo& urdf);

// Some published SRDFs name joints and links with the robot's name as a
// prefix ("baxter/head_pan" in example-robot-data's Baxter SRDF, whose URDF
// says "head_pan"). Every name "ROBOT/x" (ROBOT: the SRDF's robot name) that
// the URDF lacks while it has "x" becomes "x"; returns how many were renamed,
// with one warning per element that had such names. check_srdf calls it.
std::size_t strip_robot_prefix(Srdf& srdf, const std::vector<std::string>& urdf_links,
                               const std::vector<std::string>& urdf_joints);

}  // namespace ltlmp::motion
