#pragma once
// Guide steps by name: the PlanStep of a product::GuideStep (contracts §5) and
// one readable line per action ("move to A1", "grasp can at A1", ...), as
// `ltlmp task-plan` and `ltlmp plan` print them.

#include <optional>
#include <string>
#include <vector>

#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/product/guide.hpp>
#include <ltlmp/product/schedule.hpp>
#include <ltlmp/scene/relevance.hpp>
#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::planner {

// "gripper" for abstraction::kGripper, else the scenario's node name.
std::string node_name(const scene::Scenario& s, std::uint32_t node);

PlanStep to_plan_step(const scene::Scenario& s, const product::GuideStep& g);

// One line per action; runs of MOVE/HOLD become one "move to"/"carry ... to"
// line (with "(via ...)"), a DFA state change is appended as "[task state a -> b]".
// With several arms and `times` (the guide's schedule), each line starts with
// when it happens with the arms at once: "[2-4] left: carry cup to H".
std::vector<std::string> readable_guide(const scene::Scenario& s, const std::vector<product::GuideStep>& steps,
                                        const product::Schedule* times = nullptr);

// A step of the reduced scene `r` as a step of the scene it came from: the
// left-out objects where they start, nodes and objects renumbered.
abstraction::Step lift(const scene::Reduction& r, const scene::Scenario& original, const abstraction::Step& step);

// The inverse: a step of the original scene as one of `r`'s; nullopt when it
// is none (a left-out object away from where it starts, or the end effector
// on a spot the reduction removed).
std::optional<abstraction::Step> lower(const scene::Reduction& r, const scene::Scenario& original,
                                       const abstraction::Step& step);

}  // namespace ltlmp::planner
