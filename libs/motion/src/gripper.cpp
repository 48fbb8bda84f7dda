#include "gripper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <tuple>

#include "ltlmp/motion/errors.hpp"
#include "ltlmp/motion/mesh.hpp"

namespace ltlmp::motion::detail {

void extent_along(const Shape& s, const Eigen::Isometry3d& t, const Eigen::Vector3d& c, double& lo, double& hi) {
  std::tie(lo, hi) = motion::extent_along(s, t, c);
}

namespace {

// The inner face of a finger link (its shapes in the tool frame) on side sd:
// how close to the closing axis it comes.
double inner_face(const std::vector<Shape>& shapes, const Eigen::Isometry3d& tool_inv, const Eigen::Vector3d& c, int sd) {
  double inner = std::numeric_limits<double>::infinity();
  for (const Shape& s : shapes) {
    double lo = 0.0, hi = 0.0;
    extent_along(s, tool_inv * s.pose, c, lo, hi);
    inner = std::min(inner, sd > 0 ? lo : -hi);
  }
  return inner;
}

}  // namespace

FingerOpening measure_opening(const std::filesystem::path& urdf, const RobotLoadOptions& ro,
                              const std::string& tool_link, const std::array<std::string, 2>& tips,
                              const std::array<int, 2>& sides, const Eigen::Vector3d& closing) {
  const UrdfInfo info = RobotModel::inspect(urdf);
  // The joints each finger moves on (from the link it shares with the tool
  // down to its tip): the ones that mimic none drive it; a finger on mimics
  // only is driven by what they follow.
  auto ancestors = [&](const std::string& from) {
    std::vector<std::string> out;
    for (const UrdfLinkInfo* l = info.link(from); l;
         l = l->parent_joint.empty() ? nullptr : info.link(info.joint(l->parent_joint)->parent))
      out.push_back(l->name);
    return out;
  };
  const auto tool_up = ancestors(tool_link);
  std::vector<std::string> leaders, followers;
  for (std::size_t i = 0; i < 2; ++i) {
    const auto up = ancestors(tips[i]);
    std::string hand;
    for (const auto& a : up)
      if (std::find(tool_up.begin(), tool_up.end(), a) != tool_up.end()) {
        hand = a;
        break;
      }
    const auto path = hand.empty() ? std::nullopt : info.path(hand, tips[i]);
    std::string leader;
    for (const auto& jn : path.value_or(std::vector<std::string>{})) {
      const UrdfJointInfo* j = info.joint(jn);
      if (j->type != "revolute" && j->type != "prismatic") continue;
      if (!j->mimic.empty()) {
        followers.push_back(jn);
        if (leader.empty()) leader = j->mimic;
      } else {
        leader = jn;
      }
    }
    const UrdfJointInfo* lj = leader.empty() ? nullptr : info.joint(leader);
    if (!lj || !lj->has_limits)
      throw GeometryError("finger '" + tips[i] + "' moves on no joint with limits to measure its opening from");
    if (std::find(leaders.begin(), leaders.end(), leader) == leaders.end()) leaders.push_back(leader);
  }
  // Everything frozen as the robot is, but the leaders at `values`; mimics
  // follow them (NaN: no value of their own).
  RobotLoadOptions frozen = ro;
  frozen.group_joints.reset();
  frozen.base_joints.clear();
  frozen.tool_offset = Eigen::Isometry3d::Identity();
  for (const auto& f : followers) frozen.fixed_joints[f] = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Isometry3d tool_inv = ro.tool_offset.inverse();
  auto gap = [&](const std::map<std::string, double>& values) {
    RobotLoadOptions o = frozen;
    for (const auto& [j, v] : values) o.fixed_joints[j] = v;
    for (const auto& l : leaders)
      if (!o.fixed_joints.contains(l)) o.fixed_joints[l] = std::numeric_limits<double>::quiet_NaN();
    // A chain of no joints at the tool link: every link placed in its frame.
    const RobotModel m = RobotModel::load(urdf, tool_link, tool_link, o);
    double g = 0.0;
    for (std::size_t i = 0; i < 2; ++i) {
      const auto b = m.body_index(tips[i]);
      if (b == m.bodies().size()) throw GeometryError("finger '" + tips[i] + "' has no collision geometry");
      g += inner_face(m.bodies()[b].shapes, tool_inv, closing, sides[i]);
    }
    return g;
  };
  FingerOpening out;
  out.joints = leaders;
  out.rest = gap({});
  out.open = out.closed = out.rest;
  // Every leader at either limit (one or two leaders: two or four combinations).
  const std::size_t n = leaders.size();
  for (std::size_t mask = 0; mask < (std::size_t{1} << n); ++mask) {
    std::map<std::string, double> values;
    for (std::size_t k = 0; k < n; ++k) {
      const UrdfJointInfo* j = info.joint(leaders[k]);
      values[leaders[k]] = (mask >> k) & 1 ? j->upper : j->lower;
    }
    const double g = gap(values);
    out.open = std::max(out.open, g);
    out.closed = std::min(out.closed, g);
  }
  return out;
}

}  // namespace ltlmp::motion::detail
