// Motion-level validation of a several-arm plan (docs/validate.md, "Several
// arms"), written from docs/plan-format.md: the motions are executed one at a
// time in their order; each is the motion of its arm before that arm's next
// GRASP, PLACE or handoff, from where the arm's previous controller left it
// (its home at first), with the other arms standing where the replay has
// them. A handoff has two motions, the giver's then the receiver's; the
// receiver's ends at the handoff image paired with the giver's.
#include <ltlmp/planner/validate.hpp>

#include <algorithm>
#include <cmath>
#include <fmt/core.h>

#include <ltlmp/motion/collision.hpp>
#include <ltlmp/motion/controller.hpp>

#include "motion_checks.hpp"

namespace ltlmp::planner {
using namespace detail;
namespace {

// What the step's arms do there, as the plan says.
struct Event {
  enum class Kind { grasp, place, give, receive } kind;
  std::size_t arm = 0, step = 0, first = 0;  // the motion of `arm` covering steps first..step-1
  std::size_t partner = 0;                   // give / receive: the other arm
};

// The world of arm `arm` at step `st` (several arms): the objects as the
// step has them, what each arm holds then and with which grasp, every other
// arm at `where(j)`. Nullopt when the step names what the world lacks.
template <class Where>
std::optional<motion::WorldState> arm_world(const motion::World& world, const PlanStep& st, std::size_t arm,
                                            const std::vector<std::size_t>& held_grasp, Where&& where) {
  auto state = state_of(world, st);
  if (!state) return std::nullopt;
  state->held.reset();
  auto held_by = [&](std::size_t j) -> std::optional<std::size_t> {
    const auto& h = st.arms[j].holding;
    return h ? world.object_index(*h) : std::nullopt;
  };
  state->held = held_by(arm);
  state->held_grasp = held_grasp[arm];
  for (std::size_t j = 0; j < held_grasp.size(); ++j)
    if (j != arm) state->others.push_back({j, where(j), held_by(j), held_grasp[j]});
  return state;
}

}  // namespace

void validate_arm_motions(const scene::Scenario& s, const PlanFile& plan, const motion::World& world,
                          const ValidateOptions& opt, ValidationReport& r) {
  (void)s;
  r.motions_checked = true;
  r.motions = plan.motions.size();
  auto fail = [&](std::size_t k, std::string msg) { r.problems.push_back({Problem::Kind::Motion, k, std::move(msg)}); };
  auto plan_fail = [&](std::string msg) { r.problems.push_back({Problem::Kind::Plan, std::nullopt, std::move(msg)}); };
  if (world.arms.empty()) {
    plan_fail("the motions are several arms' (arm_joints, motions[].arm) but the geometry's robot has one arm");
    return;
  }
  const std::size_t K = world.arms.size();
  // Joints: every arm's, in order.
  std::vector<std::string> all;
  bool joints_ok = plan.arm_joints.size() == K;
  for (std::size_t k = 0; k < K; ++k) {
    std::vector<std::string> names;
    for (const auto& j : world.arms[k]->robot.joints()) names.push_back(j.name);
    all.insert(all.end(), names.begin(), names.end());
    if (k < plan.arm_joints.size() &&
        (plan.arm_joints[k].first != world.arms[k]->arm_name || plan.arm_joints[k].second != names))
      joints_ok = false;
  }
  if (!joints_ok) {
    std::string want;
    for (const auto& a : world.arms) want += fmt::format("{}{} ({} joints)", want.empty() ? "" : ", ", a->arm_name, a->robot.dof());
    plan_fail(fmt::format("arm_joints do not list the robot's arms and their joints in order: {}", want));
  }
  if (plan.joints != all)
    plan_fail(fmt::format("joints [{}] are not every arm's joints in order [{}]", join(plan.joints), join(all)));
  auto arm_of = [&](const std::string& name) -> std::optional<std::size_t> {
    for (std::size_t k = 0; k < K; ++k)
      if (world.arms[k]->arm_name == name) return k;
    return std::nullopt;
  };
  // Every step must give every arm, in the robot's order (validate_task names what is wrong otherwise).
  for (const auto& st : plan.steps) {
    if (st.arms.size() != K) return;
    for (std::size_t k = 0; k < K; ++k)
      if (st.arms[k].name != world.arms[k]->arm_name) return;
  }

  // The events the steps make, and the motions they need, in order.
  std::vector<Event> events;
  std::vector<std::size_t> first(K, 0);
  for (std::size_t i = 1; i < plan.steps.size(); ++i) {
    const PlanStep& st = plan.steps[i];
    const PlanStep& pv = plan.steps[i - 1];
    const auto a = arm_of(st.arm);
    if (!a) return;  // validate_task names it
    std::optional<std::size_t> giver;
    for (std::size_t k = 0; k < K; ++k)
      if (k != *a && pv.arms[k].action == "HOLD" && st.arms[k].action == "MOVE" && pv.arms[k].holding &&
          !st.arms[k].holding)
        giver = k;
    if (giver) {
      events.push_back({Event::Kind::give, *giver, i, first[*giver], *a});
      events.push_back({Event::Kind::receive, *a, i, first[*a], *giver});
      first[*giver] = first[*a] = i;
    } else if (pv.arms[*a].action != st.arms[*a].action &&
               (st.arms[*a].action == "GRASP" || st.arms[*a].action == "PLACE")) {
      // A GRASP where nothing rests, or a PLACE where something does, is no
      // action: the arm stays in that node (validate_task checks the rules).
      if (st.arms[*a].action == "GRASP" && !object_in(st, st.arms[*a].ee)) continue;
      if (st.arms[*a].action == "PLACE" && object_in(st, st.arms[*a].ee)) continue;
      events.push_back({st.arms[*a].action == "GRASP" ? Event::Kind::grasp : Event::Kind::place, *a, i, first[*a], 0});
      first[*a] = i + 1;
    }
  }
  if (plan.motions.size() != events.size()) {
    plan_fail(fmt::format("{} motions, but the steps have {} GRASPs, PLACEs and handoff sides (one motion each, "
                          "a handoff one per arm)",
                          plan.motions.size(), events.size()));
    return;
  }
  bool coverage = true;
  for (std::size_t k = 0; k < events.size(); ++k) {
    const auto& m = plan.motions[k];
    const auto& ev = events[k];
    const std::string& arm = world.arms[ev.arm]->arm_name;
    if (m.arm != arm || m.first_step != ev.first || m.last_step + 1 != ev.step) {
      fail(k, fmt::format("is {}'s, steps {}..{}, but the motion before step {}'s {} is {}'s, steps {}..{}",
                          m.arm.empty() ? std::string("no arm") : m.arm, m.first_step, m.last_step, ev.step,
                          ev.kind == Event::Kind::grasp ? "GRASP" : ev.kind == Event::Kind::place ? "PLACE" : "handoff",
                          arm, ev.first, ev.step - 1));
      coverage = false;
    }
  }
  if (!coverage) return;

  std::vector<motion::Configuration> now(K);
  for (std::size_t k = 0; k < K; ++k) now[k] = world.arms[k]->home;
  std::vector<std::size_t> held_grasp(K, 0);  // how each arm holds what it holds
  std::vector<std::optional<motion::CollisionScene>> scenes(K), lines(K), lines2(K);
  auto scene_of = [&](std::vector<std::optional<motion::CollisionScene>>& v, std::size_t k) -> motion::CollisionScene& {
    if (!v[k]) v[k].emplace(*world.arms[k], 0.0, motion::MeshCheck::exact);
    return *v[k];
  };
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t handoff_image = kNone;  // the giver's, for the receiver's motion
  for (std::size_t k = 0; k < plan.motions.size(); ++k) {
    const auto& m = plan.motions[k];
    const Event& ev = events[k];
    const motion::World& A = *world.arms[ev.arm];
    const PlanStep& before = plan.steps[ev.step - 1];
    const PlanStep& at = plan.steps[ev.step];
    // The world of the motion: the objects before its step, every other arm where it stands.
    auto base = arm_world(world, before, ev.arm, held_grasp, [&](std::size_t j) { return now[j]; });
    if (!base) {
      fail(k, fmt::format("the objects of step {} do not name the world's objects and locations", ev.step - 1));
      return;
    }
    motion::WorldState state = std::move(*base);
    motion::WorldState end_state = state;  // the world of its controller
    // Two arms at once (with_previous): the partner moves in lockstep, waypoint
    // for waypoint; the world while both move is the one before the earlier
    // action, the partner holding what it held then.
    const PlanMotion* partner = nullptr;
    std::size_t partner_arm = 0;
    const std::size_t next = k + 1;
    const bool first_of_pair = next < plan.motions.size() && plan.motions[next].with_previous;
    if (k == 0 && m.with_previous) {
      fail(k, "runs with the previous motion, but it is the first");
      return;
    }
    if (m.with_previous || first_of_pair) {
      const std::size_t pk = m.with_previous ? k - 1 : next;
      partner = &plan.motions[pk];
      partner_arm = events[pk].arm;
      const Event& pe = events[pk];
      const bool gp = [](const Event& e) { return e.kind == Event::Kind::grasp || e.kind == Event::Kind::place; }(ev) &&
                      (pe.kind == Event::Kind::grasp || pe.kind == Event::Kind::place);
      const motion::World& P = *world.arms[partner_arm];
      bool sizes = partner->path.size() == m.path.size();
      for (const auto& q : partner->path) sizes = sizes && q.size() == P.robot.dof();
      if (m.with_previous && k >= 2 && plan.motions[k - 1].with_previous) {
        fail(k, "runs with the previous motion, which runs with the one before: two arms at once at most");
        return;
      }
      if (partner_arm == ev.arm || !gp) {
        fail(m.with_previous ? k : next, "runs with the previous motion, but only two arms' motions before a GRASP or "
                                         "PLACE each can (no handoff)");
        return;
      }
      if (!sizes) {
        fail(m.with_previous ? k : next, fmt::format("runs with the previous motion but their paths differ in length "
                                                     "or joint count ({} and {} waypoints)",
                                                     plan.motions[m.with_previous ? k - 1 : k].path.size(),
                                                     plan.motions[m.with_previous ? k : next].path.size()));
        return;
      }
      if (m.with_previous) {
        const PlanStep& earlier = plan.steps[events[k - 1].step - 1];
        auto then = arm_world(world, earlier, ev.arm, held_grasp,
                              [&](std::size_t j) { return j == partner_arm ? partner->path.front() : now[j]; });
        if (!then) return;
        state = std::move(*then);
      } else {
        for (auto& p : end_state.others)
          if (p.arm == partner_arm) p.q = partner->path.back();  // waiting at its pre-image
      }
    }
    const motion::RobotModel* partner_robot = partner ? &world.arms[partner_arm]->robot : nullptr;
    auto partner_at = [&](std::size_t w, double f, std::vector<double>& out) {
      const auto& a = partner->path[w];
      const auto& b = partner->path[std::min(w + 1, partner->path.size() - 1)];
      along(*partner_robot, a, b, f, out);
    };
    const std::optional<std::string> want = before.arms[ev.arm].holding;
    if (m.holding != want)
      fail(k, fmt::format("holding {} but {} holds {} before step {}", m.holding.value_or("nothing"), A.arm_name,
                          want.value_or("nothing"), ev.step));
    if (m.path.empty()) {
      fail(k, "empty path");
      return;
    }
    for (std::size_t w = 0; w < m.path.size(); ++w) {
      const auto& q = m.path[w];
      if (q.size() != A.robot.dof()) {
        fail(k, fmt::format("waypoint {} has {} joint values, arm {} has {} joints", w, q.size(), A.arm_name, A.robot.dof()));
        return;
      }
      for (std::size_t j = 0; j < q.size(); ++j) {
        const auto& jt = A.robot.joints()[j];
        if (!std::isfinite(q[j]) || !jt.within_limits(q[j], opt.limit_tolerance)) {  // continuous: any angle
          fail(k, fmt::format("waypoint {}: joint {} = {} outside its limits [{}, {}]", w, jt.name, q[j], jt.lower, jt.upper));
          return;
        }
      }
    }
    if (distance(A.robot, m.path.front(), now[ev.arm]) > opt.endpoint_tolerance)
      fail(k, ev.first == 0 ? fmt::format("does not start at arm {}'s home configuration", A.arm_name)
                            : fmt::format("does not start where arm {}'s controller before step {} left it (its post-image)",
                                          A.arm_name, ev.first));
    // Collisions: every waypoint, every edge at the resolution.
    motion::CollisionScene& scene = scene_of(scenes, ev.arm);
    try {
      scene.set_state(state);
    } catch (const std::invalid_argument& e) {
      fail(k, fmt::format("world state of step {}: {}", ev.step - 1, e.what()));
      return;
    }
    // Every waypoint and every edge point at the resolution: the first
    // contact is the problem; the nearest approach to obstacles and resting
    // objects is measured at each free sample (other arms: contacts only).
    bool stop = false;
    auto sample = [&](std::span<const double> q, auto&& where) {
      if (stop) return;
      if (auto c = scene.first_contact(q)) {
        fail(k, fmt::format("{} in collision ({})", where(), contact_text(c)));
        stop = true;
        return;
      }
      if (auto text = measure_clearance(scene, q, k, where, opt, r); !text.empty()) {
        fail(k, std::move(text));
        stop = true;
      }
    };
    std::vector<double> pq;
    for (std::size_t w = 0; w < m.path.size() && !stop; ++w) {
      if (partner) {
        partner_at(w, 0.0, pq);
        scene.move_other(partner_arm, pq);
      }
      sample(m.path[w], [w] { return fmt::format("waypoint {}", w); });
    }
    std::vector<double> q;
    for (std::size_t w = 0; w + 1 < m.path.size() && !stop; ++w) {
      const auto& a = m.path[w];
      const auto& b = m.path[w + 1];
      double d = distance(A.robot, a, b);
      if (partner) d = std::max(d, distance(*partner_robot, partner->path[w], partner->path[w + 1]));
      const auto n = static_cast<std::size_t>(std::ceil(d / opt.resolution));
      for (std::size_t t = 1; t < n && !stop; ++t) {
        const double f = static_cast<double>(t) / static_cast<double>(n);
        along(A.robot, a, b, f, q);
        if (partner) {
          partner_at(w, f, pq);
          scene.move_other(partner_arm, pq);
        }
        sample(q, [&] { return fmt::format("edge {} -> {} at {:.3f} of the way", w, w + 1, f); });
      }
    }
    // The end, and where the controller leaves the arms.
    const auto obj_name = ev.kind == Event::Kind::grasp ? object_in(at, at.arms[ev.arm].ee)
                          : ev.kind == Event::Kind::place ? at.arms[ev.arm].holding
                          : ev.kind == Event::Kind::give ? before.arms[ev.arm].holding
                                                         : before.arms[ev.partner].holding;
    const auto obj = obj_name ? world.object_index(*obj_name) : std::nullopt;
    if (!obj) {
      fail(k, fmt::format("step {} names no object of the world for its controller", ev.step));
      return;
    }
    if (ev.kind == Event::Kind::grasp || ev.kind == Event::Kind::place) {
      const auto loc = world.location_index(at.arms[ev.arm].ee);
      if (!loc) {
        fail(k, fmt::format("step {}'s {} is at {}, which is no location of the world", ev.step, at.action, at.arms[ev.arm].ee));
        return;
      }
      const auto a = ev.kind == Event::Kind::grasp ? motion::Action::grasp : motion::Action::place;
      auto hit = matching(A.robot, A.pre_images(a, *loc, *obj), m.path.back(), opt.endpoint_tolerance);
      if (hit.empty()) {
        fail(k, fmt::format("does not end at a pre-image of arm {}'s {} of {} at {}", A.arm_name,
                            a == motion::Action::grasp ? "GRASP" : "PLACE", *obj_name, at.arms[ev.arm].ee));
        return;
      }
      // A PLACE uses the grasp that holds the object; the plan records the image's grasp.
      const auto& grasps = A.objects[*obj].grasps;
      if (a == motion::Action::place) {
        const std::size_t any = hit.front();
        std::erase_if(hit, [&](std::size_t i) { return A.image_grasp(*loc, *obj, i) != held_grasp[ev.arm]; });
        if (hit.empty()) {
          fail(k, fmt::format("ends at arm {}'s PLACE pre-image of {} at {} for grasp '{}', but it holds {} with grasp "
                              "'{}' (a PLACE uses the grasp that holds the object)",
                              A.arm_name, *obj_name, at.arms[ev.arm].ee, grasps.at(A.image_grasp(*loc, *obj, any)).name,
                              *obj_name, grasps.at(held_grasp[ev.arm]).name));
          return;
        }
      }
      if (m.grasp && std::none_of(hit.begin(), hit.end(), [&](std::size_t i) {
            return grasps.at(A.image_grasp(*loc, *obj, i)).name == m.grasp->name;
          }))
        fail(k, fmt::format("records grasp '{}' but ends at a pre-image of grasp '{}'", m.grasp->name,
                            grasps.at(A.image_grasp(*loc, *obj, hit.front())).name));
      if (a == motion::Action::grasp) held_grasp[ev.arm] = A.image_grasp(*loc, *obj, hit.front());
      // One free controller is enough, with the other arms where they stand.
      std::optional<motion::Contact> contact;
      bool free = A.images[*loc][*obj].approach.size() <= hit.front();
      for (std::size_t i : hit) {
        if (free) break;
        contact = motion::controller_contact(scene_of(lines, ev.arm), *loc, *obj, i, end_state);
        free = !contact;
        if (free) now[ev.arm] = A.post_images(a, *loc, *obj)[i];
      }
      if (!free)
        fail(k, fmt::format("step {}'s {} of {} at {} by {}: the controller's lines are in collision ({})", ev.step,
                            a == motion::Action::grasp ? "GRASP" : "PLACE", *obj_name, at.arms[ev.arm].ee, A.arm_name,
                            contact_text(contact)));
      else if (A.images[*loc][*obj].approach.size() <= hit.front())
        now[ev.arm] = A.post_images(a, *loc, *obj)[hit.front()];
      continue;
    }
    const std::string& node = at.arms[ev.arm].ee;
    const auto site = world.handoff_site(node);
    const std::size_t giver = ev.kind == Event::Kind::give ? ev.arm : ev.partner;
    const std::size_t receiver = ev.kind == Event::Kind::give ? ev.partner : ev.arm;
    const motion::HandoffImages* h = site ? world.handoff(*site, *obj, giver, receiver) : nullptr;
    if (!h) {
      fail(k, fmt::format("step {}'s handoff of {} at {} has no handoff images (geometry.handoffs)", ev.step, *obj_name, node));
      return;
    }
    if (ev.kind == Event::Kind::give) {
      const auto hit = matching(A.robot, h->giver, m.path.back(), opt.endpoint_tolerance);
      if (hit.empty()) {
        fail(k, fmt::format("does not end at a handoff image of {} giving {} at {}", A.arm_name, *obj_name, node));
        return;
      }
      const auto side = A.side_grasp(*obj);
      if (!side || held_grasp[ev.arm] != *side) {
        fail(k, fmt::format("{} hands {} over at {} holding it with grasp '{}'; a handoff holds it from the side",
                            A.arm_name, *obj_name, node, A.objects[*obj].grasps.at(held_grasp[ev.arm]).name));
        return;
      }
      handoff_image = hit.front();
      now[ev.arm] = m.path.back();
      continue;
    }
    // The receiver: the image paired with the giver's, then both controllers' lines.
    const std::size_t image = handoff_image;
    if (image >= h->receiver.size() || distance(A.robot, h->receiver[image], m.path.back()) > opt.endpoint_tolerance) {
      fail(k, image == kNone ? std::string("ends a handoff the giver's motion did not reach")
                            : fmt::format("does not end at the receiver's handoff image paired with the giver's (image {})", image));
      return;
    }
    motion::WorldState rest = end_state;
    rest.held.reset();
    std::erase_if(rest.others, [&](const motion::ArmPose& p) { return p.arm == giver; });
    if (auto c = motion::handoff_contact(scene_of(lines, receiver), scene_of(lines2, giver), *h, *obj, giver, receiver,
                                         image, rest))
      fail(k, fmt::format("step {}'s handoff of {} at {}: a line is in collision ({})", ev.step, *obj_name, node,
                          contact_text(c)));
    now[giver] = h->giver_post[image];
    now[receiver] = h->receiver_post[image];
    held_grasp[receiver] = world.arms[receiver]->side_grasp(*obj).value_or(0);
    handoff_image = kNone;
  }
}

}  // namespace ltlmp::planner
