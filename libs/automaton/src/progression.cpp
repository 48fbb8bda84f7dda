#include "progression.hpp"

#include <algorithm>
#include <bit>

namespace ltlmp::automaton::detail {

Progression::Progression(ltl::Formula f, Semantics sem) : sem_(sem) {
  for (ltl::Formula a : f.aps()) {
    ap_var_.emplace(a.id(), static_cast<std::uint32_t>(aps_.size()));
    aps_.push_back(a.ap_name());
  }
  n_ = static_cast<std::uint32_t>(aps_.size());
  root_ = ltl::nnf(f);
  state_of(next(root_, /*weak=*/false));
}

State Progression::state_of(Ref r) {
  if (states_.size() >= max_states_ && !state_id_.contains(r)) throw TooLarge{TooLarge::What::States};
  auto [it, fresh] = state_id_.emplace(r, static_cast<State>(states_.size()));
  if (fresh) {
    states_.push_back(r);
    edges_.emplace_back();
    expanded_.push_back(0);
    good_.push_back(0);
    support_.push_back(~Letter{0});
  }
  return it->second;
}

const std::vector<Edge>& Progression::edges(State s) {
  if (!expanded_[s]) {
    const Ref succ = compose(states_[s]);
    std::vector<Edge> out;
    cut(succ, Cube{}, out);
    num_edges_ += out.size();
    edges_[s] = std::move(out);   // state_of() above may have grown edges_
    expanded_[s] = 1;
  }
  return edges_[s];
}

// Edges of one state: paths through the proposition levels of `r`.
void Progression::cut(Ref r, Cube cube, std::vector<Edge>& out) {
  if (dd_.var(r) >= n_) {
    out.push_back({cube, state_of(r)});
    // One state's edges can be exponential in the propositions
    // (F p0 & ... & F p39): the budget is checked as they are cut.
    if ((out.size() & 1023) == 0 && bytes() + out.size() * sizeof(Edge) > max_bytes_)
      throw TooLarge{TooLarge::What::Memory};
    return;
  }
  const Letter bit = Letter{1} << dd_.var(r);
  const Ref lo = dd_.lo(r), hi = dd_.hi(r);
  cut(lo, {cube.care | bit, cube.value}, out);
  cut(hi, {cube.care | bit, cube.value | bit}, out);
}

// The obligation "f holds from the next position on".
Ref Progression::next(ltl::Formula f, bool weak) {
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
Ref Progression::unfold(ltl::Formula f) {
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
Ref Progression::compose(Ref r) {
  if (is_leaf(r)) return r;
  if (auto it = compose_memo_.find(r); it != compose_memo_.end()) return it->second;
  const Ref u = unfold(obligations_[dd_.var(r) - n_].formula);
  const Ref lo = compose(dd_.lo(r));
  const Ref hi = compose(dd_.hi(r));
  // Monotone in the obligation: r = lo | (o & hi) with lo <= hi.
  const Ref out = dd_.bdd_or(lo, dd_.bdd_and(u, hi));
  compose_memo_.emplace(r, out);
  return out;
}

bool Progression::accepting(State s) {
  if (sem_ == Semantics::Ltlf) {
    Ref r = states_[s];
    while (!is_leaf(r)) r = obligations_[dd_.var(r) - n_].weak ? dd_.hi(r) : dd_.lo(r);
    return r == kTrue;
  }
  return good(s);
}

// Co-safe: s is good when the states reachable from s without passing
// through `true` form no cycle (then every infinite path reaches `true`).
// Depth-first with an explicit stack; every decided state is memoised (a
// state that reaches a cycle is not good, one whose successors are all good
// is good).
bool Progression::good(State s) {
  if (is_true(s)) good_[s] = 1;
  if (good_[s]) return good_[s] == 1;
  struct Frame {
    State state;
    std::vector<Edge> edges;   // a copy: expanding others may grow edges_
    std::size_t next = 0;
  };
  std::vector<Frame> stack;
  auto push = [&](State t) {
    std::vector<Edge> es = edges(t);
    if (on_stack_.size() < num_states()) on_stack_.resize(num_states(), 0);
    on_stack_[t] = 1;
    stack.push_back({t, std::move(es)});
  };
  push(s);
  while (!stack.empty()) {
    Frame& f = stack.back();
    bool descended = false, bad = false;
    while (f.next < f.edges.size()) {
      const State t = f.edges[f.next].target;
      if (is_true(t) || good_[t] == 1) { ++f.next; continue; }
      if (good_[t] == 2 || on_stack_[t]) { bad = true; break; }   // not good, or a cycle
      push(t);   // f is stale from here on
      descended = true;
      break;
    }
    if (descended) continue;
    if (bad) {
      // Everything on the stack reaches a cycle or a state that is not good.
      for (const Frame& g : stack) good_[g.state] = 2, on_stack_[g.state] = 0;
      return false;
    }
    const State u = f.state;
    good_[u] = 1;
    on_stack_[u] = 0;
    stack.pop_back();
    if (!stack.empty()) ++stack.back().next;
  }
  return good_[s] == 1;
}

// Propositions a formula forces true at some position from where it must
// hold on (sound under-approximation): literals force themselves; a
// conjunction what either conjunct forces, a disjunction what both force;
// the temporal operators what their eventual part forces. Weak operators of
// LTLf force nothing (the word may end first).
Letter Progression::mandatory_of(ltl::Formula f) {
  if (auto it = formula_mandatory_.find(f.id()); it != formula_mandatory_.end()) return it->second;
  const Letter all = ~Letter{0};
  const bool ltlf = sem_ == Semantics::Ltlf;
  Letter m = 0;
  switch (f.op()) {
    case ltl::Op::True: m = 0; break;
    case ltl::Op::False: m = all; break;
    case ltl::Op::Ap: m = Letter{1} << ap_var_.at(f.id()); break;
    case ltl::Op::Not: m = 0; break;
    case ltl::Op::And:
      for (ltl::Formula g : f.operands()) m |= mandatory_of(g);
      break;
    case ltl::Op::Or:
      m = all;
      for (ltl::Formula g : f.operands()) m &= mandatory_of(g);
      break;
    case ltl::Op::X: m = ltlf ? 0 : mandatory_of(f[0]); break;
    case ltl::Op::StrongX: m = mandatory_of(f[0]); break;
    case ltl::Op::F: m = mandatory_of(f[0]); break;
    case ltl::Op::G: m = mandatory_of(f[0]); break;           // holds now too
    case ltl::Op::U: m = mandatory_of(f[1]); break;
    case ltl::Op::M: m = mandatory_of(f[0]) | mandatory_of(f[1]); break;
    case ltl::Op::R: m = mandatory_of(f[1]); break;           // holds now
    case ltl::Op::W: m = mandatory_of(f[0]) & mandatory_of(f[1]); break;
    case ltl::Op::Implies: case ltl::Op::Equiv: break;       // removed by NNF
  }
  formula_mandatory_.emplace(f.id(), m);
  return m;
}

Letter Progression::positive_of(ltl::Formula f) {
  if (auto it = formula_positive_.find(f.id()); it != formula_positive_.end()) return it->second;
  Letter m = 0;
  if (f.op() == ltl::Op::Ap) {
    m = Letter{1} << ap_var_.at(f.id());
  } else if (f.op() != ltl::Op::Not) {
    for (ltl::Formula g : f.operands()) m |= positive_of(g);
  }
  formula_positive_.emplace(f.id(), m);
  return m;
}

// Over the state's BDD, monotone in every obligation:
// r = lo | (o & hi), so a model of r is a model of lo or of o and hi.
Letter Progression::mandatory(State s) {
  const bool ltlf = sem_ == Semantics::Ltlf;
  auto rec = [&](auto& self, Ref r) -> Letter {
    if (r == kTrue) return 0;
    if (r == kFalse) return ~Letter{0};
    if (auto it = mandatory_memo_.find(r); it != mandatory_memo_.end()) return it->second;
    const Obligation& ob = obligations_[dd_.var(r) - n_];
    const Letter here = ob.weak && ltlf ? 0 : mandatory_of(ob.formula);
    const Letter m = self(self, dd_.lo(r)) & (here | self(self, dd_.hi(r)));
    mandatory_memo_.emplace(r, m);
    return m;
  };
  return rec(rec, states_[s]);
}

namespace {
// Clause sets: a conjunction of disjunctions of propositions (bitsets).
// Supersets of another clause are dropped (they follow from it); past the
// cap the shortest clauses are kept (any subset is still sound).
std::vector<Letter> reduce(const std::vector<Letter>& cs, std::size_t cap) {
  // Unit clauses first (a bitset: most clauses are units), then the longer
  // ones no unit or shorter clause subsumes.
  Letter units = 0;
  std::vector<std::pair<int, Letter>> rest;
  for (Letter c : cs) {
    if (c == 0) return {0};   // the empty clause: nothing is accepted
    if ((c & (c - 1)) == 0) units |= c;
    else rest.emplace_back(std::popcount(c), c);
  }
  std::vector<Letter> out;
  for (Letter u = units; u != 0 && out.size() < cap; u &= u - 1) out.push_back(u & (~u + 1));
  const std::size_t first_long = out.size();
  std::sort(rest.begin(), rest.end());
  for (std::size_t i = 0; i < rest.size() && out.size() < cap; ++i) {
    const Letter c = rest[i].second;
    if ((c & units) != 0 || (i > 0 && rest[i - 1].second == c)) continue;
    bool subsumed = false;
    for (std::size_t k = first_long; k < out.size() && !subsumed; ++k) subsumed = (out[k] & ~c) == 0;
    if (!subsumed) out.push_back(c);
  }
  return out;
}
// a | b: every clause of a or'ed with every clause of b.
std::vector<Letter> cross(const std::vector<Letter>& a, const std::vector<Letter>& b, std::size_t cap) {
  if (a.empty() || b.empty()) return {};                // true | x
  if (a.size() == 1 && a[0] == 0) return b;             // false | x
  if (b.size() == 1 && b[0] == 0) return a;
  // A clause of both is in the result, and subsumes every union with it:
  // only the unions of the others are formed (at most cap of them; fewer
  // clauses are still sound).
  std::vector<Letter> out, xs, ys;
  for (Letter x : a) (std::find(b.begin(), b.end(), x) != b.end() ? out : xs).push_back(x);
  for (Letter y : b)
    if (std::find(a.begin(), a.end(), y) == a.end()) ys.push_back(y);
  for (std::size_t i = 0; i < xs.size() && out.size() < cap; ++i)
    for (std::size_t k = 0; k < ys.size() && out.size() < cap; ++k) out.push_back(xs[i] | ys[k]);
  return reduce(out, cap);
}
std::vector<Letter> join(std::vector<Letter> a, const std::vector<Letter>& b, std::size_t cap) {
  if (b.empty()) return a;
  if (a.empty()) return b;
  a.insert(a.end(), b.begin(), b.end());
  return reduce(a, cap);
}
}  // namespace

// The same rules as mandatory_of, with a disjunction giving the pairwise
// unions of its operands' clauses instead of their common propositions.
const std::vector<Letter>& Progression::clauses_of(ltl::Formula f) {
  if (auto it = formula_clauses_.find(f.id()); it != formula_clauses_.end()) return it->second;
  const bool ltlf = sem_ == Semantics::Ltlf;
  std::vector<Letter> c;
  switch (f.op()) {
    case ltl::Op::True: case ltl::Op::Not: break;
    case ltl::Op::False: c = {0}; break;
    case ltl::Op::Ap: c = {Letter{1} << ap_var_.at(f.id())}; break;
    case ltl::Op::And:
      for (ltl::Formula g : f.operands()) c = join(std::move(c), clauses_of(g), kMaxClauses);
      break;
    case ltl::Op::Or: {
      c = {0};
      for (ltl::Formula g : f.operands()) c = cross(c, clauses_of(g), kMaxClauses);
      break;
    }
    case ltl::Op::X: if (!ltlf) c = clauses_of(f[0]); break;
    case ltl::Op::StrongX: case ltl::Op::F: case ltl::Op::G: c = clauses_of(f[0]); break;
    case ltl::Op::U: case ltl::Op::R: c = clauses_of(f[1]); break;
    case ltl::Op::M: c = join(clauses_of(f[0]), clauses_of(f[1]), kMaxClauses); break;
    case ltl::Op::W: c = cross(clauses_of(f[0]), clauses_of(f[1]), kMaxClauses); break;
    case ltl::Op::Implies: case ltl::Op::Equiv: break;   // removed by NNF
  }
  return formula_clauses_.emplace(f.id(), std::move(c)).first->second;
}

const std::vector<Letter>& Progression::clauses_of(Ref r) {
  static const std::vector<Letter> none, dead{0};
  if (r == kTrue) return none;
  if (r == kFalse) return dead;
  if (auto it = ref_clauses_.find(r); it != ref_clauses_.end()) return it->second;
  const Obligation& ob = obligations_[dd_.var(r) - n_];
  std::vector<Letter> here = ob.weak && sem_ == Semantics::Ltlf ? std::vector<Letter>{} : clauses_of(ob.formula);
  std::vector<Letter> c = cross(clauses_of(dd_.lo(r)), join(std::move(here), clauses_of(dd_.hi(r)), kMaxClauses),
                                kMaxClauses);
  return ref_clauses_.emplace(r, std::move(c)).first->second;
}

const std::vector<Letter>& Progression::clauses(State s) { return clauses_of(states_[s]); }

Letter Progression::possible(State s) {
  auto rec = [&](auto& self, Ref r) -> Letter {
    if (is_leaf(r)) return 0;
    if (auto it = possible_memo_.find(r); it != possible_memo_.end()) return it->second;
    const Letter m = positive_of(obligations_[dd_.var(r) - n_].formula) | self(self, dd_.lo(r)) | self(self, dd_.hi(r));
    possible_memo_.emplace(r, m);
    return m;
  };
  return rec(rec, states_[s]);
}

// --- on-the-fly tier ---------------------------------------------------------

// unfold() with the propositions fixed by l: a BDD over obligations only.
Ref Progression::unfold_at(ltl::Formula f, Letter l) {
  if (const Ref* hit = unfold_at_memo_.find(f.id(), step_stamp_)) return *hit;
  Ref r = kFalse;
  switch (f.op()) {
    case ltl::Op::True: r = kTrue; break;
    case ltl::Op::False: r = kFalse; break;
    case ltl::Op::Ap: r = (l >> ap_var_.at(f.id()) & 1) ? kTrue : kFalse; break;
    case ltl::Op::Not: r = (l >> ap_var_.at(f[0].id()) & 1) ? kFalse : kTrue; break;
    case ltl::Op::And:
      r = kTrue;
      for (ltl::Formula g : f.operands()) {
        r = dd_.bdd_and(r, unfold_at(g, l));
        if (r == kFalse) break;
      }
      break;
    case ltl::Op::Or:
      for (ltl::Formula g : f.operands()) {
        r = dd_.bdd_or(r, unfold_at(g, l));
        if (r == kTrue) break;
      }
      break;
    case ltl::Op::X: r = next(f[0], true); break;
    case ltl::Op::StrongX: r = next(f[0], false); break;
    case ltl::Op::F: r = or_absorbing(unfold_at(f[0], l), next(f, false)); break;
    case ltl::Op::G: r = dd_.bdd_and(unfold_at(f[0], l), next(f, true)); break;
    case ltl::Op::U: {
      const Ref now = unfold_at(f[1], l), later = next(f, false);
      r = or_absorbing(now, later) == now ? now : dd_.bdd_or(now, dd_.bdd_and(unfold_at(f[0], l), later));
      break;
    }
    case ltl::Op::W:
      r = dd_.bdd_or(unfold_at(f[1], l), dd_.bdd_and(unfold_at(f[0], l), next(f, true)));
      break;
    case ltl::Op::M:
      r = dd_.bdd_and(unfold_at(f[1], l), dd_.bdd_or(unfold_at(f[0], l), next(f, false)));
      break;
    case ltl::Op::R:
      r = dd_.bdd_and(unfold_at(f[1], l), dd_.bdd_or(unfold_at(f[0], l), next(f, true)));
      break;
    case ltl::Op::Implies: case ltl::Op::Equiv: break;  // removed by NNF
  }
  unfold_at_memo_.put(f.id(), r, step_stamp_);
  return r;
}

// u | x for an obligation x ("F g from the next position on"), written as
// u when u already follows from x: some obligation y of u makes u true by
// itself (u with y = 1 is `true`) and x's formula implies y's. Without it,
// progressed states keep both F(a & F b) and the F b it has become once a
// held, and their diagrams grow exponentially (thesis phi2 with many
// customers); the explicit tier needs no such care, minimisation merges.
Ref Progression::or_absorbing(Ref u, Ref x) {
  if (u == kTrue || x == kFalse || u == x) return u;
  if (is_leaf(x) || is_leaf(u)) return dd_.bdd_or(u, x);
  const ltl::Formula fx = obligations_[dd_.var(x) - n_].formula;
  std::vector<Ref> stack{u};
  std::vector<std::uint32_t> vars;
  for (std::size_t budget = 64; !stack.empty() && budget > 0; --budget) {
    const Ref r = stack.back();
    stack.pop_back();
    if (is_leaf(r)) continue;
    const std::uint32_t v = dd_.var(r);
    if (std::find(vars.begin(), vars.end(), v) == vars.end()) {
      vars.push_back(v);
      if (implies(fx, obligations_[v - n_].formula) && dd_.restrict(u, v, true) == kTrue) return u;
    }
    stack.push_back(dd_.lo(r));
    stack.push_back(dd_.hi(r));
  }
  return dd_.bdd_or(u, x);
}

// Syntactic implication between NNF formulas (sound, incomplete).
bool Progression::implies(ltl::Formula f, ltl::Formula g) {
  if (f == g || g.is_true() || f.is_false()) return true;
  const std::uint64_t key = static_cast<std::uint64_t>(f.id()) << 32 | g.id();
  if (auto it = implies_memo_.find(key); it != implies_memo_.end()) return it->second;
  implies_memo_.emplace(key, false);   // cycles (none expected) read "no"
  bool r = false;
  if (g.op() == ltl::Op::And) {
    r = true;
    for (ltl::Formula h : g.operands()) r = r && implies(f, h);
  } else if (f.op() == ltl::Op::Or) {
    r = true;
    for (ltl::Formula h : f.operands()) r = r && implies(h, g);
  } else if (f.op() == ltl::Op::And) {
    for (ltl::Formula h : f.operands()) r = r || implies(h, g);
  }
  if (!r && g.op() == ltl::Op::Or)
    for (ltl::Formula h : g.operands()) r = r || implies(f, h);
  if (!r && g.op() == ltl::Op::F) {
    r = implies(f, g[0]);                                       // f => g' => F g'
    if (!r && f.op() == ltl::Op::F) r = implies(f[0], g);       // F f' => F g' when f' => F g'
    if (!r && (f.op() == ltl::Op::U || f.op() == ltl::Op::M)) r = implies(f[1], g);   // a U b => F b
  }
  implies_memo_[key] = r;
  return r;
}

Ref Progression::compose_at(Ref r, Letter l) {
  if (is_leaf(r)) return r;
  if (const Ref* hit = compose_at_memo_.find(r, step_stamp_)) return *hit;
  const Ref u = unfold_at(obligations_[dd_.var(r) - n_].formula, l);
  const Ref lo = compose_at(dd_.lo(r), l);
  const Ref out = lo == kTrue ? kTrue : dd_.bdd_or(lo, dd_.bdd_and(u, compose_at(dd_.hi(r), l)));
  compose_at_memo_.put(r, out, step_stamp_);
  return out;
}

State Progression::step_uncached(State s, Letter l) {
  if (++step_stamp_ == 0) {   // wrapped: forget every stamp
    std::fill(unfold_at_memo_.stamp.begin(), unfold_at_memo_.stamp.end(), 0);
    std::fill(compose_at_memo_.stamp.begin(), compose_at_memo_.stamp.end(), 0);
    step_stamp_ = 1;
  }
  return state_of(compose_at(states_[s], l));
}

Letter Progression::aps_of(ltl::Formula f) {
  if (auto it = formula_aps_.find(f.id()); it != formula_aps_.end()) return it->second;
  Letter m = 0;
  for (ltl::Formula a : f.aps()) m |= Letter{1} << ap_var_.at(a.id());
  formula_aps_.emplace(f.id(), m);
  return m;
}

Letter Progression::support(State s) {
  if (support_[s] != ~Letter{0}) return support_[s];
  Letter m = 0;
  std::vector<Ref> stack{states_[s]};
  std::unordered_map<Ref, bool> seen;
  while (!stack.empty()) {
    const Ref r = stack.back();
    stack.pop_back();
    if (is_leaf(r) || !seen.emplace(r, true).second) continue;
    m |= aps_of(obligations_[dd_.var(r) - n_].formula);
    stack.push_back(dd_.lo(r));
    stack.push_back(dd_.hi(r));
  }
  support_[s] = m;
  return m;
}

namespace {
std::uint64_t step_hash(State s, Letter l) {
  std::uint64_t h = (l ^ (static_cast<std::uint64_t>(s) << 40 | s)) * 0x9E3779B97F4A7C15ull;
  return h ^ (h >> 31);
}
}  // namespace

State Progression::step(State s, Letter l) {
  l &= support(s);
  std::size_t mask = step_cache_.size() - 1;
  std::size_t i = step_hash(s, l) & mask;
  for (; step_cache_[i].from != ~State{0}; i = (i + 1) & mask)
    if (step_cache_[i].from == s && step_cache_[i].letter == l) return step_cache_[i].to;
  const State t = step_uncached(s, l);
  if ((step_cache_size_ + 1) * 2 > step_cache_.size()) {
    std::vector<StepSlot> fresh(step_cache_.size() * 2);
    mask = fresh.size() - 1;
    for (const StepSlot& e : step_cache_) {
      if (e.from == ~State{0}) continue;
      std::size_t j = step_hash(e.from, e.letter) & mask;
      while (fresh[j].from != ~State{0}) j = (j + 1) & mask;
      fresh[j] = e;
    }
    step_cache_.swap(fresh);
    i = step_hash(s, l) & mask;
    while (step_cache_[i].from != ~State{0}) i = (i + 1) & mask;
  }
  step_cache_[i] = {l, s, t};
  ++step_cache_size_;
  return t;
}

bool Progression::accepting_on_the_fly(State s) {
  if (sem_ == Semantics::Ltlf) return accepting(s);
  if (is_true(s)) return true;
  if (good_[s]) return good_[s] == 1;
  // The word of empty letters from s: a repeated state or `false` before
  // `true` is an infinite path that never reaches `true`.
  std::vector<State> walk;
  for (State t = s;;) {
    if (is_true(t) || good_[t] == 1) break;
    if (is_false(t) || good_[t] == 2 || std::find(walk.begin(), walk.end(), t) != walk.end()) {
      for (State u : walk) good_[u] = 2;
      return false;
    }
    walk.push_back(t);
    t = step(t, 0);
  }
  return good(s);
}

std::size_t Progression::num_known_accepting() const noexcept {
  std::size_t n = 0;
  for (State s = 0; s < states_.size(); ++s) {
    if (sem_ == Semantics::CoSafe) {
      n += is_true(s) || good_[s] == 1;
    } else {
      Ref r = states_[s];
      while (!is_leaf(r)) r = obligations_[dd_.var(r) - n_].weak ? dd_.hi(r) : dd_.lo(r);
      n += r == kTrue;
    }
  }
  return n;
}

std::size_t Progression::bytes() const noexcept {
  const std::size_t per_state = sizeof(Ref) + sizeof(std::vector<Edge>) + 2 + sizeof(Letter) +
                                2 * (sizeof(Ref) + sizeof(State) + 2 * sizeof(void*));
  return states_.size() * per_state + num_edges_ * sizeof(Edge) + step_cache_.capacity() * sizeof(StepSlot) +
         dd_.bytes();
}

}  // namespace ltlmp::automaton::detail
