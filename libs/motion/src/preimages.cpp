#include "preimages.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ltlmp/motion/collision.hpp"
#include "ltlmp/motion/errors.hpp"

namespace ltlmp::motion::detail {

namespace {
// Whether the pairs recorded so far include (l, o) for every object.
bool unreachable_for_all(const World& w, std::size_t l) {
  std::size_t n = 0;
  for (const auto& [loc, obj] : w.unreachable) n += loc == l ? 1 : 0;
  return n == w.objects.size();
}
}  // namespace

void compute_images(World& w, const std::string& file) {
  CollisionScene scene(w);
  const auto& g = w.grasp;
  const std::size_t n_obj = w.objects.size();
  w.images.assign(w.locations.size(), std::vector<GraspImages>(n_obj));
  w.unreachable.clear();
  IkOptions ik;
  ik.restarts = g.restarts;
  ik.min_separation = g.min_separation;
  for (std::size_t l = 0; l < w.locations.size(); ++l) {
    for (std::size_t o = 0; o < n_obj; ++o) {
      // Checked with only this object in the scene: the other objects move,
      // so a query re-checks its goals against the actual world state.
      WorldState resting, holding;
      resting.placement.assign(n_obj, WorldState::nowhere);
      resting.placement[o] = static_cast<int>(l);
      holding.placement.assign(n_obj, WorldState::nowhere);
      holding.held = o;
      GraspImages& im = w.images[l][o];
      auto distinct = [&](const Configuration& q) {
        return std::all_of(im.grasp_pre.begin(), im.grasp_pre.end(), [&](const Configuration& s) {
          double d = 0.0;
          for (std::size_t k = 0; k < q.size(); ++k) d = std::max(d, std::abs(s[k] - q[k]));
          return d > g.min_separation;
        });
      };
      for (std::size_t k = 0; k < g.yaw_offsets.size() && im.grasp_pre.size() < g.max_solutions; ++k) {
        const Eigen::Isometry3d pre = w.to_base(w.grasp_tool_pose(l, o, k, g.pregrasp_distance, 0.0));
        const Eigen::Isometry3d post = w.to_base(w.grasp_tool_pose(l, o, k, 0.0, g.lift));
        ik.seed = 1 + 1000 * l + 10 * o + k;  // fixed: the same scene gives the same images
        ik.max_solutions = g.max_solutions - im.grasp_pre.size();
        scene.set_state(resting);
        const std::span<const double> seed =
            im.grasp_pre.empty() ? std::span<const double>(w.home) : std::span<const double>(im.grasp_pre.front());
        auto pres = solve_ik(w.robot, pre, ik, seed, [&](std::span<const double> q) { return !scene.in_collision(q); });
        for (auto& q_pre : pres) {
          if (!distinct(q_pre)) continue;
          // The controller's grasp-and-lift ends near where it started.
          IkOptions near = ik;
          near.restarts = 0;
          scene.set_state(holding);
          auto q_post = ik_descend(w.robot, post, q_pre, near);
          const bool ok = q_post && !scene.in_collision(*q_post);
          scene.set_state(resting);
          if (!ok) continue;
          im.grasp_pre.push_back(std::move(q_pre));
          im.grasp_post.push_back(std::move(*q_post));
        }
      }
      if (im.grasp_pre.empty()) w.unreachable.emplace_back(l, o);
    }
    // One object that cannot be grasped here only removes GRASP/PLACE of it
    // here (the planner works around that); a location no object can be
    // grasped at is a mistake in the geometry, so it stays an error.
    if (n_obj > 0 && unreachable_for_all(w, l)) {
      std::string objects;
      for (std::size_t o = 0; o < n_obj; ++o) objects += (o ? ", '" : "'") + w.objects[o].name + "'";
      throw GeometryError(file + ": geometry.locations." + w.locations[l].name + ": location '" +
                          w.locations[l].name + "' is not reachable: no collision-free GRASP pre-image for " +
                          (n_obj == 1 ? "object " : "any object (") + objects + (n_obj == 1 ? "" : ")"));
    }
  }
}

}  // namespace ltlmp::motion::detail
