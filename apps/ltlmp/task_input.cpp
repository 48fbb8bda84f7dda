#include "task_input.hpp"

#include <fmt/core.h>

#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/ltl/parse.hpp>

#include "command.hpp"

namespace ltlmp::cli {

TaskInput read_task(const scene::Scenario& s, const std::string& scenario_path, const std::string& task,
                    const std::string& formula, automaton::Semantics semantics) {
  if (task.empty() == formula.empty())
    throw BadInput(task.empty() ? "give --task NAME or --formula F" : "give --task or --formula, not both");
  std::string text = formula;
  if (!task.empty()) {
    auto t = s.task(task);
    if (!t) {
      std::string names;
      for (const auto& [n, f] : s.tasks()) names += (names.empty() ? "" : ", ") + n;
      throw BadInput(fmt::format("--task {}: no such task in {} (tasks: {})", task, scenario_path,
                                 names.empty() ? "none" : names));
    }
    text = *t;
  }
  auto parsed = ltl::parse(text);
  if (!parsed) throw BadInput(fmt::format("formula '{}': {}", text, parsed.error_line()));
  if (std::string err = s.check_formula(*parsed.formula); !err.empty())
    throw BadInput(fmt::format("formula '{}': {}", text, err));
  auto t = automaton::translate(*parsed.formula, semantics);
  if (!t) throw BadInput(fmt::format("formula '{}': {}", text, t.error));
  return {std::move(text), *std::move(t.dfa)};
}

product::Strategy parse_strategy(const std::string& name) {
  if (name == "astar") return product::Strategy::AStar;
  if (name == "wastar") return product::Strategy::WeightedAStar;
  if (name == "greedy") return product::Strategy::Greedy;
  if (name == "anytime") return product::Strategy::Anytime;
  return product::Strategy::Dijkstra;
}

}  // namespace ltlmp::cli
