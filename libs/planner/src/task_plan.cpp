// task_plan(): one guide search and its plan file (docs/plan-format.md).
#include <ltlmp/planner/task_plan.hpp>
#include <ltlmp/planner/schedule.hpp>

#include <fmt/core.h>
#include <stdexcept>

#include <ltlmp/ltl/formula.hpp>
#include <ltlmp/ltl/parse.hpp>
#include <ltlmp/planner/steps.hpp>
#include <ltlmp/product/dispatch.hpp>
#include <ltlmp/product/makespan.hpp>
#include <ltlmp/search/best_first.hpp>

namespace ltlmp::planner {

namespace {

// The reduction run() searches on, if any: relevance on, and neither |P|
// nor a caller's heuristic wants the whole scene.
std::optional<scene::Reduction> reduction(const scene::Scenario& s, const automaton::Dfa& dfa,
                                          const TaskPlanOptions& o) {
  if (!o.relevance || o.product_size || o.guide.heuristic) return std::nullopt;
  return scene::reduce_irrelevant(s, dfa.aps());
}

// Bits the makespan search keeps after the DFA state (makespan.hpp).
unsigned round_bits(const scene::Scenario& sc, const TaskPlanOptions& o) {
  return o.guide.cost == product::Cost::Makespan
             ? product::makespan_round_bits(static_cast<unsigned>(sc.num_arms()))
             : 0;
}

// One guide search on `sc` (the scene, or its reduction `red` of `s`), the
// plan file in `s`'s terms.
template <class A>
TaskPlanResult run(const scene::Scenario& sc, const scene::Scenario& s, const scene::Reduction* red,
                   const automaton::Dfa& dfa, const std::string& formula, const TaskPlanOptions& o) {
  const A abs(sc);
  const product::Product<A> prod(abs, dfa, sc, product::kMaxStateBits, round_bits(sc, o));
  auto g = product::find_guide(prod, o.guide);
  if (red)
    for (auto& st : g.steps) st.step = lift(*red, s, st.step);
  TaskPlanResult r;
  r.search = g.stats;
  r.optimal = g.optimal;
  r.cost = g.cost;
  r.abstraction = std::string(abs.name());
  // Several arms: the schedule with the arms at once (stats.makespan, the
  // steps' start and end, the times in the readable guide).
  std::optional<product::Schedule> sch;
  if (g && !g.steps.empty() && !g.steps[0].step.arms.empty()) {
    const auto masks = s.letter_masks(dfa.aps());
    const auto L = s.num_locations();
    sch = schedule(g.steps, [&](const abstraction::Step& x) {
      std::uint64_t l = 0;
      for (std::size_t i = 0; i < x.objects.size(); ++i)
        if (x.objects[i] < L) l |= masks[i * L + x.objects[i]];
      return l;
    });
  }
  r.guide = readable_guide(s, g.steps, sch ? &*sch : nullptr);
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
  if (sch)
    for (std::size_t i = 0; i < pf.steps.size(); ++i) {
      pf.steps[i].start = sch->start[i];
      pf.steps[i].end = sch->end[i];
    }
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
  if (red) st.left_out_objects = red->dropped.size();
  if (g.status == search::Status::Stopped || interrupted) {
    r.stopped_at = search::describe(interrupted ? search::StopReason::Interrupted : g.stats.stop_reason, o.guide.stop);
    st.stopped_at = r.stopped_at;
  }
  if (r.reachable && r.reachable->stop_reason == search::StopReason::None)
    st.reachable_product_nodes = r.reachable->stored;
  if (o.guide.cost == product::Cost::Makespan) st.minimised = "makespan";
  if (sch) st.makespan = sch->makespan;
  // One arm: the makespan is the explicit steps' cost (the naive
  // abstraction's own moves are coarser: its cost counts them).
  else if (g && o.guide.cost == product::Cost::Makespan) st.makespan = g.initial_cost;
  return r;
}

// Whether `f` is infeasible on the plain product: true, false, or none when
// the search stopped first.
std::optional<bool> infeasible(const scene::Scenario& s, const ltl::Formula& f, const TaskPlanOptions& o) {
  auto t = automaton::translate(f, o.semantics, automaton::Tier::Auto);
  if (!t) return std::nullopt;
  product::GuideOptions go = o.guide;
  go.strategy = product::Strategy::AStar;
  go.cost = product::Cost::Sum;   // feasibility does not depend on the cost
  go.heuristic = nullptr;
  go.progress = nullptr;
  // Feasibility is the same on the reduction (its optimum is the scene's).
  const auto red = reduction(s, *t.dfa, o);
  const scene::Scenario& sc = red ? red->scenario : s;
  return product::with_abstraction(o.abstraction, sc, *t.dfa, [&]<class A>() -> std::optional<bool> {
    const A abs(sc);
    const product::Product<A> prod(abs, *t.dfa, sc);
    const auto g = product::find_guide(prod, go);
    if (g.status == search::Status::Stopped) return std::nullopt;
    return g.status == search::Status::Infeasible;
  });
}

}  // namespace

PlanExplanation minimise_conjuncts(const std::string& formula, const std::string& abstraction,
                                   const std::function<std::optional<bool>(const ltl::Formula&)>& is_infeasible) {
  PlanExplanation e;
  auto parsed = ltl::parse(formula);
  if (!parsed) throw std::invalid_argument("formula: " + parsed.error_report());
  std::vector<ltl::Formula> parts;
  if (parsed.formula->op() == ltl::Op::And)
    parts.assign(parsed.formula->operands().begin(), parsed.formula->operands().end());
  else
    parts.push_back(*parsed.formula);
  // Drop each conjunct in turn while the rest stays infeasible.
  for (std::size_t i = 0; i < parts.size() && parts.size() > 1;) {
    std::vector<ltl::Formula> rest = parts;
    rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i));
    const auto r = is_infeasible(rest.size() == 1 ? rest.front() : ltl::and_(rest));
    if (!r) e.minimal = false;
    if (r && *r) parts = std::move(rest);
    else ++i;
  }
  for (const auto& f : parts) e.conjuncts.push_back(f.to_string());
  std::string joined;
  for (const auto& c : e.conjuncts) joined += (joined.empty() ? "" : " & ") + c;
  e.text = e.conjuncts.size() == 1
               ? fmt::format("{} cannot be achieved in the {} abstraction", joined, abstraction)
               : fmt::format("these {} conjuncts cannot all be achieved in the {} abstraction: {}", e.conjuncts.size(),
                             abstraction, joined);
  if (!e.minimal) e.text += " (a search ran out of budget: the set may not be minimal)";
  return e;
}

PlanExplanation explain_infeasible(const scene::Scenario& s, const std::string& formula, const TaskPlanOptions& o) {
  const std::string abstraction = o.abstraction.empty() ? std::string(product::default_abstraction(s)) : o.abstraction;
  return minimise_conjuncts(formula, abstraction, [&](const ltl::Formula& f) { return infeasible(s, f, o); });
}

TaskPlanResult task_plan(const scene::Scenario& s, const automaton::Dfa& dfa, const std::string& formula,
                         const TaskPlanOptions& o) {
  const auto red = reduction(s, dfa, o);
  const scene::Scenario& sc = red ? red->scenario : s;
  TaskPlanResult r;
  try {
    r = product::with_abstraction(
        o.abstraction, sc, dfa, [&]<class A>() { return run<A>(sc, s, red ? &*red : nullptr, dfa, formula, o); },
        round_bits(sc, o));
  } catch (const std::length_error& e) {
    if (!red) throw;
    throw std::length_error(fmt::format("{} (after leaving out {} objects the task cannot need moved)", e.what(),
                                        red->dropped.size()));
  }
  if (r.plan.status == "infeasible" && o.explain) r.plan.explanation = explain_infeasible(s, formula, o);
  return r;
}

}  // namespace ltlmp::planner
