#pragma once
// Internal: the gripper's fingers measured from the description
// (docs/robots.md "Grippers"): where each finger's shapes are across the
// closing axis, at the state the robot is frozen in and at the limits of the
// joints that drive them, prismatic or revolute (a jaw pivoting at its own
// origin included), mimics following.
#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "ltlmp/motion/robot_model.hpp"
#include "ltlmp/motion/shapes.hpp"

namespace ltlmp::motion::detail {

// The extent [lo, hi] of shape s, posed by t, along the unit direction c
// (a mesh: its hull's vertices, exactly).
void extent_along(const Shape& s, const Eigen::Isometry3d& t, const Eigen::Vector3d& c, double& lo, double& hi);

// The gap between the fingers' inner faces across `closing` (tool frame),
// measured on each finger's gripping link (tips[i]) with the robot frozen as
// `ro` says: at that state, and with the joints driving the fingers at the
// limits that open and that close them.
struct FingerOpening {
  double rest = 0.0, open = 0.0, closed = 0.0;  // m
  std::vector<std::string> joints;  // the joints that drive the fingers (their mimics follow)
};
// sides[i]: +1 / -1, the side of the closing axis finger i is on. Throws
// GeometryError (a line without file or key: the caller adds them) when a
// finger moves on no joint with limits.
[[nodiscard]] FingerOpening measure_opening(const std::filesystem::path& urdf, const RobotLoadOptions& ro,
                                            const std::string& tool_link, const std::array<std::string, 2>& tips,
                                            const std::array<int, 2>& sides, const Eigen::Vector3d& closing);

}  // namespace ltlmp::motion::detail
