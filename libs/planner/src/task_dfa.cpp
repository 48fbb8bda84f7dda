// task_dfa(): the task of a run, named or given, checked against the scene
// and translated. Its own file: it needs no search, so the fuzz build
// (fuzz/CMakeLists.txt) compiles it without the product's instantiations.
#include <ltlmp/planner/task_plan.hpp>

#include <fmt/core.h>
#include <stdexcept>

#include <ltlmp/ltl/parse.hpp>

namespace ltlmp::planner {

TaskDfa task_dfa(const scene::Scenario& s, const std::string& source, const std::string& task,
                 const std::string& formula, automaton::Semantics semantics, automaton::Tier tier) {
  if (task.empty() == formula.empty())
    throw std::invalid_argument(task.empty() ? "give --task NAME or --formula F" : "give --task or --formula, not both");
  std::string text = formula;
  if (!task.empty()) {
    auto t = s.task(task);
    if (!t) {
      std::string names;
      for (const auto& [n, f] : s.tasks()) names += (names.empty() ? "" : ", ") + n;
      throw std::invalid_argument(
          fmt::format("--task {}: no such task in {} (tasks: {})", task, source, names.empty() ? "none" : names));
    }
    text = *t;
  }
  auto parsed = ltl::parse(text);
  if (!parsed) throw std::invalid_argument("formula: " + parsed.error_report());
  if (std::string err = s.check_formula(*parsed.formula); !err.empty())
    throw std::invalid_argument(fmt::format("formula '{}': {}", text, err));
  auto t = automaton::translate(*parsed.formula, semantics, tier);
  if (!t) throw std::invalid_argument(fmt::format("formula '{}': {}", text, t.error));
  return {std::move(text), *std::move(t.dfa)};
}

}  // namespace ltlmp::planner
