// LTL -> minimal DFA: every state of the symbolic progression
// (progression.hpp: states are BDDs over the formula's obligations, edges
// the paths through the proposition levels, no letter enumerated), then
// partition-refinement minimisation (minimize.cpp).
//
// Co-safe semantics: a state is accepting when all its infinite paths reach
// `true` (a least fixpoint), and accepting states are made absorbing. LTLf:
// a state accepts when the word may end there.
#include <ltlmp/automaton/translate.hpp>

#include <algorithm>
#include <deque>
#include <memory>

#include <ltlmp/ltl/parse.hpp>

#include "progression.hpp"
#include "raw.hpp"

namespace ltlmp::automaton {
namespace {

// Co-safe: states all of whose infinite paths reach `true` (least fixpoint
// of "every successor is good"), made absorbing.
void mark_good(detail::Progression& prog, detail::RawDfa& raw) {
  const std::size_t n = raw.edges.size();
  std::vector<std::vector<State>> preds(n);
  std::vector<std::uint32_t> pending(n, 0);
  for (State s = 0; s < n; ++s) {
    std::vector<State> succ;
    for (const Edge& e : raw.edges[s]) succ.push_back(e.target);
    std::sort(succ.begin(), succ.end());
    succ.erase(std::unique(succ.begin(), succ.end()), succ.end());
    pending[s] = static_cast<std::uint32_t>(succ.size());
    for (State t : succ) preds[t].push_back(s);
  }
  std::deque<State> queue;
  for (State s = 0; s < n; ++s)
    if (prog.is_true(s)) queue.push_back(s);
  while (!queue.empty()) {
    const State t = queue.front();
    queue.pop_front();
    if (raw.accepting[t]) continue;
    raw.accepting[t] = 1;
    raw.edges[t] = {Edge{Cube{}, t}};
    for (State p : preds[t])
      if (--pending[p] == 0) queue.push_back(p);
  }
}

// Every state of the progression, breadth-first, as a raw DFA; at most
// `max_states` states and `max_edges` edges (std::nullopt beyond: the
// explicit tier would be too big).
std::optional<detail::RawDfa> explore(detail::Progression& prog, std::size_t max_states, std::size_t max_edges) {
  detail::RawDfa raw;
  raw.aps = prog.aps();
  for (State s = 0; s < prog.num_states(); ++s) {
    raw.edges.push_back(prog.edges(s));
    if (prog.num_states() > max_states || prog.num_expanded_edges() > max_edges) return std::nullopt;
  }
  raw.initial = 0;
  raw.accepting.assign(prog.num_states(), 0);
  if (prog.semantics() == Semantics::Ltlf) {
    for (State s = 0; s < prog.num_states(); ++s) raw.accepting[s] = prog.accepting(s) ? 1 : 0;
  } else {
    mark_good(prog, raw);
  }
  return raw;
}

// A rough count of progression states (saturating): a conjunction can be
// in any combination of its operands' states, a disjunction in those of
// either, a temporal operator adds its own "not yet" state. For the
// automatic tier, so that a task like F a1 & ... & F a24 (2^24 states, and
// 2^24 edges out of the initial one) is not attempted explicitly at all.
double estimate_states(ltl::Formula f) {
  switch (f.op()) {
    case ltl::Op::True: case ltl::Op::False: case ltl::Op::Ap: case ltl::Op::Not: return 1;
    case ltl::Op::And: {
      double e = 1;
      for (ltl::Formula g : f.operands()) e = std::min(1e30, e * estimate_states(g));
      return e;
    }
    case ltl::Op::Or: {
      double e = 0;
      for (ltl::Formula g : f.operands()) e = std::min(1e30, e + estimate_states(g));
      return e;
    }
    default: {
      double e = 1;
      for (ltl::Formula g : f.operands()) e = std::min(1e30, e * estimate_states(g));
      return e + 1;
    }
  }
}

// 1073741824 -> "1 GiB", 536870912 -> "512 MiB", else bytes.
std::string bytes_text(std::size_t b) {
  if (b >= (std::size_t{1} << 30) && b % (std::size_t{1} << 30) == 0) return std::to_string(b >> 30) + " GiB";
  if (b >= (std::size_t{1} << 20) && b % (std::size_t{1} << 20) == 0) return std::to_string(b >> 20) + " MiB";
  return std::to_string(b) + " bytes";
}

std::optional<std::string> refuse(ltl::Formula f, Semantics semantics) {
  if (semantics == Semantics::CoSafe) {
    if (auto bad = ltl::non_cosafe_subformula(f))
      return "formula is not syntactically co-safe: its negation normal form contains '" + bad->to_string() +
             "' (G, R and W need --semantics ltlf, or rewrite the task with F, U, M and X)";
  }
  if (f.aps().size() > kMaxAps)
    return "formula has " + std::to_string(f.aps().size()) + " propositions; at most " + std::to_string(kMaxAps) +
           " are supported";
  return std::nullopt;
}

}  // namespace

std::string_view to_string(Tier t) noexcept {
  switch (t) {
    case Tier::Explicit: return "explicit";
    case Tier::Lazy: return "lazy";
    case Tier::Auto: return "auto";
  }
  return "?";
}

std::optional<Tier> parse_tier(std::string_view name) noexcept {
  if (name == "explicit") return Tier::Explicit;
  if (name == "lazy") return Tier::Lazy;
  if (name == "auto") return Tier::Auto;
  return std::nullopt;
}

TranslateResult translate(ltl::Formula f, Semantics semantics, Tier tier, const TranslateBudget& budget) {
  TranslateResult r;
  if (auto why = refuse(f, semantics)) {
    r.error = *why;
    return r;
  }
  if (tier == Tier::Explicit) {
    try {
      detail::Progression prog(f, semantics);
      prog.set_budget(budget.max_states, budget.max_memory);
      r.dfa = detail::minimize_raw(*explore(prog, ~std::size_t{0}, ~std::size_t{0}));
    } catch (const detail::TooLarge& e) {
      const bool states = e.what == detail::TooLarge::What::States;
      r.budget = states ? "states" : "memory";
      r.error = states ? "the explicit automaton passed its budget of " + std::to_string(budget.max_states) +
                             " states before minimisation"
                       : "the explicit automaton passed its memory budget of " + bytes_text(budget.max_memory);
      r.error += "; the automatic tier builds an automaton this large on the fly";
    }
    return r;
  }
  if (tier == Tier::Auto && estimate_states(ltl::nnf(f)) <= static_cast<double>(kAutoMaxStates)) {
    try {
      detail::Progression prog(f, semantics);
      prog.limit_diagram(kAutoMaxDiagram);
      if (auto raw = explore(prog, kAutoMaxRawStates, kAutoMaxEdges)) {
        r.dfa = detail::minimize_raw(*raw);
        return r;
      }
    } catch (const detail::TooLarge&) {
      // Too big for the explicit tier: on the fly below.
    }
  }
  r.dfa = make_on_the_fly(std::make_shared<detail::Progression>(f, semantics));
  return r;
}

TranslateResult translate(ltl::Formula f, Semantics semantics) { return translate(f, semantics, Tier::Explicit); }

TranslateResult translate(std::string_view formula, Semantics semantics, Tier tier, const TranslateBudget& budget) {
  ltl::ParseResult p = ltl::parse(formula);
  if (!p) {
    TranslateResult r;
    r.error = p.error_report();
    return r;
  }
  return translate(*p.formula, semantics, tier, budget);
}

TranslateResult translate(std::string_view formula, Semantics semantics) {
  return translate(formula, semantics, Tier::Explicit);
}

}  // namespace ltlmp::automaton
