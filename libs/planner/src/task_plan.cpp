// task_plan(): one guide search and its plan file (docs/plan-format.md).
#include <ltlmp/planner/task_plan.hpp>

#include <fmt/core.h>
#include <stdexcept>

#include <ltlmp/ltl/parse.hpp>
#include <ltlmp/planner/steps.hpp>
#include <ltlmp/product/dispatch.hpp>
#include <ltlmp/search/best_first.hpp>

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
  if (!parsed) throw std::invalid_argument(fmt::format("formula '{}': {}", text, parsed.error_line()));
  if (std::string err = s.check_formula(*parsed.formula); !err.empty())
    throw std::invalid_argument(fmt::format("formula '{}': {}", text, err));
  auto t = automaton::translate(*parsed.formula, semantics, tier);
  if (!t) throw std::invalid_argument(fmt::format("formula '{}': {}", text, t.error));
  return {std::move(text), *std::move(t.dfa)};
}

namespace {

template <class A>
TaskPlanResult run(const scene::Scenario& s, const automaton::Dfa& dfa, const std::string& formula,
                   const TaskPlanOptions& o) {
  const A abs(s);
  const product::Product<A> prod(abs, dfa, s);
  const auto g = product::find_guide(prod, o.guide);
  TaskPlanResult r;
  r.search = g.stats;
  r.optimal = g.optimal;
  r.cost = g.cost;
  r.abstraction = std::string(abs.name());
  r.guide = readable_guide(s, g.steps);
  if (o.product_size) {
    search::StopCondition stop = search::StopCondition::memory(o.guide.stop.max_memory_bytes);
    stop.cancel = o.guide.stop.cancel;
    r.reachable = search::explore_all(prod, stop);
  }
  PlanFile& pf = r.plan;
  pf.status = search::to_string(g.status, g.stats.stop_reason);
  // An anytime search that was interrupted still has its best guide
  // (status solved, not optimal): the run was stopped all the same, and its
  // plan file says so while keeping the guide (contracts §3).
  const bool interrupted = o.guide.stop.cancel && o.guide.stop.cancel->load() && !g.optimal;
  if (interrupted) pf.status = "stopped";
  pf.formula = formula;
  pf.semantics = std::string(automaton::to_string(o.semantics));
  pf.abstraction = r.abstraction;
  pf.search = std::string(product::to_string(o.guide.strategy));
  if (g) pf.cost = g.initial_cost;
  for (const auto& st : g.steps) pf.steps.push_back(to_plan_step(s, st));
  PlanStats& st = pf.stats;
  st.dfa_states = dfa.num_states();
  st.automaton = dfa.on_the_fly() ? "lazy" : "explicit";
  st.product_nodes = g.stats.stored;
  st.expanded = g.stats.expanded;
  st.generated = g.stats.generated;
  st.bytes_per_node = g.stats.bytes_per_node;
  st.task_time_s = g.stats.time_s;
  st.motion_time_s = 0.0;
  st.iterations = 1;
  st.optimal = g.optimal;
  st.peak_bytes = g.stats.peak_bytes;
  st.symmetry = o.guide.symmetry;
  if (g.status == search::Status::Stopped || interrupted) {
    r.stopped_at = search::describe(interrupted ? search::StopReason::Interrupted : g.stats.stop_reason, o.guide.stop);
    st.stopped_at = r.stopped_at;
  }
  if (r.reachable && r.reachable->stop_reason == search::StopReason::None)
    st.reachable_product_nodes = r.reachable->stored;
  return r;
}

}  // namespace

TaskPlanResult task_plan(const scene::Scenario& s, const automaton::Dfa& dfa, const std::string& formula,
                         const TaskPlanOptions& o) {
  return product::with_abstraction(o.abstraction, s, dfa, [&]<class A>() { return run<A>(s, dfa, formula, o); });
}

}  // namespace ltlmp::planner
