#pragma once
// A guide drawn through the product (Graphviz DOT; issue "See the plan"):
// one node per explicit step (its action, end effector, held object, where
// every object rests, and the DFA state after it), one edge per transition
// labelled with what it does; transitions that change the DFA state are
// drawn bold red with "q a -> b", and the last node of a solved guide (an
// accepting DFA state) is doubly circled. `dot -Tsvg` renders it
// (docs/cli.md, `task-plan --dot`).

#include <string>
#include <vector>

#include <ltlmp/planner/plan_file.hpp>

namespace ltlmp::planner {

std::string guide_dot(const std::vector<PlanStep>& steps, const std::string& formula, bool solved);

}  // namespace ltlmp::planner
