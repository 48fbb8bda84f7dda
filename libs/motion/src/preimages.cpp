#include "preimages.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "ltlmp/motion/collision.hpp"
#include "ltlmp/motion/errors.hpp"
#include "ltlmp/motion/ik.hpp"

namespace ltlmp::motion::detail {

namespace {
// Whether the pairs recorded so far include (l, o) for every object.
bool unreachable_for_all(const World& w, std::size_t l) {
  std::size_t n = 0;
  for (const auto& [loc, obj] : w.unreachable) n += loc == l ? 1 : 0;
  return n == w.objects.size();
}
// Largest joint change between two configurations (max norm; the short way
// round for a continuous joint).
double jump(const RobotModel& robot, const Configuration& a, const Configuration& b) {
  return robot.max_difference(a, b);
}

// The tool's straight line from `from` (configuration q0) through the poses
// pose(t), t = 1/n ... 1, by IK continued from the previous configuration;
// every configuration (q0 included) must be accepted. Empty when IK fails,
// the arm jumps (a wrist flip is not a straight tool line) or a
// configuration is rejected.
template <class Pose, class Accept>
std::vector<Configuration> tool_line(const World& w, const Configuration& q0, double length, Pose&& pose,
                                     Accept&& accept, const IkOptions& near) {
  const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(length / 0.01)));
  std::vector<Configuration> line{q0};
  if (!accept(q0)) return {};
  for (std::size_t t = 1; t <= n; ++t) {
    auto q = ik_descend(w.robot, w.to_base(pose(static_cast<double>(t) / static_cast<double>(n))), line.back(), near);
    if (!q || jump(w.robot, *q, line.back()) > 0.25 || !accept(*q)) return {};
    line.push_back(std::move(*q));
  }
  return line;
}
}  // namespace

void compute_images(World& w, const std::string& file, bool every_location) {
  CollisionScene scene(w);
  // The controller's approach and lift lines come within millimetres of the
  // object and its support by design: exact shapes, fingers open.
  CollisionScene contact(w, 0.0);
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
          return w.robot.max_difference(s, q) > g.min_separation;
        });
      };
      // Fingers that cannot open around the object cannot grasp it anywhere.
      const bool fits = !w.fingers || w.object_width(o) <= w.fingers->max_opening + 1e-12;
      std::vector<double> yaws_tried;
      for (std::size_t k = 0; fits && k < g.yaw_offsets.size() && im.grasp_pre.size() < g.max_solutions; ++k) {
        // A box has few approach directions: several offsets may give the same one.
        const double yaw = w.approach_yaw(l, o, k);
        if (std::any_of(yaws_tried.begin(), yaws_tried.end(), [&](double y) { return std::abs(y - yaw) < 1e-9; }))
          continue;
        yaws_tried.push_back(yaw);
        const Eigen::Isometry3d pre = w.to_base(w.grasp_tool_pose(l, o, k, g.pregrasp_distance, 0.0));
        ik.seed = 1 + 1000 * l + 10 * o + k;  // fixed: the same scene gives the same images
        ik.max_solutions = g.max_solutions - im.grasp_pre.size();
        scene.set_state(resting);
        const std::span<const double> seed =
            im.grasp_pre.empty() ? std::span<const double>(w.home) : std::span<const double>(im.grasp_pre.front());
        auto pres = solve_ik(w.robot, pre, ik, seed, [&](std::span<const double> q) { return !scene.in_collision(q); });
        for (auto& q_pre : pres) {
          if (!distinct(q_pre)) continue;
          // The controller: approach along the tool's axis with the fingers
          // open, close, lift; each a straight tool line that must be free.
          IkOptions near = ik;
          near.restarts = 0;
          contact.set_state(resting);
          contact.set_opening(w.approach_opening(o));
          auto approach = tool_line(
              w, q_pre, g.pregrasp_distance,
              [&](double t) { return w.grasp_tool_pose(l, o, k, g.pregrasp_distance * (1.0 - t), 0.0); },
              [&](std::span<const double> q) { return !contact.in_collision(q); }, near);
          if (approach.empty()) continue;
          contact.set_state(holding);
          auto lift = tool_line(
              w, approach.back(), g.lift, [&](double t) { return w.grasp_tool_pose(l, o, k, 0.0, g.lift * t); },
              [&](std::span<const double> q) { return !contact.in_collision(q); }, near);
          if (lift.empty()) continue;
          // The post-image (lifted) keeps the padding like every planning state.
          scene.set_state(holding);
          const bool ok = !scene.in_collision(lift.back());
          scene.set_state(resting);
          if (!ok) continue;
          im.grasp_post.push_back(lift.back());
          im.grasp_pre.push_back(std::move(q_pre));
          im.approach.push_back(std::move(approach));
          im.lift.push_back(std::move(lift));
        }
      }
      if (im.grasp_pre.empty()) w.unreachable.emplace_back(l, o);
    }
    // One object that cannot be grasped here only removes GRASP/PLACE of it
    // here (the planner works around that); a location no object can be
    // grasped at is a mistake in the geometry, so it stays an error.
    if (every_location && n_obj > 0 && unreachable_for_all(w, l)) {
      std::string objects;
      for (std::size_t o = 0; o < n_obj; ++o) objects += (o ? ", '" : "'") + w.objects[o].name + "'";
      throw GeometryError(file + ": geometry.locations." + w.locations[l].name + ": location '" +
                          w.locations[l].name + "' is not reachable: no collision-free GRASP pre-image for " +
                          (n_obj == 1 ? "object " : "any object (") + objects + (n_obj == 1 ? "" : ")"));
    }
  }
}


void compute_handoffs(World& owner, const std::vector<std::shared_ptr<World>>& arms, const std::string& /*file*/) {
  const std::size_t K = arms.size();
  const std::size_t n_obj = owner.objects.size();
  owner.handoffs.assign(owner.handoff_sites.size(),
                        std::vector<std::vector<HandoffImages>>(n_obj, std::vector<HandoffImages>(K * K)));
  for (std::size_t s = 0; s < owner.handoff_sites.size(); ++s)
    for (std::size_t o = 0; o < n_obj; ++o) {
      const Shape& shape = owner.objects[o].shape;
      if (shape.kind == Shape::Kind::mesh) continue;  // no symmetry known: never handed over
      // The receiver grasps from across the object, turned by a symmetry of it.
      std::vector<double> turns;
      const auto& offsets = owner.grasp.yaw_offsets;
      if (shape.kind == Shape::Kind::box) {
        turns.push_back(std::numbers::pi);
        if (std::abs(shape.size.x() - shape.size.y()) < 1e-9) {
          turns.push_back(0.5 * std::numbers::pi);
          turns.push_back(-0.5 * std::numbers::pi);
        }
      } else {
        for (double d : offsets) turns.push_back(std::numbers::pi + d);
      }
      WorldState none;
      none.placement.assign(n_obj, WorldState::nowhere);
      for (std::size_t g = 0; g < K; ++g)
        for (std::size_t r = 0; r < K; ++r) {
          if (g == r) continue;
          const World& G = *arms[g];
          const World& R = *arms[r];
          HandoffImages& im = owner.handoffs[s][o][g * K + r];
          if ((G.fingers && G.object_width(o) > G.fingers->max_opening + 1e-12) ||
              (R.fingers && R.object_width(o) > R.fingers->max_opening + 1e-12))
            continue;
          CollisionScene gscene(G), rscene(R), gcontact(G, 0.0), rcontact(R, 0.0);
          const auto& gc = G.grasp;
          IkOptions ik;
          ik.restarts = gc.restarts;
          ik.min_separation = gc.min_separation;
          IkOptions near = ik;
          near.restarts = 0;
          // The arms face each other: the giver's tool points from its
          // approach_from towards the receiver's (else from its own towards
          // the site), the receiver's back along it.
          const Eigen::Vector3d site = owner.handoff_sites[s].pose.translation();
          Eigen::Vector2d d0 = R.grasp.approach_from - gc.approach_from;
          if (d0.norm() < 1e-9) d0 = site.head<2>() - gc.approach_from;
          const double yaw0 = d0.norm() < 1e-9 ? 0.0 : std::atan2(d0.y(), d0.x());
          for (std::size_t k = 0; k < offsets.size() && im.giver.size() < gc.max_solutions; ++k) {
            const double yaw = yaw0 + offsets[k];
            const Eigen::Isometry3d object = owner.handoff_pose(s, o, yaw);
            const Eigen::Isometry3d gtool = object * G.held_offset(o).inverse();
            const Eigen::Vector3d ga = object.linear().col(0);  // the giver's approach: the object's x
            WorldState gholding = none;
            gholding.held = o;
            gscene.set_state(gholding);
            ik.seed = 7 + 1000 * s + 10 * o + k + 100000 * (g * K + r);
            ik.max_solutions = 2;
            auto gqs = solve_ik(G.robot, G.to_base(gtool), ik, G.home,
                                [&](std::span<const double> q) { return !gscene.in_collision(q); });
            for (const auto& qg : gqs) {
              bool found = false;
              for (std::size_t t = 0; t < turns.size() && !found; ++t) {
                const Eigen::Isometry3d turned = object * Eigen::AngleAxisd(turns[t], Eigen::Vector3d::UnitZ());
                const Eigen::Isometry3d rtool = R.held_offset(o).inverse();
                const Eigen::Vector3d ra = turned.linear().col(0);  // the receiver's approach
                auto rpose = [&](double back) {
                  Eigen::Isometry3d p = turned * rtool;
                  p.pretranslate(-back * ra);
                  return p;
                };
                // The receiver empty, the giver holding the object at the site.
                WorldState rstate = none;
                rstate.others.push_back({g, qg, o});
                rscene.set_state(rstate);
                IkOptions rik = ik;
                rik.max_solutions = 1;
                rik.seed = ik.seed * 31 + t;
                auto rqs = solve_ik(R.robot, R.to_base(rpose(R.grasp.pregrasp_distance)), rik, R.home,
                                    [&](std::span<const double> q) { return !rscene.in_collision(q); });
                for (const auto& qr : rqs) {
                  rcontact.set_state(rstate);
                  rcontact.set_opening(R.approach_opening(o));
                  auto approach = tool_line(
                      R, qr, R.grasp.pregrasp_distance,
                      [&](double u) { return rpose(R.grasp.pregrasp_distance * (1.0 - u)); },
                      [&](std::span<const double> q) { return !rcontact.in_collision(q); }, near);
                  if (approach.empty()) continue;
                  // The giver lets go and backs off, the receiver holding it.
                  WorldState gstate = none;
                  gstate.others.push_back({r, approach.back(), o});
                  gcontact.set_state(gstate);
                  gcontact.set_opening(G.approach_opening(o));
                  auto retreat = tool_line(
                      G, qg, gc.pregrasp_distance,
                      [&](double u) {
                        Eigen::Isometry3d p = gtool;
                        p.pretranslate(-gc.pregrasp_distance * u * ga);
                        return p;
                      },
                      [&](std::span<const double> q) { return !gcontact.in_collision(q); }, near);
                  if (retreat.empty()) continue;
                  // Both post-images keep the padding, each with the other where it ends.
                  gscene.set_state(gstate);
                  const bool gfree = !gscene.in_collision(retreat.back());
                  WorldState rhold = none;
                  rhold.held = o;
                  rhold.others.push_back({g, retreat.back(), std::nullopt});
                  rscene.set_state(rhold);
                  const bool rfree = !rscene.in_collision(approach.back());
                  gscene.set_state(gholding);
                  if (!gfree || !rfree) continue;
                  im.giver.push_back(qg);
                  im.giver_post.push_back(retreat.back());
                  im.receiver.push_back(qr);
                  im.receiver_post.push_back(approach.back());
                  im.approach.push_back(std::move(approach));
                  im.retreat.push_back(std::move(retreat));
                  found = true;
                  break;
                }
              }
            }
          }
        }
    }
}

}  // namespace ltlmp::motion::detail
