// The table's locations: a grid on its top probed cheaply (a few IK
// descents of a grasp from above and from the side at each point), the
// likeliest points checked as the planner will (every object, every grasp:
// motion::reach), and a set kept in which every object has a grasp that
// works at all of them — so that whatever location it is taken from, every
// other one can take it — with room between them.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <set>

#include <ltlmp/motion/collision.hpp>
#include <ltlmp/motion/errors.hpp>
#include <ltlmp/motion/ik.hpp>
#include <ltlmp/motion/reach.hpp>

#include "layout.hpp"

namespace ltlmp::sceneinit::detail {

std::vector<Probe> probe_table(const motion::World& w, const Table& t, const Thing& probe, double spacing) {
  motion::CollisionScene scene(w);
  motion::WorldState none;
  none.placement.assign(w.objects.size(), motion::WorldState::nowhere);
  scene.set_state(none);
  const Eigen::Vector2d u(std::cos(t.yaw), std::sin(t.yaw)), v(-u.y(), u.x());
  const double margin = 0.5 * probe.width + 0.04;
  const Eigen::Vector2d from = w.grasp.approach_from;
  const double depth = std::min(0.5 * probe.height, w.fingers ? std::max(0.01, w.fingers->reach - 0.01) : 0.5 * probe.height);
  motion::IkOptions ik;
  ik.restarts = 4;
  ik.max_solutions = 1;
  std::vector<Probe> out;
  auto tool = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& c, const Eigen::Vector3d& p) {
    // The grasp convention's axes: approach a, closing c.
    Eigen::Matrix3d want, conv;
    want.col(0) = a;
    want.col(1) = c;
    want.col(2) = a.cross(c);
    const Eigen::Vector3d ca = Eigen::Vector3d::Unit(w.grasp.approach_axis), cc = Eigen::Vector3d::Unit(w.grasp.closing_axis);
    conv.col(0) = ca;
    conv.col(1) = cc;
    conv.col(2) = ca.cross(cc);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = want * conv.transpose();
    pose.translation() = p;
    return pose;
  };
  std::uint64_t seed = 11;
  for (double a = margin; a <= t.depth - margin + 1e-9; a += spacing * 0.5)
    for (double b = -0.5 * t.width + margin; b <= 0.5 * t.width - margin + 1e-9; b += spacing * 0.5) {
      Probe p;
      const Eigen::Vector2d xy = t.centre + (a - 0.5 * t.depth) * u + b * v;
      p.xyz = Eigen::Vector3d(xy.x(), xy.y(), t.top);
      Eigen::Vector2d ray = xy - from;
      if (ray.norm() < 1e-6) ray = u;
      ray.normalize();
      const Eigen::Vector3d r3(ray.x(), ray.y(), 0.0), z = Eigen::Vector3d::UnitZ();
      std::vector<Eigen::Isometry3d> pres;
      // From above, closing across the ray and along it; from the side, along the ray and 30 degrees off.
      const Eigen::Vector3d top_at(xy.x(), xy.y(), t.top + 0.005 + probe.height - depth + w.grasp.pregrasp_distance);
      pres.push_back(tool(-z, z.cross(r3), top_at));
      pres.push_back(tool(-z, r3, top_at));
      for (double off : {0.0, 0.52, -0.52}) {
        const Eigen::Vector3d d = Eigen::AngleAxisd(off, z) * r3;
        const Eigen::Vector3d at = Eigen::Vector3d(xy.x(), xy.y(), t.top + 0.005 + probe.grasp_height.value_or(0.5 * probe.height)) -
                                   w.grasp.pregrasp_distance * d;
        pres.push_back(tool(d, z.cross(d), at));
      }
      // Fewer than six joints: the probe object is round, so any turn about
      // the vertical through the point will do (as its grasps will).
      const Eigen::Isometry3d to_base = w.base_pose.inverse();
      const motion::FreeTurn free{to_base * p.xyz, to_base.linear() * z};
      auto ok = [&](std::span<const double> c) { return !scene.in_collision(c); };
      for (std::size_t k = 0; k < pres.size(); ++k) {
        ik.seed = ++seed;
        const bool found = w.robot.dof() < 6 ? !motion::solve_ik_turn(w.robot, w.to_base(pres[k]), free, ik, w.home, ok).empty()
                                             : !motion::solve_ik(w.robot, w.to_base(pres[k]), ik, w.home, ok).empty();
        if (found) (k < 2 ? p.top : p.side) += 1;
      }
      if (p.top + p.side > 0) out.push_back(p);
    }
  std::stable_sort(out.begin(), out.end(), [](const Probe& x, const Probe& y) { return x.top + x.side > y.top + y.side; });
  return out;
}

std::vector<Probe> spread(const std::vector<Probe>& probes, double spacing, std::size_t n) {
  std::vector<Probe> out;
  for (const auto& p : probes) {
    if (out.size() >= n) break;
    if (std::all_of(out.begin(), out.end(), [&](const Probe& q) { return (q.xyz - p.xyz).norm() >= spacing; }))
      out.push_back(p);
  }
  return out;
}

std::vector<std::vector<std::vector<std::size_t>>> grasps_by_location(const motion::World& world,
                                                                      std::size_t arms) {
  const auto records = motion::reach(world);
  const std::size_t L = world.locations.size(), O = world.objects.size();
  std::vector<std::vector<std::vector<std::size_t>>> out(
      arms, std::vector<std::vector<std::size_t>>(L * O));
  for (const auto& r : records)
    if (r.cause == motion::ReachCause::none && r.arm < arms) out[r.arm][r.location * O + r.object].push_back(r.grasp);
  return out;
}

std::vector<std::size_t> choose_locations(const std::vector<std::vector<std::size_t>>& grasps, std::size_t objects,
                                          const std::vector<Eigen::Vector3d>& where, double spacing, std::size_t n,
                                          const std::vector<std::size_t>& taken,
                                          std::vector<std::optional<std::set<std::size_t>>>& common) {
  const std::size_t L = where.size();
  if (common.size() != objects) common.assign(objects, std::nullopt);
  std::vector<std::size_t> chosen;
  auto spaced = [&](std::size_t l) {
    for (std::size_t c : chosen)
      if ((where[c] - where[l]).norm() < spacing) return false;
    for (std::size_t c : taken)
      if (c == l || (where[c] - where[l]).norm() < spacing) return false;
    return true;
  };
  // Most grasps first: the sturdiest locations.
  std::vector<std::size_t> order(L);
  for (std::size_t l = 0; l < L; ++l) order[l] = l;
  auto count = [&](std::size_t l) {
    std::size_t c = 0;
    for (std::size_t o = 0; o < objects; ++o) c += grasps[l * objects + o].empty() ? 0 : 1 + grasps[l * objects + o].size();
    return c;
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return count(a) > count(b); });
  for (std::size_t l : order) {
    if (chosen.size() >= n) break;
    if (!spaced(l)) continue;
    bool ok = true;
    std::vector<std::optional<std::set<std::size_t>>> next = common;
    for (std::size_t o = 0; o < objects && ok; ++o) {
      const auto& g = grasps[l * objects + o];
      std::set<std::size_t> here(g.begin(), g.end());
      if (next[o]) {
        std::set<std::size_t> both;
        for (auto x : *next[o])
          if (here.contains(x)) both.insert(x);
        here = std::move(both);
      }
      if (here.empty()) ok = false;
      next[o] = std::move(here);
    }
    if (!ok) continue;
    common = std::move(next);
    chosen.push_back(l);
  }
  return chosen;
}

}  // namespace ltlmp::sceneinit::detail
