#include "guide_world.hpp"

#include <algorithm>

namespace ltlmp::planner::detail {

// The step of the first PLACE of `obj` after step `after`, if the guide has one.
std::optional<std::size_t> GuideWorld::next_place(const std::vector<product::GuideStep>& steps, std::size_t after,
                                             std::size_t obj) {
  for (std::size_t j = after + 1; j < steps.size(); ++j) {
    const auto& st = steps[j].step;
    if (st.action == abstraction::Action::Place && st.holding && *st.holding == obj) return st.ee;
  }
  return std::nullopt;
}
// The grasps arm k's PLACE of `obj` at `loc` has pre-images of (sorted, distinct).
std::vector<std::size_t> GuideWorld::place_grasps(std::size_t k, std::size_t loc, std::size_t obj) const {
  std::vector<std::size_t> out;
  const auto& images = geo_.arm_pre_images(k, motion::Action::place, loc, obj);
  for (std::size_t i = 0; i < images.size(); ++i) out.push_back(geo_.arm_image_grasp(k, loc, obj, i));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// The world before step e: resting objects, arm k's held object, the
// other arms where `now` has them with what they hold.
motion::WorldState GuideWorld::arm_state(const abstraction::Step& before, std::size_t k, const std::vector<ArmNow>& now) const {
  motion::WorldState state;
  for (auto p : before.objects)
    state.placement.push_back(p < s_.num_locations() ? static_cast<int>(p) : motion::WorldState::nowhere);
  if (before.arms[k].holding) {
    state.held = *before.arms[k].holding;
    state.held_grasp = now[k].held_grasp;
  }
  for (std::size_t j = 0; j < now.size(); ++j)
    if (j != k) {
      std::optional<std::size_t> h;
      if (before.arms[j].holding) h = *before.arms[j].holding;
      state.others.push_back({j, now[j].q, h, h ? now[j].held_grasp : 0});
    }
  return state;
}

std::vector<ArmEvent> GuideWorld::arm_events(const std::vector<product::GuideStep>& steps) const {
  using abstraction::Action;
  std::vector<ArmEvent> out;
  const std::size_t K = geo_.num_arms();
  for (std::size_t e = 1; e < steps.size(); ++e) {
    const abstraction::Step& st = steps[e].step;
    const abstraction::Step& before = steps[e - 1].step;
    ArmEvent ev;
    ev.e = e;
    ev.arm = st.arm;
    for (std::size_t k = 0; k < K; ++k)
      if (k != ev.arm && before.arms[k].action == Action::Hold && st.arms[k].action == Action::Move &&
          before.arms[k].holding && !st.arms[k].holding)
        ev.giver = k;
    if (ev.giver) {
      ev.obj = *before.arms[*ev.giver].holding;
      ev.loc = st.arms[ev.arm].ee;
      out.push_back(ev);
      continue;
    }
    const auto& now = st.arms[ev.arm];
    if (before.arms[ev.arm].action == now.action || (now.action != Action::Grasp && now.action != Action::Place))
      continue;
    ev.grasp = now.action == Action::Grasp;
    ev.loc = now.ee;
    if (ev.grasp) {
      // An arm may go into GRASP where nothing rests and stay there to the
      // guide's end (the other arms finish the task; the abstraction has
      // that edge for every arm): no action, no motion.
      const auto it = std::find(st.objects.begin(), st.objects.end(), now.ee);
      if (it == st.objects.end()) continue;
      ev.obj = static_cast<std::size_t>(it - st.objects.begin());
    } else {
      // Likewise a PLACE where another object rests.
      if (std::find(st.objects.begin(), st.objects.end(), now.ee) != st.objects.end()) continue;
      ev.obj = *now.holding;
    }
    out.push_back(ev);
  }
  return out;
}

// The goals of arm `a`'s GRASP/PLACE of event `ev` in the objects' world
// `objects` (no other arms).
ArmGoal GuideWorld::arm_goal(const ArmEvent& ev, const motion::WorldState& objects, std::vector<std::size_t> allowed) const {
  const motion::Action action = ev.grasp ? motion::Action::grasp : motion::Action::place;
  ArmGoal goal;
  goal.allowed = std::move(allowed);
  const auto& images = geo_.arm_pre_images(ev.arm, action, ev.loc, ev.obj);
  bool any_free = false;
  for (std::size_t i = 0; i < images.size(); ++i)
    if (geo_.arm_controller_free(ev.arm, ev.loc, ev.obj, i, objects)) {
      any_free = true;
      if (!grasp_allowed(goal.allowed, geo_.arm_image_grasp(ev.arm, ev.loc, ev.obj, i))) continue;
      goal.goals.push_back(images[i]);
      goal.usable.push_back(i);
    }
  goal.wrong_grasp = goal.goals.empty() && any_free;
  goal.objects_only_empty = !any_free;
  goal.why = images.empty() ? "the arm has no collision-free pre-image there"
                            : "every pre-image's approach or lift line is blocked";
  return goal;
}

// The grasps event n's goals may have: a PLACE's, the one the arm holds
// with; a GRASP's, those the object's next event can continue with (its
// next PLACE's images by this arm, a handoff's grasp); empty: any.
std::vector<std::size_t> GuideWorld::event_grasps(const std::vector<ArmEvent>& events, std::size_t n,
                                      const std::vector<ArmNow>& now) const {
  const ArmEvent& ev = events[n];
  if (!ev.grasp) return {now[ev.arm].held_grasp};
  for (std::size_t m = n + 1; m < events.size(); ++m) {
    const ArmEvent& nx = events[m];
    if (nx.obj != ev.obj) continue;
    if (nx.giver) return *nx.giver == ev.arm ? std::vector<std::size_t>{geo_.handoff_grasp(ev.obj)} : std::vector<std::size_t>{};
    if (!nx.grasp && nx.arm == ev.arm) return place_grasps(ev.arm, nx.loc, ev.obj);
    return {};
  }
  return {};
}

motion::WorldState GuideWorld::objects_before(const abstraction::Step& before) const {
  motion::WorldState state;
  for (auto p : before.objects)
    state.placement.push_back(p < s_.num_locations() ? static_cast<int>(p) : motion::WorldState::nowhere);
  return state;
}

// The goals of a GRASP/PLACE in `state`: pre-images whose controller
// (approach, lift) is blocked there are none; usable[k] is goal k's image
// index.
std::pair<std::vector<motion::Configuration>, std::vector<std::size_t>> GuideWorld::goals_in(
    motion::Action action, std::size_t loc, std::size_t obj, const motion::WorldState& state,
    const std::vector<std::size_t>& allowed) const {
  const auto& images = geo_.pre_images(action, loc, obj);
  std::pair<std::vector<motion::Configuration>, std::vector<std::size_t>> out;
  for (std::size_t i = 0; i < images.size(); ++i)
    if (grasp_allowed(allowed, geo_.arm_image_grasp(0, loc, obj, i)) && geo_.controller_free(loc, obj, i, state)) {
      out.first.push_back(images[i]);
      out.second.push_back(i);
    }
  return out;
}

bool GuideWorld::grasp_allowed(const std::vector<std::size_t>& allowed, std::size_t g) {
  return allowed.empty() || std::find(allowed.begin(), allowed.end(), g) != allowed.end();
}

// The left-out objects in the way of a failed segment: it is planned once
// more with them taken away (a query of its own, its exploration not
// kept); those the motion found touches, or whose absence alone freed the
// approach or lift line of the pre-image it reached, are the answer. None
// when no such motion is found in the query time.
std::vector<std::size_t> GuideWorld::blockers(const std::vector<std::size_t>& candidates,
                                              const motion::Configuration& start, motion::Action action,
                                              std::size_t loc, std::size_t obj, const motion::WorldState& state,
                                              const std::vector<std::size_t>& allowed,
                                              const motion::SegmentLabel& segment, RunContext& run) const {
  motion::WorldState without = state;
  for (auto d : candidates) without.placement[d] = motion::WorldState::nowhere;
  const auto [goals, usable] = goals_in(action, loc, obj, without, allowed);
  const double left = run.left();
  if (goals.empty() || left <= 0 || run.cancelled()) return {};
  motion::MotionQuery q;
  q.start = start;
  q.goals = goals;
  q.state = without;
  q.segment = segment;  // no resume key: nothing of it is kept
  const auto res = run.plan(q, left);
  ++run.result.relevance_probes;
  if (!res) return {};
  auto found = geo_.objects_touched(res.path, state, candidates);
  const std::size_t image = usable.at(res.goal_index);
  if (!geo_.controller_free(loc, obj, image, state))
    for (auto d : candidates) {
      motion::WorldState w = without;
      w.placement[d] = state.placement[d];
      if (!geo_.controller_free(loc, obj, image, w)) found.push_back(d);
    }
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  return found;
}

ArmGoal GuideWorld::handoff_goal(const ArmEvent& ev, const motion::HandoffImages* h, const std::string& node,
                                 const motion::WorldState& objects, const std::vector<ArmNow>& now) const {
  ArmGoal gg;
  // Both arms hold the object with the handoff's grasp: a giver that holds
  // it otherwise cannot hand it over in this guide.
  gg.wrong_grasp = now[*ev.giver].held_grasp != geo_.handoff_grasp(ev.obj);
  if (h && !gg.wrong_grasp)
    for (std::size_t i = 0; i < h->giver.size(); ++i)
      if (geo_.handoff_free(node, ev.obj, *ev.giver, ev.arm, i, objects)) {
        gg.goals.push_back(h->giver[i]);
        gg.usable.push_back(i);
      }
  gg.objects_only_empty = gg.goals.empty() && !gg.wrong_grasp;
  gg.why = h ? "every handoff image's approach or retreat line is blocked"
             : "the geometry has no handoff pose there (geometry.handoffs) or no pair of arm configurations for it";
  return gg;
}

PlanMotion GuideWorld::plan_motion(std::size_t first, std::size_t last, const std::string& arm,
                                   std::optional<std::size_t> holding, std::vector<motion::Configuration> path,
                                   std::optional<PlanGrasp> grasp) const {
  PlanMotion m;
  m.first_step = first;
  m.last_step = last;
  m.arm = arm;
  if (holding) m.holding = s_.objects()[*holding].name;
  m.path = std::move(path);
  m.grasp = std::move(grasp);
  return m;
}

std::vector<double> GuideWorld::pair_key(const ArmEvent& ea, const ArmEvent& eb, const motion::Configuration& start_a,
                                         const motion::WorldState& state, const ArmGoal& ga, const ArmGoal& gb,
                                         const motion::WorldState& objects_b) {
  std::vector<double> key{static_cast<double>(ea.arm), static_cast<double>(eb.arm), static_cast<double>(ea.loc),
                          static_cast<double>(ea.obj), ea.grasp ? 1.0 : 0.0,   static_cast<double>(eb.loc),
                          static_cast<double>(eb.obj), eb.grasp ? 1.0 : 0.0};
  key.insert(key.end(), start_a.begin(), start_a.end());
  for (int p : state.placement) key.push_back(p);
  for (int p : objects_b.placement) key.push_back(p);
  key.push_back(state.held ? static_cast<double>(*state.held) : -1.0);
  key.push_back(static_cast<double>(state.held_grasp));
  const auto ok = others_key(state.others);
  key.insert(key.end(), ok.begin(), ok.end());
  // The grasps each may use (a separator between the two lists).
  for (auto x : ga.allowed) key.push_back(static_cast<double>(x));
  key.push_back(-1.0);
  for (auto x : gb.allowed) key.push_back(static_cast<double>(x));
  return key;
}

}  // namespace ltlmp::planner::detail
