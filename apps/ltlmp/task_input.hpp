#pragma once
// What `task-plan` and `plan` both read from their arguments: the task (a
// scenario's --task or a --formula), checked against the scenario and
// translated, and the --search strategy. Bad input throws cli::BadInput.
#include <string>

#include <ltlmp/automaton/dfa.hpp>
#include <ltlmp/product/guide.hpp>
#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::cli {

struct TaskInput {
  std::string formula;   // the formula's text as the user or the scenario wrote it
  automaton::Dfa dfa;
};

// Exactly one of `task` and `formula` must be non-empty. `scenario_path`
// only names the file in messages.
TaskInput read_task(const scene::Scenario& s, const std::string& scenario_path, const std::string& task,
                    const std::string& formula, automaton::Semantics semantics);

// dijkstra, astar, wastar, greedy, anytime (the CLI checks membership).
product::Strategy parse_strategy(const std::string& name);

}  // namespace ltlmp::cli
