// Motion-level plan validation (docs/validate.md): joint names, segment
// coverage, configurations, endpoints at pre-/post-images, collisions.
#include <ltlmp/planner/validate.hpp>

#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <stdexcept>

#include <ltlmp/motion/collision.hpp>

#include "motion_checks.hpp"

namespace ltlmp::planner {
using namespace detail;
namespace {

struct Run {
  std::size_t first = 0, last = 0;
  bool followed = false;   // a GRASP or PLACE follows at last + 1
};

std::vector<Run> runs_of(const PlanFile& p) {
  std::vector<Run> out;
  const auto travel = [&](std::size_t i) { return p.steps[i].action == "MOVE" || p.steps[i].action == "HOLD"; };
  for (std::size_t i = 0; i < p.steps.size();) {
    if (!travel(i)) { ++i; continue; }
    std::size_t j = i;
    while (j + 1 < p.steps.size() && travel(j + 1)) ++j;
    const bool followed = j + 1 < p.steps.size() &&
                          (p.steps[j + 1].action == "GRASP" || p.steps[j + 1].action == "PLACE");
    out.push_back({i, j, followed});
    i = j + 1;
  }
  return out;
}

// Whether no two objects rest at the same location (what CollisionScene
// accepts).
bool one_per_location(const motion::WorldState& state) {
  std::vector<int> at;
  for (int p : state.placement)
    if (p != motion::WorldState::nowhere) at.push_back(p);
  std::sort(at.begin(), at.end());
  return std::adjacent_find(at.begin(), at.end()) == at.end();
}

// A GRASP or PLACE step's site in the world: where, which object (the one
// resting there for a GRASP, the held one for a PLACE) and the action;
// known() when the step is one and the world has both.
struct Site {
  std::optional<std::size_t> loc, obj;
  std::optional<std::string> name;   // the object's
  motion::Action action = motion::Action::grasp;
  bool event = false;                // a GRASP or a PLACE
  [[nodiscard]] bool known() const { return event && loc && obj; }
};
Site site_of(const motion::World& world, const PlanStep& s) {
  Site out;
  out.event = s.action == "GRASP" || s.action == "PLACE";
  out.action = s.action == "GRASP" ? motion::Action::grasp : motion::Action::place;
  out.loc = world.location_index(s.ee);
  out.name = s.action == "GRASP" ? object_in(s, s.ee) : s.holding;
  out.obj = out.name ? world.object_index(*out.name) : std::nullopt;
  return out;
}

}  // namespace

void validate_motions(const scene::Scenario& s, const PlanFile& plan, const motion::World& world,
                      const ValidateOptions& opt, ValidationReport& r) {
  if (!world.arms.empty() || !plan.arm_joints.empty() ||
      std::any_of(plan.motions.begin(), plan.motions.end(), [](const PlanMotion& m) { return !m.arm.empty(); })) {
    validate_arm_motions(s, plan, world, opt, r);
    return;
  }
  r.motions_checked = true;
  r.motions = plan.motions.size();
  auto fail = [&](std::size_t k, std::string msg) { r.problems.push_back({Problem::Kind::Motion, k, std::move(msg)}); };
  auto plan_fail = [&](std::string msg) { r.problems.push_back({Problem::Kind::Plan, std::nullopt, std::move(msg)}); };

  const auto& robot = world.robot;
  std::vector<std::string> names;
  for (const auto& j : robot.joints()) names.push_back(j.name);
  if (plan.joints != names)
    plan_fail(fmt::format("joints [{}] ({}) are not the robot's [{}] ({})", join(plan.joints), plan.joints.size(),
                          join(names), names.size()));

  // Coverage: one motion per MOVE/HOLD run that a GRASP or PLACE follows, in
  // order; the final run may have one too (it has no goal).
  const auto runs = runs_of(plan);
  std::size_t needed = 0;
  for (const auto& run : runs) needed += run.followed ? 1 : 0;
  const bool final_optional = !runs.empty() && !runs.back().followed;
  if (plan.motions.size() != needed && !(final_optional && plan.motions.size() == needed + 1)) {
    plan_fail(fmt::format("{} motions, but the steps have {} MOVE/HOLD segments ending at a GRASP or PLACE{}",
                          plan.motions.size(), needed, final_optional ? " (and a final segment that may have one)" : ""));
    return;
  }
  bool coverage = true;
  for (std::size_t k = 0; k < plan.motions.size(); ++k) {
    const auto& m = plan.motions[k];
    if (m.first_step != runs[k].first || m.last_step != runs[k].last) {
      fail(k, fmt::format("covers steps {}..{}, but segment {} is steps {}..{} (a maximal run of MOVE/HOLD steps)",
                          m.first_step, m.last_step, k, runs[k].first, runs[k].last));
      coverage = false;
    }
  }
  if (!coverage) return;

  // Exact shapes: a collision is a problem whatever padding the plan used;
  // the nearest approach is measured and reported beside it.
  motion::CollisionScene scene(world, 0.0, motion::MeshCheck::exact);
  motion::CollisionScene controller_scene(world, 0.0, motion::MeshCheck::exact);
  // The GRASP/PLACE controller of the step after motion k, run from the
  // pre-images `images` the motion may have ended at: its approach line
  // (fingers open, object resting) and lift line (object held) must be free
  // in the step's world (other objects may stand in the way).
  auto check_controller = [&](std::size_t k, std::size_t step, std::size_t loc, std::size_t obj,
                              const std::vector<std::size_t>& images) {
    const PlanStep& st = plan.steps[step];
    const auto at_step = state_of(world, st);
    if (!at_step) return;  // named when the motion's own state is built
    std::optional<motion::Contact> first;
    std::string which;
    for (std::size_t i : images) {
      const auto& im = world.images[loc][obj];
      if (i >= im.approach.size()) return;  // no lines recorded
      motion::WorldState resting = *at_step, holding = *at_step;
      // Two objects at one location (another object standing where this
      // one rests, or two others sharing a spot) are the step's own problem
      // (validate_task names it, and the motion's world state check); the
      // lines cannot be checked in such a world: the collision scene refuses
      // it with an exception (found twice by fuzz/targets/plan.cpp).
      resting.held.reset();
      resting.placement[obj] = static_cast<int>(loc);
      if (!one_per_location(resting)) return;
      holding.placement[obj] = motion::WorldState::nowhere;
      holding.held = obj;
      holding.held_grasp = world.image_grasp(loc, obj, i);
      controller_scene.set_state(resting);
      controller_scene.set_opening(world.approach_opening(obj, holding.held_grasp));
      auto c = line_contact(controller_scene, im.approach[i], opt.resolution);
      std::string line = st.action == "GRASP" ? "approach" : "retreat";
      if (!c) {
        controller_scene.set_state(holding);
        c = line_contact(controller_scene, im.lift[i], opt.resolution);
        line = st.action == "GRASP" ? "lift" : "lowering";
      }
      if (!c) return;  // one free controller is enough
      if (!first) first = c, which = line;
    }
    if (first)
      fail(k, fmt::format("step {}'s {} of {} at {}: the controller's {} line is in collision ({})", step, st.action,
                          world.objects[obj].name, world.locations[loc].name, which, contact_text(first)));
  };
  std::optional<std::vector<std::size_t>> paired;   // image indices matched by the previous motion's end
  std::size_t held_grasp = 0;  // the grasp of the GRASP pre-image the held object was taken at
  for (std::size_t k = 0; k < plan.motions.size(); ++k) {
    const auto& m = plan.motions[k];
    const PlanStep& first = plan.steps[m.first_step];
    const std::optional<std::string> want = first.action == "HOLD" ? first.holding : std::nullopt;
    if (m.holding != want)
      fail(k, fmt::format("holding {} but steps {}..{} hold {}", m.holding.value_or("nothing"), m.first_step,
                          m.last_step, want.value_or("nothing")));
    if (m.path.empty()) {
      fail(k, "empty path");
      paired.reset();
      continue;
    }
    // Configurations: size, finite, within limits (the first bad one).
    bool configs_ok = true;
    for (std::size_t w = 0; w < m.path.size() && configs_ok; ++w) {
      const auto& q = m.path[w];
      if (q.size() != robot.dof()) {
        fail(k, fmt::format("waypoint {} has {} joint values, the robot has {} joints", w, q.size(), robot.dof()));
        configs_ok = false;
        break;
      }
      for (std::size_t j = 0; j < q.size(); ++j) {
        const auto& jt = robot.joints()[j];
        if (!std::isfinite(q[j])) {
          fail(k, fmt::format("waypoint {}: joint {} is not finite", w, jt.name));
          configs_ok = false;
          break;
        }
        if (!jt.within_limits(q[j], opt.limit_tolerance)) {  // a continuous joint: any angle
          fail(k, fmt::format("waypoint {}: joint {} = {} outside its limits [{}, {}]", w, jt.name, q[j], jt.lower,
                              jt.upper));
          configs_ok = false;
          break;
        }
      }
    }
    if (!configs_ok) {
      paired.reset();
      continue;
    }

    // Start: the robot's home, or the post-image of the GRASP/PLACE before.
    const auto& q0 = m.path.front();
    if (m.first_step == 0) {
      if (world.home.size() != q0.size() || distance(robot, world.home, q0) > opt.endpoint_tolerance)
        fail(k, "does not start at the robot's home configuration");
    } else {
      const PlanStep& prev = plan.steps[m.first_step - 1];
      const Site site = site_of(world, prev);
      const auto& obj_name = site.name;
      if (site.known()) {
        const auto& post = world.post_images(site.action, *site.loc, *site.obj);
        const auto hit = matching(robot, post, q0, opt.endpoint_tolerance);
        if (hit.empty())
          fail(k, fmt::format("does not start at a post-image of step {}'s {} ({} at {})", m.first_step - 1,
                              prev.action, *obj_name, prev.ee));
        else if (paired && std::none_of(hit.begin(), hit.end(), [&](std::size_t i) {
                   return std::find(paired->begin(), paired->end(), i) != paired->end();
                 }))
          fail(k, fmt::format("starts at {} post-image {} but motion {} ended at pre-image {} (pre-image i pairs "
                              "with post-image i)", prev.action, hit.front(), k - 1, paired->front()));
      }
    }
    paired.reset();

    // End: a pre-image of the GRASP/PLACE that follows.
    if (m.last_step + 1 < plan.steps.size()) {
      const PlanStep& next = plan.steps[m.last_step + 1];
      const Site site = site_of(world, next);
      const auto &loc = site.loc, &obj = site.obj;
      const auto& obj_name = site.name;
      const auto a = site.action;
      if (site.known()) {
        const auto& pre = world.pre_images(a, *loc, *obj);
        const auto hit = matching(robot, pre, m.path.back(), opt.endpoint_tolerance);
        if (pre.empty())   // World::unreachable: no motion can end there
          fail(k, fmt::format("ends at step {}'s {} of {} at {}, which has no collision-free pre-image (the pair is "
                              "unreachable, docs/geometry.md)",
                              m.last_step + 1, next.action, *obj_name, next.ee));
        else if (hit.empty())
          fail(k, fmt::format("does not end at a pre-image of step {}'s {} ({} at {}) within {} rad", m.last_step + 1,
                              next.action, *obj_name, next.ee, opt.endpoint_tolerance));
        else {
          // Grasps: a PLACE pre-image of the grasp that holds the object
          // (else the object would not come to rest as the location says);
          // what the plan records is the image's grasp.
          std::vector<std::size_t> usable = hit;
          const auto& grasps = world.objects[*obj].grasps;
          if (a == motion::Action::place) {
            std::erase_if(usable, [&](std::size_t i) { return world.image_grasp(*loc, *obj, i) != held_grasp; });
            if (usable.empty())
              fail(k, fmt::format("ends at a pre-image of step {}'s PLACE of {} at {} for grasp '{}', but {} is held "
                                  "with grasp '{}' (a PLACE uses the grasp that holds the object)",
                                  m.last_step + 1, *obj_name, next.ee, grasps.at(world.image_grasp(*loc, *obj, hit.front())).name,
                                  *obj_name, grasps.at(held_grasp).name));
          }
          if (!usable.empty() && m.grasp &&
              std::none_of(usable.begin(), usable.end(), [&](std::size_t i) {
                return grasps.at(world.image_grasp(*loc, *obj, i)).name == m.grasp->name;
              }))
            fail(k, fmt::format("records grasp '{}' but ends at a pre-image of grasp '{}' (step {}'s {} of {} at {})",
                                m.grasp->name, grasps.at(world.image_grasp(*loc, *obj, usable.front())).name,
                                m.last_step + 1, next.action, *obj_name, next.ee));
          if (!usable.empty()) {
            paired = usable;
            check_controller(k, m.last_step + 1, *loc, *obj, usable);
            if (a == motion::Action::grasp) held_grasp = world.image_grasp(*loc, *obj, usable.front());
          }
        }
      }
    }

    // The world state of the segment: placements and the held object.
    motion::WorldState state;
    state.placement.assign(world.objects.size(), motion::WorldState::nowhere);
    bool state_ok = true;
    for (const auto& [o, l] : first.objects) {
      const auto oi = world.object_index(o);
      if (!oi) { state_ok = false; break; }
      if (l == "gripper") continue;
      const auto li = world.location_index(l);
      if (!li) { state_ok = false; break; }
      state.placement[*oi] = static_cast<int>(*li);
    }
    if (state_ok && m.holding) {
      if (auto h = world.object_index(*m.holding)) {
        state.held = *h;
        state.held_grasp = held_grasp < world.objects[*h].grasps.size() ? held_grasp : 0;
      } else {
        state_ok = false;
      }
    }
    if (!state_ok) {
      fail(k, fmt::format("the objects of step {} do not name the world's objects and locations", m.first_step));
      continue;
    }
    try {
      scene.set_state(state);
    } catch (const std::invalid_argument& e) {
      fail(k, fmt::format("world state of step {}: {}", m.first_step, e.what()));
      continue;
    }

    // Collisions and clearance: every waypoint, then every edge at the resolution.
    bool hit = false;
    bool too_near = false;  // one min_clearance problem per motion
    auto measure = [&](std::span<const double> q, auto&& where) {
      auto text = measure_clearance(scene, q, k, where, opt, r);
      if (!text.empty() && !too_near) {
        fail(k, std::move(text));
        too_near = true;
      }
    };
    for (std::size_t w = 0; w < m.path.size() && !hit; ++w) {
      if (auto c = scene.first_contact(m.path[w])) {
        fail(k, fmt::format("waypoint {} in collision ({})", w, contact_text(c)));
        hit = true;
      } else {
        measure(m.path[w], [w] { return fmt::format("waypoint {}", w); });
      }
    }
    std::vector<double> q;
    for (std::size_t w = 0; w + 1 < m.path.size() && !hit; ++w) {
      const auto& a = m.path[w];
      const auto& b = m.path[w + 1];
      // The short way round for a continuous joint (3.1 -> -3.1 is 0.08 rad).
      const auto n = static_cast<std::size_t>(std::ceil(distance(robot, a, b) / opt.resolution));
      for (std::size_t t = 1; t < n && !hit; ++t) {
        const double f = static_cast<double>(t) / static_cast<double>(n);
        along(robot, a, b, f, q);
        if (auto c = scene.first_contact(q)) {
          fail(k, fmt::format("edge {} -> {} in collision at {:.3f} of the way ({})", w, w + 1, f, contact_text(c)));
          hit = true;
        } else {
          measure(q, [&] { return fmt::format("edge {} -> {} at {:.3f} of the way", w, w + 1, f); });
        }
      }
    }
  }
}

}  // namespace ltlmp::planner
