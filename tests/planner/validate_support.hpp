#pragma once
// Shared helpers of the validate tests: plans made by the real task planner
// (product search, written as `task-plan --json` writes them), scenarios
// loaded once, and report queries.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <string>

#include <ltlmp/abstraction/manipulation.hpp>
#include <ltlmp/abstraction/naive.hpp>
#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/ltl/parse.hpp>
#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/planner/validate.hpp>
#include <ltlmp/product/guide.hpp>
#include <ltlmp/scene/load.hpp>

namespace ltlmp::planner::test {

inline std::string data(const std::string& f) { return std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/" + f; }

inline const scene::Scenario& scenario(const std::string& file) {
  static std::map<std::string, scene::Scenario> cache;
  auto it = cache.find(file);
  if (it == cache.end()) {
    auto r = scene::load_scenario_file(data(file));
    INFO(r.error);
    REQUIRE(r);
    it = cache.emplace(file, *r.scenario).first;
  }
  return it->second;
}

// A guide of the task planner (Dijkstra on the product), as a plan file.
template <class A>
PlanFile task_plan(const scene::Scenario& s, const std::string& formula, bool ltlf = false) {
  auto parsed = ltl::parse(formula);
  REQUIRE(parsed);
  auto t = automaton::translate(*parsed.formula, ltlf ? automaton::Semantics::Ltlf : automaton::Semantics::CoSafe);
  INFO(t.error);
  REQUIRE(t);
  A abs(s);
  product::Product<A> prod(abs, *t.dfa, s);
  auto g = product::find_guide(prod, product::Strategy::Dijkstra);
  REQUIRE(g);
  PlanFile p;
  p.formula = formula;
  p.semantics = ltlf ? "ltlf" : "cosafe";
  p.abstraction = std::string(abs.name());
  p.cost = g.initial_cost;
  for (const auto& gs : g.steps) {
    PlanStep st;
    st.action = std::string(abstraction::to_string(gs.step.action));
    st.ee = s.node_name(gs.step.ee);
    if (gs.step.holding) st.holding = s.objects()[*gs.step.holding].name;
    for (std::size_t o = 0; o < s.num_objects(); ++o)
      st.objects.emplace_back(s.objects()[o].name, gs.step.objects[o] == abstraction::kGripper
                                                       ? std::string("gripper")
                                                       : s.node_name(gs.step.objects[o]));
    st.dfa_state = gs.dfa_state;
    p.steps.push_back(std::move(st));
  }
  p.stats.dfa_states = t.dfa->num_states();
  p.stats.iterations = 1;
  return p;
}

inline std::string& object_of(PlanStep& st, const std::string& name) {
  for (auto& [o, l] : st.objects)
    if (o == name) return l;
  FAIL("no object " << name);
  throw;
}

// Cost under the initial weights, for plans cut or edited on purpose.
inline double steps_cost(const PlanFile& p) {
  double c = 0;
  for (std::size_t i = 1; i < p.steps.size(); ++i)
    if (p.steps[i].action == p.steps[i - 1].action && (p.steps[i].action == "MOVE" || p.steps[i].action == "HOLD"))
      c += 1;
  return c;
}

inline std::string joined(const ValidationReport& r) {
  std::string out;
  for (const auto& l : r.lines()) out += l + "\n";
  return out;
}

inline bool mentions(const ValidationReport& r, const std::string& text) {
  const auto lines = r.lines();
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(text) != std::string::npos; });
}

}  // namespace ltlmp::planner::test
