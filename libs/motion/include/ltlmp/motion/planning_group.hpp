#pragma once
// The planning chain an SRDF group stands for: its moving joints (a group's
// <chain>, or its <joint>s with subgroups expanded), the chain's base and
// tip in the URDF, and the tool: the end effector whose parent_group is the
// group (else one whose group is it and has no parent group), else the tip.
#include <string>
#include <vector>

#include "ltlmp/motion/robot_model.hpp"
#include "ltlmp/motion/srdf.hpp"

namespace ltlmp::motion {

struct PlanningChain {
  std::vector<std::string> joints;  // movable joints, base to tip
  std::string base, tip, tool;
};

// Throws GeometryError naming the SRDF and the group when the group is
// unknown, has several chains or no movable joint, or its joints are not
// one chain.
[[nodiscard]] PlanningChain planning_chain(const Srdf& srdf, const UrdfInfo& urdf, const std::string& group);

}  // namespace ltlmp::motion
