// One arm's realisation of a guide (realize.hpp): its segments in order,
// each from where the previous GRASP/PLACE left the arm to a pre-image of
// its own, asked of the segment cache in the world state before it.
#include <algorithm>
#include <stdexcept>

#include <fmt/core.h>

#include "realize.hpp"

namespace ltlmp::planner::detail {

void Realizer::charge(Realization& r, const SegmentResult& a, ProductEdit edit, const std::string& what,
                      const motion::WorldState& state) {
  // The amount stays on a dead edit too: the loop raises the weights
  // instead when the edit covers no product edge (a guide's segment always
  // covers one).
  edit.amount = opt_.weight_increase * std::max(a.spent, 1e-3);
  if (a.entry->dead_because) {
    edit.kind = ProductEdit::Kind::dead;
    add_fact(facts_, {what, state.placement, state.held, *a.entry->dead_because});
  } else {
    edit.kind = ProductEdit::Kind::raise;
  }
  r.edits.push_back(edit);
  r.failure = what + ": " + a.why;
}

Realization Realizer::one_arm(const std::vector<product::GuideStep>& steps, const std::vector<std::size_t>* left_out,
                              RunContext& run) {
  Realization r;
  motion::Configuration start = geo_.start();
  std::optional<std::size_t> from;  // location of the previous GRASP/PLACE
  std::size_t held_grasp = 0;       // how the held object is held
  for (const auto& seg : split_segments(steps)) {
    const auto& end = steps[seg.end].step;
    const auto& first = steps[seg.first].step;
    const bool grasp = end.action == abstraction::Action::Grasp;
    const motion::Action action = grasp ? motion::Action::grasp : motion::Action::place;
    const std::size_t loc = end.ee;
    std::size_t obj = 0;
    if (grasp) {
      const auto it = std::find(end.objects.begin(), end.objects.end(), end.ee);
      if (it == end.objects.end()) throw std::logic_error("a guide grasps where nothing is");
      obj = static_cast<std::size_t>(it - end.objects.begin());
    } else {
      obj = *end.holding;
    }
    motion::WorldState state;
    for (auto p : first.objects)
      state.placement.push_back(p < s_.num_locations() ? static_cast<int>(p) : motion::WorldState::nowhere);
    if (first.holding) state.held = *first.holding;
    // Grasps: a PLACE uses the grasp that holds the object; a GRASP one
    // that its object's next PLACE in the guide has images for.
    std::vector<std::size_t> allowed;
    if (grasp) {
      if (const auto next = world_.next_place(steps, seg.end, obj)) allowed = world_.place_grasps(0, *next, obj);
    } else {
      state.held_grasp = held_grasp;
      allowed = {held_grasp};
    }

    SegmentAsk ask;
    ask.key = QueryKey{start, action, loc, obj, state.placement, state.held, 0, 0, 0, {}, state.held_grasp, allowed};
    const motion::SegmentLabel segment{from, loc,
                                      first.holding ? std::optional<std::size_t>(*first.holding) : std::nullopt};
    if (!cache_.entry(ask.key).solved) {  // the goals' controller checks only for a segment to ask
      auto [goals, usable] = world_.goals_in(action, loc, obj, state, allowed);
      // No goal of the grasp this guide needs (while other grasps have
      // some): a property of the guide, not of the world — it only fails.
      ask.wrong_grasp = goals.empty() && !allowed.empty() && !world_.goals_in(action, loc, obj, state, {}).first.empty();
      ask.dead_without_goals = "every pre-image's approach or lift line is blocked";
      ask.collision_is_fact = true;
      ask.query.start = start;
      ask.query.goals = std::move(goals);
      ask.query.state = state;
      ask.query.segment = segment;
      ask.usable = std::move(usable);
    }
    // The product edges of the segment: those making steps first+1 .. end
    // (its MOVE/HOLD edges and the edge into its GRASP/PLACE).
    const ProductEdit edit{ProductEdit::Kind::solved, seg.first + 1, seg.end, std::nullopt, 0};
    const auto answer = cache_.ask(ask, run);
    if (answer.answer == SegmentAnswer::interrupted) {
      r.outcome = Outcome::failed;
      return r;
    }
    if (!answer.ok()) {
      charge(r, answer, edit,
             fmt::format("{} of {} at {}", grasp ? "GRASP" : "PLACE", s_.objects()[obj].name, s_.locations()[loc].name),
             state);
      r.outcome = Outcome::failed;
      // Relevance: is a left-out object what stands in the way? Once
      // per segment: a motion without them that touches some.
      Entry& e = cache_.entry(ask.key);
      if (left_out && !e.looked_for_blockers) {
        e.looked_for_blockers = true;
        r.readd = world_.blockers(*left_out, start, action, loc, obj, state, allowed, segment, run);
        if (!r.readd.empty()) r.outcome = Outcome::readd;
      }
      return r;
    }
    const Entry& e = *answer.entry;
    r.edits.push_back(edit);
    r.motions.push_back(world_.plan_motion(seg.first, seg.last, "", first.holding, e.path,
                                           geo_.arm_grasp_record(0, loc, obj, e.goal_index)));
    start = geo_.post_images(action, loc, obj).at(e.goal_index);
    held_grasp = grasp ? geo_.arm_image_grasp(0, loc, obj, e.goal_index) : 0;
    from = loc;
  }
  return r;
}

}  // namespace ltlmp::planner::detail
