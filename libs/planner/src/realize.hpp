#pragma once
// Realising a guide as motions, apart from the guide loop's templates
// (synergistic.cpp). Once a guide's steps are abstraction::Steps, turning
// its segments into motion-planning queries depends on no abstraction: one
// arm's segments (realize_one_arm.cpp) and several arms' events
// (realize_arms.cpp) are compiled once here. What an answer does to the
// product comes back as edits in the guide's step terms; the loop alone
// knows how its product edges cover steps, maps each edit onto them and
// applies the edits, in order, as soon as the realisation returns (the
// product is not searched meanwhile, so this is what editing it on the
// spot did).
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <ltlmp/motion/backend.hpp>
#include <ltlmp/planner/synergistic.hpp>
#include <ltlmp/product/guide.hpp>
#include <ltlmp/scene/scenario.hpp>

#include "dead_facts.hpp"
#include "guide_world.hpp"
#include "segment_query.hpp"

namespace ltlmp::planner::detail {

// An edit of the product edges that make guide steps first..last; with
// `arm` (several arms), only those among them that are the arm's own steps,
// and always the edge into `last` (a handoff's is the receiver's step).
struct ProductEdit {
  enum class Kind {
    solved,  // weights to zero: the segment has its motion
    raise,   // weights raised by `amount` (the time the failure cost, scaled)
    dead,    // the edge into `last` removed: no goal in this world state, from any start
  };
  Kind kind = Kind::solved;
  std::size_t first = 0, last = 0;
  std::optional<std::size_t> arm;
  double amount = 0;
};

enum class Outcome {
  solved,  // every segment has its motion
  failed,  // a segment failed (or the run was interrupted): the next guide
  readd,   // left-out objects were in a failed segment's way: search again with them
};

struct Realization {
  Outcome outcome = Outcome::solved;
  std::vector<PlanMotion> motions;  // solved: the plan's motions, in step order
  std::vector<ProductEdit> edits;   // in the order the segments were answered
  std::vector<std::size_t> readd;   // readd: the left-out objects in the way (whole-scene indices)
  std::string failure;              // failed: the segment and why, for the progress lines
};

// What realisations share across the loop's iterations: the segment cache,
// the cache of two arms at once, and the facts behind removed transitions.
class Realizer {
 public:
  Realizer(const scene::Scenario& scenario, const Geometry& geometry, const SynergisticOptions& options)
      : s_(scenario), geo_(geometry), opt_(options), world_(scenario, geometry) {}

  // One arm: each segment (split_segments) from where the previous one left
  // the arm to a pre-image of its GRASP/PLACE. `left_out`: relevance's
  // left-out objects (null without a reduction), probed once per failed
  // segment for blockers.
  Realization one_arm(const std::vector<product::GuideStep>& steps, const std::vector<std::size_t>* left_out,
                      RunContext& run);
  // Several arms: the guide's GRASP/PLACE/handoff events in its order
  // (guide_world.hpp), two consecutive events of different arms as one
  // motion where opt.arms_at_once allows.
  Realization arms(const std::vector<product::GuideStep>& steps, RunContext& run);

  // Why each removed transition was removed (the infeasibility explanation).
  [[nodiscard]] const std::vector<DeadFact>& facts() const { return facts_; }

 private:
  // A failed segment's edit: dead (its fact kept) when no goal exists in
  // this world state from any start, else its weights raised by the time
  // spent on it.
  void charge(Realization& r, const SegmentResult& a, ProductEdit edit, const std::string& what,
              const motion::WorldState& state);
  std::optional<std::size_t> arm_segment(Realization& r, const std::vector<product::GuideStep>& steps,
                                         std::size_t k, std::size_t e, std::vector<ArmNow>& now, int role,
                                         motion::Action action, std::size_t loc, std::size_t obj, std::size_t image,
                                         const ArmGoal& goal, const std::string& what, RunContext& run,
                                         bool& interrupted);
  bool arm_pair(Realization& r, const std::vector<product::GuideStep>& steps, const std::vector<ArmEvent>& events,
                std::size_t n, std::vector<ArmNow>& now, RunContext& run, bool& interrupted);

  const scene::Scenario& s_;
  const Geometry& geo_;
  const SynergisticOptions& opt_;
  GuideWorld world_;
  SegmentCache cache_;                                // one arm's and each arm's segments
  std::map<std::vector<double>, PairEntry> pairs_;    // two arms at once (arm_pair)
  std::vector<DeadFact> facts_;
};

}  // namespace ltlmp::planner::detail
