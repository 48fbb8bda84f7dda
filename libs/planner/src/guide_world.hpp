#pragma once
// A guide's steps in the world's terms, for realising them as motions: the
// world state before a step, the GRASP/PLACE/handoff events of several
// arms, each event's goals and the grasps they may use, and the relevance
// probe for left-out objects in a failed segment's way. None of it depends
// on the abstraction once the guide's steps are abstraction::Steps, so it
// is compiled once here, not once per abstraction in synergistic.cpp.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <ltlmp/motion/backend.hpp>
#include <ltlmp/planner/synergistic.hpp>
#include <ltlmp/scene/scenario.hpp>

#include "segment_query.hpp"

namespace ltlmp::planner::detail {

// Several arms (docs/planner.md, "Several arms"): the guide's steps
// executed one at a time in its order; before each GRASP, PLACE or handoff,
// the arm (both, for a handoff: the giver first) moves from where its
// previous controller left it to a pre-image, the other arms standing where
// they are; their links and held objects are obstacles of the query
// (WorldState::others). Where each arm now is:
struct ArmNow {
  motion::Configuration q;
  std::size_t first = 0;       // the first step of its next segment
  std::size_t held_grasp = 0;  // how it holds what it holds
};


// One arm's segment query (cached like one arm's). `objects_only`: the
// goals that remain with the other arms taken away; none of them is a fact
// about the world (the transition into e is removed), while goals the
// other arms block only make this guide fail.
struct ArmGoal {
  std::vector<motion::Configuration> goals;
  std::vector<std::size_t> usable;  // image index of each goal
  bool objects_only_empty = false;
  std::string why;  // when objects_only_empty
  // The grasps the goals may have (empty: any), and whether that alone
  // left none: the guide fails, the world is not to blame.
  std::vector<std::size_t> allowed;
  bool wrong_grasp = false;
};

// A GRASP, PLACE or handoff at step e (a handoff: `arm` the receiver).
struct ArmEvent {
  std::size_t e = 0, arm = 0;
  std::optional<std::size_t> giver;  // a handoff
  bool grasp = false;
  std::size_t loc = 0, obj = 0;
};

// Two arms at once (a pair of events planned as one motion): a solved
// pair's two paths and images; an unsolved entry means those two go one
// after the other.
struct PairEntry {
  bool solved = false;
  std::vector<motion::Configuration> path_a, path_b;
  std::size_t image_a = 0, image_b = 0;
};

class GuideWorld {
 public:
  GuideWorld(const scene::Scenario& scenario, const Geometry& geometry) : s_(scenario), geo_(geometry) {}

  // The step of the first PLACE of `obj` after step `after`, if the guide has one.
  static std::optional<std::size_t> next_place(const std::vector<product::GuideStep>& steps, std::size_t after,
                                               std::size_t obj);
  // The grasps arm k's PLACE of `obj` at `loc` has pre-images of (sorted, distinct).
  [[nodiscard]] std::vector<std::size_t> place_grasps(std::size_t k, std::size_t loc, std::size_t obj) const;
  static bool grasp_allowed(const std::vector<std::size_t>& allowed, std::size_t g);
  // One arm: the goals of a GRASP/PLACE in `state` (pre-images whose
  // controller is blocked there are none); usable[k] is goal k's image.
  [[nodiscard]] std::pair<std::vector<motion::Configuration>, std::vector<std::size_t>> goals_in(
      motion::Action action, std::size_t loc, std::size_t obj, const motion::WorldState& state,
      const std::vector<std::size_t>& allowed) const;
  // The resting objects before a step.
  [[nodiscard]] motion::WorldState objects_before(const abstraction::Step& before) const;
  // The world before step e for arm k: resting objects, its held object,
  // the other arms where `now` has them with what they hold.
  [[nodiscard]] motion::WorldState arm_state(const abstraction::Step& before, std::size_t k,
                                             const std::vector<ArmNow>& now) const;
  // Several arms: the guide's GRASPs, PLACEs and handoffs, in order.
  [[nodiscard]] std::vector<ArmEvent> arm_events(const std::vector<product::GuideStep>& steps) const;
  // The goals of event ev's GRASP/PLACE in the objects' world (no other arms).
  [[nodiscard]] ArmGoal arm_goal(const ArmEvent& ev, const motion::WorldState& objects,
                                 std::vector<std::size_t> allowed) const;
  // The giver's goals of handoff event ev at `node` (`h` its images, null
  // when the geometry has none there), in the objects' world.
  [[nodiscard]] ArmGoal handoff_goal(const ArmEvent& ev, const motion::HandoffImages* h, const std::string& node,
                                     const motion::WorldState& objects, const std::vector<ArmNow>& now) const;
  // The grasps event n's goals may have: a PLACE's, the one the arm holds
  // with; a GRASP's, those the object's next event can continue with (its
  // next PLACE's images by this arm, a handoff's grasp); empty: any.
  [[nodiscard]] std::vector<std::size_t> event_grasps(const std::vector<ArmEvent>& events, std::size_t n,
                                                      const std::vector<ArmNow>& now) const;
  // A motion of the plan file: steps first..last, by `arm` (empty: the only
  // one), holding `holding` (an object's index), with its path and grasp.
  [[nodiscard]] PlanMotion plan_motion(std::size_t first, std::size_t last, const std::string& arm,
                                       std::optional<std::size_t> holding, std::vector<motion::Configuration> path,
                                       std::optional<PlanGrasp> grasp) const;
  // The key of events ea and eb planned as one motion: the arms, the first
  // one's start, both events, the world before each (`state` before ea, the
  // second arm where it stands; `objects_b` before eb) and the grasps each
  // may use.
  [[nodiscard]] static std::vector<double> pair_key(const ArmEvent& ea, const ArmEvent& eb,
                                                    const motion::Configuration& start_a,
                                                    const motion::WorldState& state, const ArmGoal& ga,
                                                    const ArmGoal& gb, const motion::WorldState& objects_b);
  // Relevance: the left-out objects (`candidates`) in the way of a failed
  // one-arm segment. It is planned once more with them taken away (a query
  // of its own, its exploration not kept); those the motion found touches,
  // or whose absence alone freed the approach or lift line of the pre-image
  // it reached, are the answer. None when no such motion is found in the
  // query time.
  [[nodiscard]] std::vector<std::size_t> blockers(const std::vector<std::size_t>& candidates,
                                                  const motion::Configuration& start, motion::Action action,
                                                  std::size_t loc, std::size_t obj, const motion::WorldState& state,
                                                  const std::vector<std::size_t>& allowed,
                                                  const motion::SegmentLabel& segment, RunContext& run) const;

 private:
  const scene::Scenario& s_;
  const Geometry& geo_;
};

}  // namespace ltlmp::planner::detail
