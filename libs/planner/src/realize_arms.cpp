// Several arms' realisation of a guide (realize.hpp; docs/planner.md,
// "Several arms"): its GRASPs, PLACEs and handoffs one event at a time, in
// the guide's order, each arm from where its previous controller left it,
// the other arms standing where they are; two consecutive events of
// different arms as one motion of both where they allow it.
#include <utility>

#include <fmt/core.h>

#include "realize.hpp"

namespace ltlmp::planner::detail {

// Arm k's segment ending at step e: its own steps from now[k].first on and
// the edge into e (a handoff's is the receiver's step).
std::optional<std::size_t> Realizer::arm_segment(Realization& r, const std::vector<product::GuideStep>& steps,
                                                 std::size_t k, std::size_t e, std::vector<ArmNow>& now, int role,
                                                 motion::Action action, std::size_t loc, std::size_t obj,
                                                 std::size_t image, const ArmGoal& goal, const std::string& what,
                                                 RunContext& run, bool& interrupted) {
  const abstraction::Step& before = steps[e - 1].step;
  const motion::WorldState state = world_.arm_state(before, k, now);
  SegmentAsk ask;
  ask.key = QueryKey{now[k].q, action, loc,   obj, state.placement, state.held, k, role, image, others_key(state.others),
                     state.held_grasp, goal.allowed};
  ask.query.start = now[k].q;
  ask.query.goals = goal.goals;
  ask.query.state = state;
  ask.query.arm = k;
  ask.query.segment = motion::SegmentLabel{
      std::nullopt, loc < s_.num_locations() ? std::optional<std::size_t>(loc) : std::nullopt, state.held};
  ask.usable = goal.usable;
  ask.wrong_grasp = goal.wrong_grasp;
  // A failed query is dead in this world with the other arms where they
  // are: not a fact about the objects alone.
  if (goal.objects_only_empty) ask.dead_without_goals = goal.why;
  const ProductEdit edit{ProductEdit::Kind::solved, now[k].first + 1, e, k, 0};
  const auto answer = cache_.ask(ask, run);
  if (answer.answer == SegmentAnswer::interrupted) {
    interrupted = true;
    return std::nullopt;
  }
  if (!answer.ok()) {
    charge(r, answer, edit, what, state);
    return std::nullopt;
  }
  const Entry& en = *answer.entry;
  r.edits.push_back(edit);
  r.motions.push_back(world_.plan_motion(
      now[k].first, e - 1, geo_.arm_name(k), before.arms[k].holding, en.path,
      role == 0 ? geo_.arm_grasp_record(k, loc, obj, en.goal_index) : geo_.handoff_grasp_record(obj)));
  return en.goal_index;
}

// Two consecutive GRASPs/PLACEs of different arms, on different objects at
// different locations, planned as one motion of both arms (their joint
// space: MotionQuery::with_arm), then the two controllers in step order,
// each checked with the other arm where it then is. False (nothing
// changed) when that does not work out: the caller plans them one after
// the other.
bool Realizer::arm_pair(Realization& r, const std::vector<product::GuideStep>& steps,
                        const std::vector<ArmEvent>& events, std::size_t n, std::vector<ArmNow>& now, RunContext& run,
                        bool& interrupted) {
  const ArmEvent& ea = events[n];
  const ArmEvent& eb = events[n + 1];
  const std::size_t a = ea.arm, b = eb.arm;
  const abstraction::Step& before_a = steps[ea.e - 1].step;
  const abstraction::Step& before_b = steps[eb.e - 1].step;
  const ArmGoal ga = world_.arm_goal(ea, world_.objects_before(before_a), world_.event_grasps(events, n, now));
  const ArmGoal gb = world_.arm_goal(eb, world_.objects_before(before_b), world_.event_grasps(events, n + 1, now));
  if (ga.goals.empty() || gb.goals.empty()) return false;
  const motion::WorldState state = world_.arm_state(before_a, a, now);  // b at its start, holding what it holds
  const auto key = world_.pair_key(ea, eb, now[a].q, state, ga, gb, world_.objects_before(before_b));
  auto [it, fresh] = pairs_.try_emplace(key);
  PairEntry& pe = it->second;
  if (!fresh && !pe.solved) return false;
  if (fresh) {
    motion::MotionQuery q;
    q.arm = a;
    q.with_arm = b;
    q.start = now[a].q;
    q.start.insert(q.start.end(), now[b].q.begin(), now[b].q.end());
    std::vector<std::pair<std::size_t, std::size_t>> combo;
    for (std::size_t i = 0; i < ga.goals.size(); ++i)
      for (std::size_t j = 0; j < gb.goals.size(); ++j) {
        auto c = ga.goals[i];
        c.insert(c.end(), gb.goals[j].begin(), gb.goals[j].end());
        q.goals.push_back(std::move(c));
        combo.emplace_back(ga.usable[i], gb.usable[j]);
      }
    q.state = state;
    const auto answer = run.query(q);
    if (!answer) {
      pairs_.erase(it);  // asked again when the run goes on
      interrupted = true;
      return false;
    }
    const motion::MotionResult& res = *answer;
    if (!res) {  // pe stays unsolved: these two go one after the other
      ++run.result.segments_failed;
      return false;
    }
    const std::size_t na = now[a].q.size();
    for (const auto& c : res.path) {
      pe.path_a.emplace_back(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(na));
      pe.path_b.emplace_back(c.begin() + static_cast<std::ptrdiff_t>(na), c.end());
    }
    pe.image_a = combo.at(res.goal_index).first;
    pe.image_b = combo.at(res.goal_index).second;
    // The controllers where the arms then are: a's with b waiting at its
    // pre-image, b's with a at its post-image.
    const motion::Action act_a = ea.grasp ? motion::Action::grasp : motion::Action::place;
    const auto post_a = geo_.arm_post_images(a, act_a, ea.loc, ea.obj).at(pe.image_a);
    motion::WorldState wa = world_.objects_before(before_a);
    wa.others = state.others;
    for (auto& p : wa.others)
      if (p.arm == b) p.q = pe.path_b.back();
    motion::WorldState wb = world_.objects_before(before_b);
    wb.others = world_.arm_state(before_b, b, now).others;
    for (auto& p : wb.others)
      if (p.arm == a) p.q = post_a;
    pe.solved = geo_.arm_controller_free(a, ea.loc, ea.obj, pe.image_a, wa) &&
                geo_.arm_controller_free(b, eb.loc, eb.obj, pe.image_b, wb);
    if (!pe.solved) {
      ++run.result.segments_failed;
      return false;
    }
    ++run.result.segments_solved;
  } else {
    ++run.result.segments_recalled;
  }
  r.edits.push_back({ProductEdit::Kind::solved, now[a].first + 1, ea.e, a, 0});
  r.edits.push_back({ProductEdit::Kind::solved, now[b].first + 1, eb.e, b, 0});
  r.motions.push_back(world_.plan_motion(now[a].first, ea.e - 1, geo_.arm_name(a), before_a.arms[a].holding,
                                         pe.path_a, geo_.arm_grasp_record(a, ea.loc, ea.obj, pe.image_a)));
  r.motions.push_back(world_.plan_motion(now[b].first, eb.e - 1, geo_.arm_name(b), before_b.arms[b].holding,
                                         pe.path_b, geo_.arm_grasp_record(b, eb.loc, eb.obj, pe.image_b)));
  r.motions.back().with_previous = true;
  const motion::Action act_a = ea.grasp ? motion::Action::grasp : motion::Action::place;
  const motion::Action act_b = eb.grasp ? motion::Action::grasp : motion::Action::place;
  now[a].q = geo_.arm_post_images(a, act_a, ea.loc, ea.obj).at(pe.image_a);
  now[a].first = ea.e + 1;
  now[a].held_grasp = ea.grasp ? geo_.arm_image_grasp(a, ea.loc, ea.obj, pe.image_a) : 0;
  now[b].q = geo_.arm_post_images(b, act_b, eb.loc, eb.obj).at(pe.image_b);
  now[b].first = eb.e + 1;
  now[b].held_grasp = eb.grasp ? geo_.arm_image_grasp(b, eb.loc, eb.obj, pe.image_b) : 0;
  return true;
}

Realization Realizer::arms(const std::vector<product::GuideStep>& steps, RunContext& run) {
  Realization r;
  const auto failed = [&r] {
    r.outcome = Outcome::failed;
    return std::move(r);
  };
  const std::size_t K = geo_.num_arms();
  std::vector<ArmNow> now(K);
  for (std::size_t k = 0; k < K; ++k) now[k].q = geo_.arm_start(k);
  bool interrupted = false;
  const auto events = world_.arm_events(steps);
  for (std::size_t n = 0; n < events.size(); ++n) {
    const ArmEvent& ev = events[n];
    const std::size_t e = ev.e, a = ev.arm;
    const abstraction::Step& before = steps[e - 1].step;
    if (ev.giver) {
      // A handoff at the receiver's node: the giver to a handoff image,
      // then the receiver to the paired one.
      const std::size_t obj = ev.obj;
      const std::string& node = s_.node_name(static_cast<std::uint32_t>(ev.loc));
      const motion::HandoffImages* h = geo_.handoff(node, obj, *ev.giver, a);
      const ArmGoal gg = world_.handoff_goal(ev, h, node, world_.objects_before(before), now);
      const std::string what = fmt::format("the handoff of {} from {} to {} at {}", s_.objects()[obj].name,
                                           geo_.arm_name(*ev.giver), geo_.arm_name(a), node);
      const auto i = arm_segment(r, steps, *ev.giver, e, now, 1, motion::Action::place, ev.loc, obj, 0, gg, what, run,
                                 interrupted);
      if (!i) return failed();
      // The giver waits at its image, holding the object, while the receiver comes.
      now[*ev.giver].q = h->giver[*i];
      ArmGoal rg;
      rg.goals.push_back(h->receiver[*i]);
      rg.usable.push_back(*i);
      const auto j =
          arm_segment(r, steps, a, e, now, 2, motion::Action::grasp, ev.loc, obj, *i, rg, what, run, interrupted);
      if (!j) return failed();
      now[*ev.giver].q = h->giver_post[*i];
      now[a].q = h->receiver_post[*i];
      now[*ev.giver].first = now[a].first = e;
      now[a].held_grasp = geo_.handoff_grasp(obj);
      continue;
    }
    // Two arms at once where the next action is another arm's, on another
    // object at another location.
    if (opt_.arms_at_once && n + 1 < events.size()) {
      const ArmEvent& nx = events[n + 1];
      if (!nx.giver && nx.arm != a && nx.loc != ev.loc && nx.obj != ev.obj &&
          arm_pair(r, steps, events, n, now, run, interrupted)) {
        ++n;
        continue;
      }
      if (interrupted) return failed();
    }
    const motion::Action action = ev.grasp ? motion::Action::grasp : motion::Action::place;
    const ArmGoal goal = world_.arm_goal(ev, world_.objects_before(before), world_.event_grasps(events, n, now));
    const std::string what = fmt::format("{} of {} at {} by {}", ev.grasp ? "GRASP" : "PLACE",
                                         s_.objects()[ev.obj].name, s_.locations()[ev.loc].name, geo_.arm_name(a));
    const auto i = arm_segment(r, steps, a, e, now, 0, action, ev.loc, ev.obj, 0, goal, what, run, interrupted);
    if (!i) return failed();
    now[a].q = geo_.arm_post_images(a, action, ev.loc, ev.obj).at(*i);
    now[a].first = e + 1;
    now[a].held_grasp = ev.grasp ? geo_.arm_image_grasp(a, ev.loc, ev.obj, *i) : 0;
  }
  return r;
}

}  // namespace ltlmp::planner::detail
