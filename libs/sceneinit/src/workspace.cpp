// Where the arm works: configurations sampled in its joint limits and kept
// when the robot is clear of itself, and the table placed where most of
// them hold the tool at a grasp's height — pointing down (a grasp from
// above) or level (from the side) — with the robot's body clear of the
// table's slab. A small arm stands on its table; a robot with a body (a
// mobile base, a torso) stands on a floor beside it.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include <ltlmp/motion/collision.hpp>
#include <ltlmp/motion/errors.hpp>

#include "draft.hpp"

namespace ltlmp::sceneinit::detail {

std::vector<Sample> sample_workspace(const motion::World& w, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  motion::CollisionScene scene(w, 0.0);
  std::vector<Sample> out;
  const auto& joints = w.robot.joints();
  for (std::size_t i = 0; i < n; ++i) {
    motion::Configuration q;
    q.reserve(joints.size());
    for (const auto& jt : joints) {
      const double lo = std::max(jt.lower, -std::numbers::pi), hi = std::min(jt.upper, std::numbers::pi);
      q.push_back(std::uniform_real_distribution<double>(lo, std::max(lo, hi))(rng));
    }
    if (scene.in_collision(q)) continue;
    Sample s;
    s.q = std::move(q);
    const Eigen::Isometry3d t = w.base_pose * w.robot.tool_pose(s.q);
    s.p = t.translation();
    s.a = t.linear().col(w.grasp.approach_axis);
    out.push_back(std::move(s));
  }
  return out;
}

namespace {
// Every shape of the robot at its home, in the world: (is it static, z range, xy box).
struct Placed {
  bool fixed = false;
  double zlo = 0.0, zhi = 0.0;
  Eigen::Vector2d lo, hi;
};
std::vector<Placed> robot_shapes(const motion::World& w) {
  std::vector<Eigen::Isometry3d> frames(w.robot.dof() + 1);
  w.robot.forward(w.home, frames);
  std::vector<Placed> out;
  for (std::size_t b = 0; b < w.robot.bodies().size(); ++b) {
    const auto& body = w.robot.bodies()[b];
    for (const auto& s : body.shapes) {
      const Eigen::Isometry3d pose = w.base_pose * frames[body.frame] * s.pose;
      Placed p;
      p.fixed = body.frame == 0 && !(b < w.foreign_body.size() && w.foreign_body[b]);
      std::tie(p.zlo, p.zhi) = motion::extent_along(s, pose, Eigen::Vector3d::UnitZ());
      std::tie(p.lo.x(), p.hi.x()) = motion::extent_along(s, pose, Eigen::Vector3d::UnitX());
      std::tie(p.lo.y(), p.hi.y()) = motion::extent_along(s, pose, Eigen::Vector3d::UnitY());
      out.push_back(p);
    }
  }
  return out;
}
}  // namespace

Extent robot_extent(const motion::World& w) {
  Extent e{1e9, 1e9, -1e9};
  for (const auto& p : robot_shapes(w)) {
    e.lowest = std::min(e.lowest, p.zlo);
    if (p.fixed) {
      e.static_lowest = std::min(e.static_lowest, p.zlo);
      e.static_highest = std::max(e.static_highest, p.zhi);
    }
  }
  if (e.static_lowest > 1e8) e.static_lowest = e.static_highest = e.lowest;
  return e;
}

std::vector<Table> table_candidates(const std::vector<const motion::World*>& arms,
                                    const std::vector<std::vector<Sample>>& samples, const Options& o) {
  const motion::World& w0 = *arms.front();
  const Extent ext = robot_extent(w0);
  // A robot stands on what is under its static part when nothing hangs lower.
  // (an arm's wrist may hang a little below its base at the home.)
  const bool stands = ext.static_lowest <= ext.lowest + 0.05;
  const bool small = stands && ext.static_highest - ext.static_lowest < 0.3;
  const double floor_z = ext.lowest;
  std::vector<Placed> body;
  for (const auto* a : arms)
    for (const auto& p : robot_shapes(*a)) body.push_back(p);
  // The arms' bases (the first joint's frame at home), for directions.
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  for (const auto* a : arms) {
    std::vector<Eigen::Isometry3d> frames(a->robot.dof() + 1);
    a->robot.forward(a->home, frames);
    origin += (a->base_pose * frames[0] * a->robot.joints().front().origin).translation().head<2>();
  }
  origin /= static_cast<double>(arms.size());

  struct Candidate {
    double top = 0.0, score = -1.0, yaw = 0.0, near = 0.0, lateral = 0.0, width = 0.0, depth = 0.0;
    bool mounted = false;
  };
  std::vector<Candidate> found;  // the best placement of each height
  struct Height {
    double top = 0.0;
    bool mounted = false;
  };
  std::vector<Height> heights;
  if (o.table_height) {
    heights.push_back({floor_z + *o.table_height, small && *o.table_height < 0.01});
  } else {
    if (small) heights.push_back({floor_z, true});
    double zmax = -1e9, zmin = 1e9;
    for (const auto& ss : samples)
      for (const auto& s : ss) {
        zmax = std::max(zmax, s.p.z());
        zmin = std::min(zmin, s.p.z());
      }
    const double from = stands ? std::max(floor_z + 0.35, zmin) : zmin;
    for (double t = from; t < zmax - 0.05; t += 0.025) heights.push_back({t, false});
  }
  constexpr double kCell = 0.05;
  for (const Height& h : heights) {
    const double top = h.top;
    const bool mounted = h.mounted;
    Candidate best;
    // Tool poses a grasp at this height could use.
    std::vector<Eigen::Vector2d> good;
    for (const auto& ss : samples)
      for (const auto& s : ss) {
        const double dz = s.p.z() - top;
        const bool down = s.a.z() < -std::cos(0.35) && dz > 0.03 && dz < 0.16;
        const bool level = std::abs(s.a.z()) < std::sin(0.35) && dz > 0.02 && dz < 0.12;
        if (down || level) good.push_back(s.p.head<2>());
      }
    if (good.size() < 20) continue;
    // What of the robot is in the table's slab (a standing robot's own base
    // is not when it stands on the table).
    std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> blocked;
    for (const auto& p : body) {
      // Standing on the table, the robot's base is on it and its arm moves
      // clear of it (the home is chosen again if it is not).
      if (mounted) continue;
      if (p.zhi < top - 0.06 || p.zlo > top + 0.06) continue;
      blocked.emplace_back(p.lo - Eigen::Vector2d::Constant(0.05), p.hi + Eigen::Vector2d::Constant(0.05));
    }
    auto is_blocked = [&](const Eigen::Vector2d& x) {
      return std::any_of(blocked.begin(), blocked.end(), [&](const auto& b) {
        return x.x() > b.first.x() && x.x() < b.second.x() && x.y() > b.first.y() && x.y() < b.second.y();
      });
    };
    std::erase_if(good, is_blocked);
    if (good.size() < 20) continue;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& g : good) mean += g;
    mean /= static_cast<double>(good.size());
    std::vector<double> dist;
    for (const auto& g : good) dist.push_back((g - origin).norm());
    std::sort(dist.begin(), dist.end());
    const double reach = dist[dist.size() * 9 / 10];
    const double width = o.table_width.value_or(std::clamp(1.6 * reach, 0.6, 1.6));
    const double depth = o.table_depth.value_or(std::clamp(0.8 * reach, 0.4, 0.8));
    const Eigen::Vector2d toward = mean - origin;
    const double yaw0 = toward.norm() > 0.05 ? std::atan2(toward.y(), toward.x()) : 0.0;
    for (double dyaw : {0.0, 0.26, -0.26, 0.52, -0.52}) {
      const double yaw = yaw0 + dyaw;
      const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw)), v(-u.y(), u.x());
      for (double near = mounted ? -0.5 * depth : 0.0; near < reach; near += kCell)
        for (double lateral : {0.0, 0.1, -0.1, 0.2, -0.2}) {
          // The slab over the robot's body: corners and a grid of points.
          bool clear = true;
          for (double a = 0.0; a <= 1.0 + 1e-9 && clear; a += 0.1)
            for (double b = -0.5; b <= 0.5 + 1e-9 && clear; b += 0.05)
              clear = !is_blocked(origin + (near + a * depth) * u + (lateral + b * width) * v);
          if (!clear) continue;
          double score = 0.0;
          for (const auto& g : good) {
            const Eigen::Vector2d r = g - origin;
            const double du = r.dot(u) - near, dv = r.dot(v) - lateral;
            if (du > 0.05 && du < depth - 0.05 && std::abs(dv) < 0.5 * width - 0.05) score += 1.0;
          }
          // A little for a table that reaches the robot (less walking around
          // it), more for a small arm standing on its table, as arms are set up.
          score -= 0.01 * near;
          if (mounted) score *= 1.3;
          if (score > best.score) best = {top, score, yaw, near, lateral, width, depth, mounted};
        }
    }
    if (best.score >= 10.0) found.push_back(best);
  }
  if (found.empty())
    throw motion::GeometryError("scene init: found no table placement the arm reaches from above or from the side "
                                "clear of the robot's body (give --table W,D,H)");
  // The best few heights, apart from one another, and the table it stands on.
  std::vector<Candidate> kept;
  std::vector<Candidate> by_score = found;
  std::stable_sort(by_score.begin(), by_score.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  for (const auto& c : by_score) {
    if (kept.size() >= 6) break;
    if (std::any_of(kept.begin(), kept.end(), [&](const Candidate& k) { return std::abs(k.top - c.top) < 0.1 && !c.mounted; }))
      continue;
    kept.push_back(c);
  }
  for (const auto& c : found)
    if (c.mounted && std::none_of(kept.begin(), kept.end(), [](const Candidate& k) { return k.mounted; })) kept.push_back(c);
  std::vector<Table> out;
  for (const auto& best : kept) {
  Table t;
  t.top = best.top;
  t.mounted = best.mounted;
  t.yaw = best.yaw;
  t.width = best.width;
  t.depth = best.depth;
  const Eigen::Vector2d u(std::cos(best.yaw), std::sin(best.yaw)), v(-u.y(), u.x());
  t.centre = origin + (best.near + 0.5 * best.depth) * u + best.lateral * v;
  constexpr double kThick = 0.04;
  t.box.name = "table";
  t.box.size = Eigen::Vector3d(best.depth, best.width, kThick);
  t.box.xyz = Eigen::Vector3d(t.centre.x(), t.centre.y(), best.top - 0.5 * kThick);
  t.box.yaw = best.yaw;
  if (best.mounted) {
    t.box.padding = 0.0;
    t.box.comment = "the robot stands on it (padding 0: a support)";
  } else {
    t.box.comment = "its top, in front of the robot";
  }
  if (stands && !best.mounted) {
    Box f;
    f.name = "floor";
    f.size = Eigen::Vector3d(6.0, 6.0, 0.02);
    f.xyz = Eigen::Vector3d(origin.x(), origin.y(), floor_z - 0.011);
    f.padding = 0.0;
    f.comment = "the robot stands on it";
    t.floor = f;
  }
  t.text = fmt::format("table {:.2f} x {:.2f} m, top {:.3f} m {} ({}), {:.2f} m in front of the arm", best.width,
                       best.depth, best.top - floor_z, stands ? "above the floor" : "above the lowest link",
                       best.mounted ? "the robot standing on it" : "beside the robot", best.near);
  out.push_back(std::move(t));
  }
  return out;
}

}  // namespace ltlmp::sceneinit::detail
