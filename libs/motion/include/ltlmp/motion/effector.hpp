#pragma once
// The arms of a robot description and the end effector at the tip of each
// (docs/robots.md "Arms and grippers found"): what `ltlmp robot` prints and
// `ltlmp scene init` writes into a scenario. From the SRDF's groups and end
// effectors when it has usable ones (as MoveIt's Setup Assistant writes
// them), else from the URDF's tree alone: an arm is a run of at least four
// movable joints that no other arm or head shares; its end effector is what
// hangs below the last one. Finger joints are the ones named like fingers
// (finger, gripper, hand, thumb, jaw, claw, knuckle), mimic joints and the
// joints others mimic.
//
// The end effector is measured, not assumed: two fingers (each on its own
// joint: Panda, PR2, Baxter), or two jaws fixed in the geometry with a free
// slot between them (a rigid gripper's boxes), or neither (a flange, a
// multi-finger hand held still): a rigid effector holds what its front face
// touches. Its tool frame: z the approach (from the palm towards the
// fingers), y the closing axis, the origin where a grasp holds an object
// (between the fingertips, in the slot, on the front face).
#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ltlmp/motion/resources.hpp"
#include "ltlmp/motion/srdf.hpp"

namespace ltlmp::motion {

struct Effector {
  enum class Kind { fingers, jaws, rigid };
  Kind kind = Kind::rigid;
  std::string palm;  // the link the tool frame is given in (the fingers' parent, or the arm's last link)
  std::array<std::vector<std::string>, 2> fingers;  // Kind::fingers: each finger's links with geometry, its tip last
  std::vector<std::string> links;   // every link of the effector with collision geometry
  std::vector<std::string> joints;  // its movable joints (frozen at the state while planning)
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();  // tool frame in palm's frame (z approach, y closing)
  // The gap between the fingertips (or the jaws) at the state it is frozen
  // in, and the widest the finger joints' limits give; 0 for rigid.
  double opening = 0.0, max_opening = 0.0;
  std::vector<std::string> driving;  // fingers: the joints that open them
  double reach = 0.0;    // how far back from the tool point the fingers or jaws reach (m)
  // How far the effector reaches below the tool point in a side grasp
  // (along -(approach x closing)): a side grasp holds an object at least
  // this high, or the effector meets what it stands on.
  double below = 0.0;
  std::string why;       // how it was identified, one line
};
[[nodiscard]] const char* to_string(Effector::Kind k);

struct ArmFound {
  std::string name;   // the SRDF group's name, or made from the links: "arm", "left", "right"
  std::string group;  // the SRDF group it came from; empty: from the URDF's tree
  std::string base, tip;  // the chain: base link (the URDF's root) and the link after its last joint
  std::vector<std::string> joints;  // the movable joints that plan, base to tip
  Effector effector;
  std::string state;  // an SRDF group_state giving every chain joint (the home), if any
  std::vector<std::string> notes;  // what was read leniently or chosen, one line each
};

struct FindOptions {
  // SRDF groups to use, or (without an SRDF, or for a name no group has)
  // names of arms found in the URDF ("left", "right", "arm") or tip links.
  // Empty: the SRDF's arm groups, else every arm the URDF has.
  std::vector<std::string> groups;
  std::optional<std::string> base_link, tool_link;  // one chain, given
  PackagePaths packages;
  // Joint values to freeze the description in while measuring (an SRDF state's).
  std::map<std::string, double> frozen;
};

// Throws GeometryError when the description has no arm (no run of >= 3
// movable joints) or a group or link named in `options` is not one.
[[nodiscard]] std::vector<ArmFound> find_arms(const std::filesystem::path& urdf, const Srdf* srdf,
                                              const FindOptions& options = {});

}  // namespace ltlmp::motion
