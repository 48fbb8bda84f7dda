#include "ltlmp/motion/ik.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace ltlmp::motion {

std::optional<Configuration> ik_descend(const RobotModel& robot, const Eigen::Isometry3d& target,
                                        std::span<const double> start, const IkOptions& o, IkTrace* trace) {
  const std::size_t n = robot.dof();
  const auto ni = static_cast<Eigen::Index>(n);
  Configuration q(start.begin(), start.end());
  if (o.respect_limits) robot.clamp(q);
  if (trace) ++trace->descents;
  std::vector<Eigen::Isometry3d> frames(n + 1);
  Eigen::MatrixXd jac(6, ni);
  Eigen::Matrix<double, 6, 1> err;
  // The damped system J J^T + d^2 I is 6 x 6 (3 x 3 for position only)
  // whatever the joint count: fixed-size matrices, so that an iteration
  // allocates nothing (pre-images and tool lines run it millions of times).
  Eigen::VectorXd dq(ni);
  for (int it = 0; it <= o.max_iterations; ++it) {
    const Eigen::Isometry3d tool = robot.tool_jacobian(q, frames, jac);
    err.head<3>() = target.translation() - tool.translation();
    const Eigen::AngleAxisd rot(target.linear() * tool.linear().transpose());
    err.tail<3>() = rot.angle() * rot.axis();
    const bool pos_ok = err.head<3>().norm() < o.position_tolerance;
    const bool rot_ok = !o.orientation || err.tail<3>().norm() < o.orientation_tolerance;
    if (pos_ok && rot_ok) {
      if (trace) ++trace->converged;
      return q;
    }
    if (it == o.max_iterations) {
      if (trace) {
        const double pe = err.head<3>().norm(), oe = o.orientation ? err.tail<3>().norm() : 0.0;
        if (pe + oe < trace->position_error + trace->orientation_error) {
          trace->position_error = pe;
          trace->orientation_error = oe;
          trace->closest = q;
        }
      }
      break;
    }
    if (o.orientation) {
      Eigen::Matrix<double, 6, 6> jjt;
      jjt.noalias() = jac * jac.transpose();
      jjt.diagonal().array() += o.damping * o.damping;
      const Eigen::Matrix<double, 6, 1> y = jjt.ldlt().solve(err);
      dq.noalias() = jac.transpose() * y;
    } else {
      Eigen::Matrix3d jjt;
      jjt.noalias() = jac.topRows<3>() * jac.topRows<3>().transpose();
      jjt.diagonal().array() += o.damping * o.damping;
      const Eigen::Vector3d y = jjt.ldlt().solve(err.head<3>());
      dq.noalias() = jac.topRows<3>().transpose() * y;
    }
    const double m = dq.cwiseAbs().maxCoeff();
    if (m > o.max_step) dq *= o.max_step / m;
    for (std::size_t k = 0; k < n; ++k) q[k] += dq(static_cast<Eigen::Index>(k));
    if (o.respect_limits) robot.clamp(q);  // bounded joints into their limits, continuous ones wrapped
    else robot.wrap(q);
  }
  return std::nullopt;
}

std::vector<Configuration> solve_ik(const RobotModel& robot, const Eigen::Isometry3d& target,
                                    const IkOptions& o, std::span<const double> seed_configuration,
                                    const std::function<bool(std::span<const double>)>& accept, IkTrace* trace) {
  std::vector<Configuration> out;
  std::mt19937_64 rng(o.seed);
  const std::size_t n = robot.dof();
  Configuration seed(n);
  auto distinct = [&](const Configuration& q) {
    return std::all_of(out.begin(), out.end(), [&](const Configuration& s) {
      return robot.max_difference(s, q) > o.min_separation;
    });
  };
  const int tries = o.restarts + (seed_configuration.size() == n ? 1 : 0);
  for (int t = 0; t < tries && out.size() < o.max_solutions; ++t) {
    if (t == 0 && seed_configuration.size() == n) {
      std::copy(seed_configuration.begin(), seed_configuration.end(), seed.begin());
    } else {
      for (std::size_t k = 0; k < n; ++k) {
        const auto& jt = robot.joints()[k];  // a continuous joint: [-pi, pi]
        seed[k] = std::uniform_real_distribution<double>(jt.lower, jt.upper)(rng);
      }
    }
    auto q = ik_descend(robot, target, seed, o, trace);
    if (!q || !distinct(*q)) continue;
    if (accept && !accept(*q)) continue;
    out.push_back(std::move(*q));
  }
  return out;
}

Eigen::Isometry3d turned(const Eigen::Isometry3d& target, const FreeTurn& free, double turn) {
  Eigen::Isometry3d about = Eigen::Isometry3d::Identity();
  about.linear() = Eigen::AngleAxisd(turn, free.axis.normalized()).toRotationMatrix();
  about.translation() = free.point - about.linear() * free.point;
  return about * target;
}

std::optional<TurnSolution> ik_descend_turn(const RobotModel& robot, const Eigen::Isometry3d& target,
                                            const FreeTurn& free, std::span<const double> start, const IkOptions& o,
                                            IkTrace* trace) {
  const std::size_t n = robot.dof();
  const auto ni = static_cast<Eigen::Index>(n);
  TurnSolution s{Configuration(start.begin(), start.end()), 0.0};
  Configuration& q = s.q;
  if (o.respect_limits) robot.clamp(q);
  if (trace) ++trace->descents;
  const Eigen::Vector3d axis = free.axis.normalized();
  std::vector<Eigen::Isometry3d> frames(n + 1);
  Eigen::MatrixXd jac(6, ni), a(6, ni + 1);
  Eigen::Matrix<double, 6, 1> err;
  Eigen::VectorXd dx(ni + 1);
  for (int it = 0; it <= o.max_iterations; ++it) {
    const Eigen::Isometry3d tool = robot.tool_jacobian(q, frames, jac);
    const Eigen::Isometry3d want = turned(target, free, s.turn);
    err.head<3>() = want.translation() - tool.translation();
    const Eigen::AngleAxisd rot(want.linear() * tool.linear().transpose());
    err.tail<3>() = rot.angle() * rot.axis();
    if (err.head<3>().norm() < o.position_tolerance && err.tail<3>().norm() < o.orientation_tolerance) {
      if (trace) ++trace->converged;
      s.turn = std::remainder(s.turn, 2.0 * std::numbers::pi);
      return s;
    }
    if (it == o.max_iterations) {
      if (trace && err.head<3>().norm() + err.tail<3>().norm() < trace->position_error + trace->orientation_error) {
        trace->position_error = err.head<3>().norm();
        trace->orientation_error = err.tail<3>().norm();
        trace->closest = q;
      }
      break;
    }
    // The error's rate in the turn: the turned target moves with it.
    a.leftCols(ni) = jac;
    a.col(ni).head<3>() = -axis.cross(want.translation() - free.point);
    a.col(ni).tail<3>() = -axis;
    Eigen::Matrix<double, 6, 6> aat;
    aat.noalias() = a * a.transpose();
    aat.diagonal().array() += o.damping * o.damping;
    const Eigen::Matrix<double, 6, 1> y = aat.ldlt().solve(err);
    dx.noalias() = a.transpose() * y;
    const double m = dx.cwiseAbs().maxCoeff();
    if (m > o.max_step) dx *= o.max_step / m;
    for (std::size_t k = 0; k < n; ++k) q[k] += dx(static_cast<Eigen::Index>(k));
    s.turn += dx(ni);
    if (o.respect_limits) robot.clamp(q);
    else robot.wrap(q);
  }
  return std::nullopt;
}

std::vector<TurnSolution> solve_ik_turn(const RobotModel& robot, const Eigen::Isometry3d& target,
                                        const FreeTurn& free, const IkOptions& o,
                                        std::span<const double> seed_configuration,
                                        const std::function<bool(std::span<const double>)>& accept, IkTrace* trace) {
  std::vector<TurnSolution> out;
  std::mt19937_64 rng(o.seed);
  const std::size_t n = robot.dof();
  Configuration seed(n);
  const int tries = o.restarts + (seed_configuration.size() == n ? 1 : 0);
  for (int t = 0; t < tries && out.size() < o.max_solutions; ++t) {
    if (t == 0 && seed_configuration.size() == n) {
      std::copy(seed_configuration.begin(), seed_configuration.end(), seed.begin());
    } else {
      for (std::size_t k = 0; k < n; ++k) {
        const auto& jt = robot.joints()[k];
        seed[k] = std::uniform_real_distribution<double>(jt.lower, jt.upper)(rng);
      }
    }
    auto s = ik_descend_turn(robot, target, free, seed, o, trace);
    if (!s) continue;
    if (std::any_of(out.begin(), out.end(),
                    [&](const TurnSolution& x) { return robot.max_difference(x.q, s->q) <= o.min_separation; }))
      continue;
    if (accept && !accept(s->q)) continue;
    out.push_back(std::move(*s));
  }
  return out;
}

}  // namespace ltlmp::motion
