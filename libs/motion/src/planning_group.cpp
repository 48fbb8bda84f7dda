#include "ltlmp/motion/planning_group.hpp"

#include "ltlmp/motion/errors.hpp"

#include <algorithm>

namespace ltlmp::motion {
namespace {
bool movable(const UrdfJointInfo* j) {
  return j && (j->type == "revolute" || j->type == "continuous" || j->type == "prismatic");
}
}  // namespace

PlanningChain planning_chain(const Srdf& srdf, const UrdfInfo& urdf, const std::string& group) {
  const auto e = srdf.expand(group);
  const std::string what = srdf.file.string() + ": group '" + group + "'";
  PlanningChain c;
  if (!e.chains.empty()) {
    if (e.chains.size() > 1) throw GeometryError(what + " has several chains; name a group with one");
    const auto& [base, tip] = e.chains.front();
    const auto path = urdf.path(base, tip);
    if (!path) throw GeometryError(what + ": tip_link '" + tip + "' is not below base_link '" + base + "'");
    for (const auto& j : *path)
      if (movable(urdf.joint(j))) c.joints.push_back(j);
    if (c.joints.empty()) throw GeometryError(what + " has no movable joint");
    c.base = base;
    c.tip = tip;
  } else {
    // A group's links bring their parent joints (srdfdom's rule), so a
    // group of a hand's links is its joints, not an empty group.
    std::vector<std::string> names = e.joints;
    for (const auto& l : e.links)
      if (const UrdfLinkInfo* li = urdf.link(l); li && !li->parent_joint.empty()) names.push_back(li->parent_joint);
    for (const auto& j : names)
      if (movable(urdf.joint(j)) && std::find(c.joints.begin(), c.joints.end(), j) == c.joints.end())
        c.joints.push_back(j);
    if (c.joints.empty()) throw GeometryError(what + " has no movable joint");
    std::tie(c.base, c.tip) = urdf.chain_of(c.joints, what);
  }
  c.tool = c.tip;
  for (const auto& ee : srdf.end_effectors)
    if (ee.parent_group == group) c.tool = ee.parent_link;
  if (c.tool == c.tip)
    for (const auto& ee : srdf.end_effectors)
      if (ee.group == group && ee.parent_group.empty()) c.tool = ee.parent_link;
  return c;
}

}  // namespace ltlmp::motion
