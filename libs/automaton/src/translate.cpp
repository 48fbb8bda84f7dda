// LTL -> minimal DFA by symbolic progression.
//
// A state is a positive boolean function over *obligations* (sub-formulas
// that must hold from the current position on), kept as a BDD. Reading a
// letter unfolds every obligation one step (F a = a | X F a, a U b =
// b | (a & X(a U b)), ...): composing the state with the unfoldings gives a
// BDD over the propositions (ordered first) and the next position's
// obligations. Each path through the proposition levels is an edge (a
// cube), and the sub-diagram where it leaves those levels is the successor
// state, canonical because BDDs are. Letters are never enumerated.
//
// Co-safe semantics: a prefix is good when every continuation reaches the
// state `true`; a state is accepting when all its infinite paths do (a least
// fixpoint), and accepting states are made absorbing.
// LTLf semantics: obligations remember whether they came from a weak next
// (G, R, W, X: satisfied when the word ends) or a strong one (F, U, M, X[!]);
// a state accepts when the word may end there.
#include <ltlmp/automaton/translate.hpp>

#include <deque>
#include <unordered_map>

#include <ltlmp/ltl/parse.hpp>

#include "dd.hpp"
#include "raw.hpp"

namespace ltlmp::automaton {
namespace {

using detail::Diagram;
using detail::Ref;
using detail::kFalse;
using detail::kTrue;

class Translator {
 public:
  Translator(ltl::Formula f, Semantics sem) : sem_(sem) {
    for (ltl::Formula a : f.aps()) {
      ap_var_.emplace(a.id(), static_cast<std::uint32_t>(aps_.size()));
      aps_.push_back(a.ap_name());
    }
    n_ = static_cast<std::uint32_t>(aps_.size());
    root_ = ltl::nnf(f);
  }

  detail::RawDfa run() {
    detail::RawDfa raw;
    raw.aps = aps_;
    const Ref init = next(root_, /*weak=*/false);
    state_of(init);
    for (std::size_t s = 0; s < states_.size(); ++s) {
      const Ref succ = compose(states_[s]);
      std::vector<Edge> edges;
      cut(succ, Cube{}, edges);
      raw.edges.push_back(std::move(edges));
    }
    raw.initial = 0;
    raw.accepting.assign(states_.size(), 0);
    if (sem_ == Semantics::Ltlf) {
      for (std::size_t s = 0; s < states_.size(); ++s) raw.accepting[s] = ends_here(states_[s]);
    } else {
      mark_good(raw);
    }
    return raw;
  }

 private:
  State state_of(Ref r) {
    auto [it, fresh] = state_id_.emplace(r, static_cast<State>(states_.size()));
    if (fresh) states_.push_back(r);
    return it->second;
  }

  // Edges of one state: paths through the proposition levels of `r`.
  void cut(Ref r, Cube cube, std::vector<Edge>& out) {
    if (dd_.var(r) >= n_) {
      out.push_back({cube, state_of(r)});
      return;
    }
    const Letter bit = Letter{1} << dd_.var(r);
    const Ref lo = dd_.lo(r), hi = dd_.hi(r);
    cut(lo, {cube.care | bit, cube.value}, out);
    cut(hi, {cube.care | bit, cube.value | bit}, out);
  }

  // The obligation "f holds from the next position on".
  Ref next(ltl::Formula f, bool weak) {
    if (sem_ == Semantics::CoSafe) weak = false;  // infinite words never end
    if (f.is_true() && (weak || sem_ == Semantics::CoSafe)) return kTrue;
    if (f.is_false() && (!weak || sem_ == Semantics::CoSafe)) return kFalse;
    const std::uint64_t key = static_cast<std::uint64_t>(f.id()) << 1 | (weak ? 1u : 0u);
    auto it = obligation_var_.find(key);
    if (it == obligation_var_.end()) {
      const auto v = static_cast<std::uint32_t>(n_ + obligations_.size());
      obligations_.push_back({f, weak});
      it = obligation_var_.emplace(key, v).first;
    }
    return dd_.bdd_var(it->second);
  }

  // One-step unfolding of an NNF formula at the current position.
  Ref unfold(ltl::Formula f) {
    if (auto it = unfold_memo_.find(f.id()); it != unfold_memo_.end()) return it->second;
    Ref r = kFalse;
    switch (f.op()) {
      case ltl::Op::True: r = kTrue; break;
      case ltl::Op::False: r = kFalse; break;
      case ltl::Op::Ap: r = dd_.bdd_var(ap_var_.at(f.id())); break;
      case ltl::Op::Not: r = dd_.bdd_nvar(ap_var_.at(f[0].id())); break;  // NNF: atoms only
      case ltl::Op::And:
        r = kTrue;
        for (ltl::Formula g : f.operands()) r = dd_.bdd_and(r, unfold(g));
        break;
      case ltl::Op::Or:
        for (ltl::Formula g : f.operands()) r = dd_.bdd_or(r, unfold(g));
        break;
      case ltl::Op::X: r = next(f[0], true); break;
      case ltl::Op::StrongX: r = next(f[0], false); break;
      case ltl::Op::F: r = dd_.bdd_or(unfold(f[0]), next(f, false)); break;
      case ltl::Op::G: r = dd_.bdd_and(unfold(f[0]), next(f, true)); break;
      case ltl::Op::U:
        r = dd_.bdd_or(unfold(f[1]), dd_.bdd_and(unfold(f[0]), next(f, false)));
        break;
      case ltl::Op::W:
        r = dd_.bdd_or(unfold(f[1]), dd_.bdd_and(unfold(f[0]), next(f, true)));
        break;
      case ltl::Op::M:
        r = dd_.bdd_and(unfold(f[1]), dd_.bdd_or(unfold(f[0]), next(f, false)));
        break;
      case ltl::Op::R:
        r = dd_.bdd_and(unfold(f[1]), dd_.bdd_or(unfold(f[0]), next(f, true)));
        break;
      case ltl::Op::Implies: case ltl::Op::Equiv: break;  // removed by NNF
    }
    unfold_memo_.emplace(f.id(), r);
    return r;
  }

  // Substitutes every obligation of a (monotone) state by its unfolding.
  Ref compose(Ref r) {
    if (detail::is_leaf(r)) return r;
    if (auto it = compose_memo_.find(r); it != compose_memo_.end()) return it->second;
    const Ref u = unfold(obligations_[dd_.var(r) - n_].formula);
    const Ref lo = compose(dd_.lo(r));
    const Ref hi = compose(dd_.hi(r));
    // Monotone in the obligation: r = lo | (o & hi) with lo <= hi.
    const Ref out = dd_.bdd_or(lo, dd_.bdd_and(u, hi));
    compose_memo_.emplace(r, out);
    return out;
  }

  // LTLf: does the state hold on the empty remainder of the word?
  std::uint8_t ends_here(Ref r) const {
    while (!detail::is_leaf(r)) r = obligations_[dd_.var(r) - n_].weak ? dd_.hi(r) : dd_.lo(r);
    return r == kTrue ? 1 : 0;
  }

  // Co-safe: states all of whose infinite paths reach `true` (least fixpoint
  // of "every successor is good"), made absorbing.
  void mark_good(detail::RawDfa& raw) const {
    const std::size_t n = states_.size();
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
    if (auto it = state_id_.find(kTrue); it != state_id_.end()) queue.push_back(it->second);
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

  struct Obligation {
    ltl::Formula formula;
    bool weak;
  };

  Semantics sem_;
  Diagram dd_;
  std::vector<std::string> aps_;
  std::uint32_t n_ = 0;
  ltl::Formula root_;
  std::unordered_map<std::uint32_t, std::uint32_t> ap_var_;
  std::vector<Obligation> obligations_;
  std::unordered_map<std::uint64_t, std::uint32_t> obligation_var_;
  std::unordered_map<std::uint32_t, Ref> unfold_memo_;
  std::unordered_map<Ref, Ref> compose_memo_;
  std::vector<Ref> states_;
  std::unordered_map<Ref, State> state_id_;
};

}  // namespace

TranslateResult translate(ltl::Formula f, Semantics semantics) {
  TranslateResult r;
  if (semantics == Semantics::CoSafe) {
    if (auto bad = ltl::non_cosafe_subformula(f)) {
      r.error = "formula is not syntactically co-safe: its negation normal form contains '" +
                bad->to_string() +
                "' (G, R and W need --semantics ltlf, or rewrite the task with F, U, M and X)";
      return r;
    }
  }
  if (f.aps().size() > kMaxAps) {
    r.error = "formula has " + std::to_string(f.aps().size()) + " propositions; at most " +
              std::to_string(kMaxAps) + " are supported";
    return r;
  }
  Translator t(f, semantics);
  r.dfa = detail::minimize_raw(t.run());
  return r;
}

TranslateResult translate(std::string_view formula, Semantics semantics) {
  ltl::ParseResult p = ltl::parse(formula);
  if (!p) {
    TranslateResult r;
    r.error = p.error_report();
    return r;
  }
  return translate(*p.formula, semantics);
}

}  // namespace ltlmp::automaton
