// Where the objects are at each step, and how far the task is: each top-level
// conjunct of the formula run on its own DFA over the plan's word (the
// initial letter, then one letter whenever the labelling over the formula's
// propositions changes: contracts §2), so the panel can tick off "the snack
// reached customer 2" while the rest of the task is still open.
#include <fmt/core.h>

#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/ltl/parse.hpp>

#include "parts.hpp"

namespace ltlmp::viewer::detail {

std::vector<std::vector<int>> step_placements(const scene::Scenario& s, const planner::PlanFile& plan) {
  std::vector<std::vector<int>> out;
  out.reserve(plan.steps.size());
  for (const auto& st : plan.steps) {
    std::vector<int> row(s.num_objects(), -1);
    for (const auto& [object, at] : st.objects)
      if (at != "gripper") row[*s.object_index(object)] = static_cast<int>(*s.node_index(at));
    out.push_back(std::move(row));
  }
  return out;
}

namespace {

automaton::Semantics semantics_of(const planner::PlanFile& plan) {
  return plan.semantics == "ltlf" ? automaton::Semantics::Ltlf : automaton::Semantics::CoSafe;
}

}  // namespace

Progress task_progress(const scene::Scenario& s, const planner::PlanFile& plan,
                       const std::vector<std::vector<int>>& placements) {
  Progress p;
  if (plan.formula.empty()) return p;
  const auto parsed = ltl::parse(plan.formula);
  if (!parsed.ok()) throw PlanMismatch(fmt::format("plan: formula {}: {}", ltl::excerpt(plan.formula), parsed.error_line()));
  const ltl::Formula f = *parsed.formula;
  if (auto e = s.check_formula(f); !e.empty()) throw PlanMismatch(fmt::format("plan: formula: {}", e));

  std::vector<std::string> aps;
  for (const auto& a : f.aps()) aps.push_back(a.ap_name());
  const auto masks = s.letter_masks(aps);
  const std::size_t nloc = s.num_locations();
  std::vector<automaton::Letter> letters;
  for (const auto& row : placements) {
    automaton::Letter l = 0;
    for (std::size_t o = 0; o < row.size(); ++o)
      if (row[o] >= 0) l |= masks[o * nloc + static_cast<std::size_t>(row[o])];
    letters.push_back(l);
  }

  std::vector<ltl::Formula> parts;
  if (f.op() == ltl::Op::And)
    parts.assign(f.operands().begin(), f.operands().end());
  else
    parts.push_back(f);
  const auto sem = semantics_of(plan);

  // One DFA per conjunct plus one for the whole formula (the last), each with
  // its propositions mapped onto the formula's letter bits.
  struct Runner {
    automaton::Dfa dfa;
    std::vector<unsigned> bit;  // dfa ap i -> bit in the formula's letter
    automaton::State state = 0;
  };
  std::vector<Runner> runners;
  auto add = [&](ltl::Formula g) {
    auto t = automaton::translate(g, sem, automaton::Tier::Auto);
    if (!t) throw PlanMismatch(fmt::format("plan: formula '{}': {}", plan.formula, t.error));
    Runner r{std::move(*t.dfa), {}, 0};
    for (const auto& name : r.dfa.aps())
      for (unsigned i = 0; i < aps.size(); ++i)
        if (aps[i] == name) r.bit.push_back(i);
    r.state = r.dfa.initial();
    runners.push_back(std::move(r));
  };
  for (const auto& g : parts) {
    p.conjuncts.push_back(g.to_string());
    add(g);
  }
  add(f);

  for (std::size_t i = 0; i < letters.size(); ++i) {
    const bool reads = i == 0 || letters[i] != letters[i - 1];
    std::vector<std::string> row;
    for (std::size_t r = 0; r < runners.size(); ++r) {
      Runner& run = runners[r];
      if (reads) {
        automaton::Letter l = 0;
        for (unsigned b = 0; b < run.bit.size(); ++b)
          if (letters[i] >> run.bit[b] & 1) l |= automaton::Letter{1} << b;
        run.state = run.dfa.step(run.state, l);
      }
      const bool acc = run.dfa.accepting(run.state);
      if (r + 1 == runners.size())
        p.accepting.push_back(acc);
      else
        row.push_back(acc ? "done" : run.dfa.is_sink(run.state) ? "failed" : "open");
    }
    p.status.push_back(std::move(row));
  }
  return p;
}

}  // namespace ltlmp::viewer::detail
