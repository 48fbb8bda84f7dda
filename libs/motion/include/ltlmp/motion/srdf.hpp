#pragma once
// MoveIt's Semantic Robot Description Format (SRDF): planning groups, end
// effectors, named group states and the self-collision pairs to skip. Read
// with tinyxml2; the names are checked against the URDF by the caller
// (check_srdf) so that every error names the SRDF file and the element.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ltlmp::motion {

struct SrdfGroup {
  std::string name;
  std::vector<std::pair<std::string, std::string>> chains;  // <chain base_link= tip_link=/>
  std::vector<std::string> joints;                          // <joint name=/>
  std::vector<std::string> links;                           // <link name=/>
  std::vector<std::string> subgroups;                       // <group name=/>
  int line = 0;  // of <group> in the SRDF (0: not read from a file), for messages
};

struct SrdfEndEffector {
  std::string name, parent_link, group, parent_group;  // parent_group may be empty
  int line = 0;
};

struct SrdfGroupState {
  std::string name, group;
  std::map<std::string, double> joints;  // joint name -> value (first value of <joint value="...">)
  int line = 0;
};

struct SrdfPair {
  std::string link1, link2, reason;
  int line = 0;
};

struct Srdf {
  std::filesystem::path file;
  std::string robot_name;
  std::vector<SrdfGroup> groups;
  std::vector<SrdfEndEffector> end_effectors;
  std::vector<SrdfGroupState> group_states;
  std::vector<SrdfPair> disabled;  // <disable_collisions link1= link2= reason=/>
  std::vector<std::string> passive_joints;
  std::vector<std::pair<std::string, std::string>> virtual_joints;  // name, type (ignored for planning)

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
// required attribute, or a group_state value is not a finite number.
[[nodiscard]] Srdf read_srdf(const std::filesystem::path& file);

// Checks every name the SRDF uses against the URDF's links and joints:
// disable_collisions links, group links/joints/chain ends/subgroups, end
// effector parent links and groups, group_state groups and joints. Throws
// GeometryError "FILE: line N: <element ...>: unknown link 'x'" on the first
// unknown name (and the subgroup cycles expand() finds). The SRDF's virtual
// joints count as joints, as MoveIt adds them to the model (the PR2's groups
// name its "world_joint"); passive joints are checked too. `robot_name`
// mismatches are not errors.
void check_srdf(const Srdf& srdf, const std::vector<std::string>& urdf_links,
                const std::vector<std::string>& urdf_joints);

// Some published SRDFs name joints and links with the robot's name as a
// prefix ("baxter/head_pan" in example-robot-data's Baxter SRDF, whose URDF
// says "head_pan"). Every name "ROBOT/x" (ROBOT: the SRDF's robot name) that
// the URDF lacks while it has "x" becomes "x"; returns how many were renamed.
// Call before check_srdf.
std::size_t strip_robot_prefix(Srdf& srdf, const std::vector<std::string>& urdf_links,
                               const std::vector<std::string>& urdf_joints);

}  // namespace ltlmp::motion
