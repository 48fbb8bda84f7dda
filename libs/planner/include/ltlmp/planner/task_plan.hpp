#pragma once
// Task planning alone (`ltlmp task-plan`, the Python task_plan): the task as
// a DFA, a guide on the abstraction x DFA product, and the plan file of it
// (contracts §5), in one call that the CLI and the bindings share.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <ltlmp/automaton/dfa.hpp>
#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/ltl/formula.hpp>
#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/product/guide.hpp>
#include <ltlmp/scene/scenario.hpp>
#include <ltlmp/search/memory.hpp>

namespace ltlmp::planner {

// The task of a run: the formula's text as the user or the scenario wrote it,
// and its DFA.
struct TaskDfa {
  std::string formula;
  automaton::Dfa dfa;
};

// Exactly one of `task` (a name in the scenario's tasks: map) and `formula`
// must be non-empty. Throws std::invalid_argument with a one-line message
// ("formula 'F(x)': unknown proposition ...", "no task 'nope' in SOURCE
// (tasks: ...)"); `source` names the scenario in messages.
TaskDfa task_dfa(const scene::Scenario& scenario, const std::string& source, const std::string& task,
                 const std::string& formula, automaton::Semantics semantics,
                 automaton::Tier tier = automaton::Tier::Auto);

// `ltlmp task-plan`'s guide search: auto, 60 s, half the physical memory
// (product::GuideOptions{} itself is the search library's: Dijkstra, no
// budget).
inline product::GuideOptions task_plan_guide() {
  product::GuideOptions g;
  g.strategy = product::Strategy::Auto;
  g.stop.time_limit_s = 60.0;
  g.stop.max_memory_bytes = search::default_memory_budget();
  return g;
}

// The defaults are `ltlmp task-plan`'s (tests/planner/front_door_test.cpp).
struct TaskPlanOptions {
  // "manipulation", "naive" or "multi"; empty: the scene's default ("multi"
  // when it declares robot.arms, else "manipulation").
  std::string abstraction;
  automaton::Semantics semantics = automaton::Semantics::CoSafe;  // recorded in the plan file
  // Strategy, weight, budgets (stop: time, memory, stored nodes, cancel),
  // symmetry, progress, a caller's heuristic.
  product::GuideOptions guide = task_plan_guide();
  // Also explore the whole reachable product (the thesis' |P|) within the
  // same memory budget.
  bool product_size = false;
  // Leave out the objects the task cannot need moved (scene/relevance.hpp;
  // exact: the same optimal cost, docs/search.md "Relevance"). Off with
  // product_size (|P| is the whole product's) and with a caller's heuristic
  // (it sees the whole scene's objects).
  bool relevance = true;
  // Status infeasible: add the explanation (explain_infeasible: one more
  // product search per top-level conjunct).
  bool explain = true;
};

struct TaskPlanResult {
  PlanFile plan;                 // status, cost, steps, stats (search figures included)
  search::Stats search;          // the guide search's
  bool optimal = false;          // proven optimal under the initial weights
  double cost = 0;               // under the weights in force (= plan.cost for task-plan)
  std::optional<search::Stats> reachable;  // product_size
  std::vector<std::string> guide;          // readable_guide() of the steps
  std::string abstraction;                 // the abstraction's name
  std::string stopped_at;                  // search::describe() of the budget reached, if stopped
  [[nodiscard]] bool solved() const { return plan.status == "solved"; }
};

// Why `formula` is infeasible on the scenario: its top-level conjuncts,
// minimised greedily — each conjunct is dropped when the rest is still
// infeasible (one exhaustive A* search each, within `options`' budgets).
// Feasibility is monotone in the set of conjuncts (a plan for a set is one
// for every subset), so the result is 1-minimal: dropping any one of its
// conjuncts makes it feasible. A search that runs out of budget keeps its
// conjunct and clears `minimal`. Only `conjuncts`, `minimal` and `text` are
// set.
PlanExplanation explain_infeasible(const scene::Scenario& scenario, const std::string& formula,
                                   const TaskPlanOptions& options);

// The greedy deletion itself, for any product: `infeasible(f)` says whether
// formula f has no guide (true), has one (false), or its search stopped
// (none). The synergistic loop passes one that searches its own product,
// removed transitions and all. `abstraction` names it in the text.
PlanExplanation minimise_conjuncts(const std::string& formula, const std::string& abstraction,
                                   const std::function<std::optional<bool>(const ltl::Formula&)>& infeasible);

// Throws std::invalid_argument for an unknown abstraction or a heuristic the
// strategy cannot use, std::length_error when a product state does not fit
// (product/dispatch.hpp).
TaskPlanResult task_plan(const scene::Scenario& scenario, const automaton::Dfa& dfa, const std::string& formula,
                         const TaskPlanOptions& options = {});

}  // namespace ltlmp::planner
