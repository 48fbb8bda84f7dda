#pragma once
// Inverse kinematics by damped least squares with seeded random restarts
// (robots.md: λ 0.05, step ≤ 0.5 rad, tol 1e-4 m / 1e-3 rad, ≤ 300 iterations,
// limits clamped every iteration; continuous joints wrapped into [-pi, pi),
// never clamped).
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "ltlmp/motion/robot_model.hpp"

namespace ltlmp::motion {

struct IkOptions {
  int max_iterations = 300;
  double damping = 0.05;
  double max_step = 0.5;               // rad (or m) per iteration, max norm
  double position_tolerance = 1e-4;    // m
  double orientation_tolerance = 1e-3; // rad
  bool orientation = true;             // false: position only
  int restarts = 20;                   // random seeds after the given one
  std::size_t max_solutions = 1;
  double min_separation = 0.3;         // rad, max-norm distance between kept solutions (the short way round)
  std::uint64_t seed = 1;              // of the restart generator: same seed, same answers
  // false: joint limits are not enforced (reachability asks whether a pose
  // is out of reach or only out of the limits).
  bool respect_limits = true;
};

// What the descents of one solve_ik call came to (reachability reports):
// how many converged, and the pose error of the closest one that did not.
struct IkTrace {
  int descents = 0, converged = 0;
  double position_error = std::numeric_limits<double>::infinity();     // m, of the closest failed descent
  double orientation_error = std::numeric_limits<double>::infinity();  // rad, of that descent
  std::vector<double> closest;  // its last configuration
};

using Configuration = std::vector<double>;

// One damped-least-squares descent from `start`; the converged configuration
// (within limits) or nothing.
[[nodiscard]] std::optional<Configuration> ik_descend(const RobotModel& robot,
                                                      const Eigen::Isometry3d& target,
                                                      std::span<const double> start,
                                                      const IkOptions& options = {}, IkTrace* trace = nullptr);

// Up to max_solutions distinct solutions: first from `seed_configuration`
// (when given), then from random restarts. `accept` filters solutions (e.g.
// collision-free ones).
[[nodiscard]] std::vector<Configuration> solve_ik(
    const RobotModel& robot, const Eigen::Isometry3d& target, const IkOptions& options = {},
    std::span<const double> seed_configuration = {},
    const std::function<bool(std::span<const double>)>& accept = {}, IkTrace* trace = nullptr);

// A turn left free: the target turned by any angle about the line through
// `point` along unit `axis` (base frame) is as good as the target itself —
// a grasp of a body of revolution, which an arm of fewer than six joints
// reaches only at the turns its kinematics allow.
struct FreeTurn {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
};

// The target turned by `turn` about the free line.
[[nodiscard]] Eigen::Isometry3d turned(const Eigen::Isometry3d& target, const FreeTurn& free, double turn);

struct TurnSolution {
  Configuration q;
  double turn = 0.0;  // rad about FreeTurn::axis, wrapped into [-pi, pi]
};

// One descent over the joints and the turn from `start` and turn 0.
[[nodiscard]] std::optional<TurnSolution> ik_descend_turn(const RobotModel& robot, const Eigen::Isometry3d& target,
                                                          const FreeTurn& free, std::span<const double> start,
                                                          const IkOptions& options = {}, IkTrace* trace = nullptr);

// Damped least squares over the joints and the turn together (the turn's
// column of the Jacobian is the motion of the turned target), from `start`
// and turn 0; then solve_ik's restarts. A solution reaches
// turned(target, free, turn) within the tolerances.
[[nodiscard]] std::vector<TurnSolution> solve_ik_turn(
    const RobotModel& robot, const Eigen::Isometry3d& target, const FreeTurn& free, const IkOptions& options = {},
    std::span<const double> seed_configuration = {},
    const std::function<bool(std::span<const double>)>& accept = {}, IkTrace* trace = nullptr);

}  // namespace ltlmp::motion
