#pragma once
// The facts behind an infeasible plan (docs/planner.md, "Dead transitions"):
// each transition the geometry rules out is a fact of one world state
// ("PLACE of snack at T is impossible while bottle rests at F, ...").
// A search that removes one such transition finds the next arrangement of
// the other objects and meets the same fact again, so an infeasible scene
// can collect one fact per arrangement: these are folded here into one fact
// per action and cause, naming the objects that rest where they rest in
// every folded state and saying that the others do not matter. The objects
// that the folded facts need elsewhere and that cannot be moved (no GRASP
// of them has a pre-image where they rest) are the root cause, and the
// explanation leads with them.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::planner::detail {

struct DeadFact {
  std::string action;                     // "PLACE of snack at T", "the handoff of ..."
  std::vector<int> placement;             // the world state: a location per object, -1 while held
  std::optional<std::size_t> held;
  std::string because;                    // why every pre-image fails
  friend bool operator==(const DeadFact&, const DeadFact&) = default;
};

struct FoldedFacts {
  std::vector<std::string> facts;         // one per action and cause
  std::vector<std::string> causes;        // root causes: objects that cannot be moved from where facts need them gone
};

// `unreachable`: the (location, object) pairs without a pre-image of any
// arm (stats.unreachable).
FoldedFacts fold_facts(const std::vector<DeadFact>& facts, const scene::Scenario& s,
                       const std::vector<std::pair<std::size_t, std::size_t>>& unreachable);

// A removed transition's fact, once (a dead entry met again after the
// search was rebuilt is removed again).
void add_fact(std::vector<DeadFact>& facts, DeadFact fact);

// The explanation of an infeasible run: `e`, with the conjuncts that alone
// have no guide (minimise_conjuncts), gets the folded facts, their root
// causes and its text, led by what cannot be moved ("blocker cannot be
// grasped at F1, so no guide remains once the 12 transitions ...").
void explain_infeasible(PlanExplanation& e, const std::vector<DeadFact>& facts, const scene::Scenario& s,
                        const std::vector<std::pair<std::size_t, std::size_t>>& unreachable,
                        const std::string& abstraction, const std::string& formula);

}  // namespace ltlmp::planner::detail
