#pragma once
// The mandatory-proposition heuristic: an admissible bound that needs only
// the DFA state at hand, for on-the-fly automata (docs/search.md,
// "Mandatory propositions"). The carry heuristic (heuristic.hpp) chains
// bounds over the whole DFA; this one reads, from the progressed obligation
// of the product state's DFA state q, the propositions M(q) that every
// accepted continuation makes true (Dfa::mandatory, a sound subset).
//
// A proposition p owned by one object o (every (object, location) whose
// mask holds p is o's) must see o inside the region R_p of locations where
// it holds, at a later position. For o's mandatory propositions U_o:
//
//   h_o = max( max_{p in U_o} D_p(pos_o),
//              min_{p in U_o} D_p(pos_o) + (|U_o| - 1) * Delta(U_o) )
//
// D_p(a) = least carry weight from a into R_p, Delta(U) = least carry
// weight from one region of U into another (0 when two overlap): o visits
// every region, the first at least min D away and each further one at least
// Delta from the region before. Objects are carried one at a time, so
// h = sum_o h_o, plus the approach term of the carry heuristic for objects
// that must leave where they rest (some region of U_o misses their
// location). A proposition nobody can make true, yet mandatory, makes the
// state a dead end (h = inf). Propositions owned by several objects are
// left out (sound). Values are memoised per DFA state's plan, not per
// product state: an evaluation costs one table read per mandatory
// proposition.
//
// Arrivals: every landmark clause (Dfa::clauses: "one of these propositions
// becomes true", units included) not satisfied now needs some object to
// come to rest at one of the clause's (object, location) pairs, carried
// there from its current position or from another location; clauses with
// disjoint pairs need distinct arrivals. A_rr = the sum, over a greedy
// family of pairwise disjoint unsatisfied clauses, of their cheapest
// arrival. Arrivals and the per-object terms count the same carries, so
// the two are combined by max:
//
//   h = max(sum_o h_o + blocking, A_rr) + approach
//
// This is what sees choices between objects (snack@cus2 | tipjar@cus2).
//
// Admissible under every weight assignment (the distances are least weights
// in force); consistent as long as M shrinks only by the propositions a
// letter makes true, which the exact (explicit) sets do but the sound
// on-the-fly ones need not: A* uses it with AStarReopening.

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

#include <ltlmp/abstraction/abstraction.hpp>
#include <ltlmp/product/distances.hpp>
#include <ltlmp/product/product.hpp>

namespace ltlmp::product {

template <abstraction::Abstraction A>
class MandatoryHeuristic {
 public:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  explicit MandatoryHeuristic(const Product<A>& p, bool approach = true) : p_(&p), approach_(approach) { refresh(); }

  // Reads the weights in force (call after changing them).
  void refresh();
  bool integral() const noexcept { return integral_; }
  std::size_t bytes() const noexcept {
    return dist_.capacity() * sizeof(double) + region_gap_.capacity() * sizeof(double) +
           inside_.capacity() / 8 + plan_of_.capacity() * sizeof(std::uint32_t) +
           groups_.capacity() * sizeof(Group) + group_aps_.capacity() * sizeof(std::uint32_t) +
           into_.capacity() * sizeof(double) + carry_.size() * std::size_t{N_} * N_ * sizeof(double) +
           clauses_.capacity() * sizeof(Clause) + pairs_.capacity() * 2 * sizeof(std::uint32_t);
  }

  double operator()(const typename Product<A>::state_type& s) const {
    const auto q = p_->dfa_state(s);
    const automaton::Dfa& dfa = p_->dfa();
    if (dfa.accepting(q)) return 0;
    const Plan& pl = plan(q);
    if (pl.dead) return kInf;
    const auto v = p_->node(s);
    const A& abs = p_->abstraction();
    double sum = 0, approach = 0;
    FirstTrips<A, typename A::node_type> first;
    std::uint64_t movers = 0;   // objects with mandatory propositions
    if (block_) {
      for (std::uint32_t l = 0; l < L_; ++l) resting_[l] = kNobody;
      for (std::uint32_t o = 0; o < O_; ++o)
        if (const std::uint32_t l = abs.object_location(v, o); l < L_) resting_[l] = o;
      for (std::uint32_t g = pl.group_begin; g < pl.group_end; ++g) movers |= std::uint64_t{1} << groups_[g].object;
    }
    if (!block_ && pl.clause_begin != pl.clause_end) {
      for (std::uint32_t l = 0; l < L_; ++l) resting_[l] = kNobody;
      for (std::uint32_t o = 0; o < O_; ++o)
        if (const std::uint32_t l = abs.object_location(v, o); l < L_) resting_[l] = o;
    }
    double arrivals = 0;
    std::uint64_t chosen = 0;
    for (std::uint32_t c = pl.clause_begin; c < pl.clause_end; ++c) {
      const Clause& cl = clauses_[c];
      if (cl.conflicts & chosen) continue;
      double best = kInf;
      bool satisfied = false;
      for (std::uint32_t k = cl.begin; k < cl.end && !satisfied; ++k) {
        const auto [o, l] = pairs_[k];
        if (resting_[l] == o) { satisfied = true; break; }
        const std::uint32_t at = abs.object_node(v, o);
        best = std::min(best, std::min(carry_[o][std::size_t{at} * N_ + l], into_[std::size_t{o} * L_ + l]));
      }
      if (satisfied) continue;
      if (best == kInf) return kInf;
      arrivals += best;
      chosen |= std::uint64_t{1} << (c - pl.clause_begin);
    }
    std::uint64_t used = 0;
    for (std::uint32_t g = pl.group_begin; g < pl.group_end; ++g) {
      const Group& gr = groups_[g];
      const std::uint32_t l = abs.object_location(v, gr.object);
      const std::uint32_t pos = abs.object_node(v, gr.object);
      double lo = kInf, hi = 0;
      bool leaves = false;
      for (std::uint32_t k = gr.begin; k < gr.end; ++k) {
        const std::uint32_t ap = group_aps_[k];
        const double d = dist_[std::size_t{ap} * N_ + pos];
        lo = std::min(lo, d);
        hi = std::max(hi, d);
        if (l < L_ && !inside_[std::size_t{ap} * L_ + l]) leaves = true;
        if (block_ && d > 0) {
          // Is R_ap full of objects that have nothing to do themselves?
          std::uint64_t blockers = 0;
          bool full = true;
          for (std::uint32_t k2 = region_begin_[ap]; k2 < region_begin_[ap + 1] && full; ++k2) {
            const std::uint32_t b = resting_[region_[k2]];
            if (b == kNobody || (movers >> b & 1)) full = false;
            else blockers |= std::uint64_t{1} << b;
          }
          if (full && blockers && !(blockers & used)) {
            used |= blockers;
            double out = kInf, trip = kInf;
            for (std::uint64_t m = blockers; m != 0; m &= m - 1) {
              const auto b = static_cast<std::uint32_t>(std::countr_zero(m));
              const std::uint32_t lb = abs.object_location(v, b);
              out = std::min(out, kappa_[std::size_t{b} * L_ + lb]);
              trip = std::min(trip, d_in_[lb]);
              // One of them is grasped: its trip may be an arm's first.
              if (approach_) first.offer(abs, v, lb, d_in_[lb], dmove_, N_);
            }
            if (out == kInf) return kInf;   // none of them can be carried away
            sum += out;
            if (approach_) approach += trip;
          }
        }
      }
      if (lo == kInf) return kInf;
      sum += std::max(hi, lo + static_cast<double>(gr.end - gr.begin - 1) * gr.gap);
      if (approach_ && leaves) {
        approach += d_in_[l];
        first.offer(abs, v, l, d_in_[l], dmove_, N_);
      }
    }
    return std::max(sum, arrivals) + approach - first.total(abs);
  }

 private:
  struct Group {
    std::uint32_t object, begin, end;   // its mandatory propositions: group_aps_[begin, end)
    double gap;                          // Delta of those propositions' regions
  };
  struct Plan {
    bool dead = false;
    std::uint32_t group_begin = 0, group_end = 0;
    std::uint32_t clause_begin = 0, clause_end = 0;   // at most 64
  };
  struct Clause {
    std::uint32_t begin, end;    // its (object, location) pairs: pairs_[begin, end)
    std::uint64_t conflicts;     // bit j: shares a pair with the plan's clause j
  };
  static constexpr std::uint32_t kNoPlan = ~std::uint32_t{0};
  static constexpr std::uint32_t kNobody = ~std::uint32_t{0}, kSeveral = kNobody - 1;

  const Plan& plan(automaton::State q) const {
    if (q >= plan_of_.size()) plan_of_.resize(std::max<std::size_t>(q + 1, plan_of_.size() * 2), kNoPlan);
    if (plan_of_[q] == kNoPlan) plan_of_[q] = make_plan(q);
    return plans_[plan_of_[q]];
  }
  std::uint32_t make_plan(automaton::State q) const;

  const Product<A>* p_;
  bool approach_ = true;
  bool integral_ = true;
  std::uint32_t N_ = 0, L_ = 0, O_ = 0, P_ = 0;
  std::vector<std::uint32_t> owner_;     // by proposition: its object, kNobody or kSeveral
  std::vector<double> dist_;             // by (proposition, node): D_p
  std::vector<bool> inside_;             // by (proposition, location): in R_p
  std::vector<double> region_gap_;       // by (p, r): least carry weight from R_p into R_r
  std::vector<double> dmove_, d_in_;
  // Blocking (off when there are more than 64 objects): regions as lists of
  // locations, the least carry weight of an object from a location to
  // another location, and
  // scratch: which object rests where.
  bool block_ = false;
  std::vector<std::uint32_t> region_begin_, region_;
  std::vector<double> kappa_;
  mutable std::vector<std::uint32_t> resting_;
  mutable std::vector<std::uint32_t> plan_of_;   // by DFA state: index in plans_
  mutable std::vector<Plan> plans_;
  mutable std::vector<Group> groups_;
  mutable std::vector<std::uint32_t> group_aps_;
  std::vector<std::vector<double>> carry_;   // by object: all pairs (distances.hpp)
  std::vector<double> into_;                 // by (object, location): least carry from another location
  mutable std::vector<Clause> clauses_;
  mutable std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs_;
};

template <abstraction::Abstraction A>
void MandatoryHeuristic<A>::refresh() {
  const A& abs = p_->abstraction();
  const auto& scene = abs.scenario();
  integral_ = p_->weights().integral();
  N_ = static_cast<std::uint32_t>(scene.num_nodes());
  L_ = static_cast<std::uint32_t>(scene.num_locations());
  O_ = static_cast<std::uint32_t>(abs.num_objects());
  P_ = static_cast<std::uint32_t>(p_->dfa().aps().size());
  MoveTables t = move_tables(*p_);
  dmove_ = std::move(t.move);
  d_in_ = std::move(t.d_in);
  owner_.assign(P_, kNobody);
  inside_.assign(std::size_t{P_} * L_, false);
  for (std::uint32_t o = 0; o < O_; ++o)
    for (std::uint32_t l = 0; l < L_; ++l)
      for (Letter m = p_->mask(o, l); m != 0; m &= m - 1) {
        const auto ap = static_cast<std::uint32_t>(std::countr_zero(m));
        owner_[ap] = owner_[ap] == kNobody || owner_[ap] == o ? o : kSeveral;
        inside_[std::size_t{ap} * L_ + l] = true;
      }
  dist_.assign(std::size_t{P_} * N_, kInf);
  region_gap_.assign(std::size_t{P_} * P_, kInf);
  for (std::uint32_t ap = 0; ap < P_; ++ap) {
    if (owner_[ap] >= kSeveral) continue;
    const std::vector<double>& d = t.carry[owner_[ap]];
    for (std::uint32_t a = 0; a < N_; ++a)
      for (std::uint32_t l = 0; l < L_; ++l)
        if (inside_[std::size_t{ap} * L_ + l]) dist_[std::size_t{ap} * N_ + a] = std::min(dist_[std::size_t{ap} * N_ + a], d[a * N_ + l]);
  }
  for (std::uint32_t ap = 0; ap < P_; ++ap)
    for (std::uint32_t r = 0; r < P_; ++r) {
      if (owner_[ap] >= kSeveral || owner_[ap] != owner_[r]) continue;
      double m = kInf;
      for (std::uint32_t l = 0; l < L_; ++l)
        if (inside_[std::size_t{ap} * L_ + l]) m = std::min(m, dist_[std::size_t{r} * N_ + l]);
      region_gap_[std::size_t{ap} * P_ + r] = m;
    }
  // Blocking: off with several arms (heuristic.hpp says why).
  block_ = O_ <= 64 && p_->abstraction().num_arms() == 1;
  region_begin_.assign(1, 0);
  region_.clear();
  for (std::uint32_t ap = 0; ap < P_; ++ap) {
    for (std::uint32_t l = 0; l < L_; ++l)
      if (inside_[std::size_t{ap} * L_ + l]) region_.push_back(l);
    region_begin_.push_back(static_cast<std::uint32_t>(region_.size()));
  }
  kappa_.assign(std::size_t{O_} * L_, kInf);
  for (std::uint32_t o = 0; o < O_; ++o)
    for (std::uint32_t l = 0; l < L_; ++l)
      for (std::uint32_t x = 0; x < L_; ++x)
        if (x != l) kappa_[std::size_t{o} * L_ + l] = std::min(kappa_[std::size_t{o} * L_ + l], t.carry[o][l * N_ + x]);
  resting_.assign(L_, kNobody);
  into_.assign(std::size_t{O_} * L_, kInf);
  for (std::uint32_t o = 0; o < O_; ++o)
    for (std::uint32_t l = 0; l < L_; ++l)
      for (std::uint32_t a = 0; a < L_; ++a)
        if (a != l) into_[std::size_t{o} * L_ + l] = std::min(into_[std::size_t{o} * L_ + l], t.carry[o][a * N_ + l]);
  carry_ = std::move(t.carry);
  clauses_.clear();
  pairs_.clear();
  plan_of_.clear();
  plans_.clear();
  groups_.clear();
  group_aps_.clear();
}

template <abstraction::Abstraction A>
std::uint32_t MandatoryHeuristic<A>::make_plan(automaton::State q) const {
  const Letter m = p_->dfa().mandatory(q);
  Plan plan;
  plan.group_begin = static_cast<std::uint32_t>(groups_.size());
  std::vector<std::vector<std::uint32_t>> by_object(O_);
  for (Letter b = m; b != 0; b &= b - 1) {
    const auto ap = static_cast<std::uint32_t>(std::countr_zero(b));
    if (owner_[ap] == kNobody) plan.dead = true;   // mandatory, yet nothing makes it true
    else if (owner_[ap] != kSeveral) by_object[owner_[ap]].push_back(ap);
  }
  for (std::uint32_t o = 0; o < O_ && !plan.dead; ++o) {
    const auto& aps = by_object[o];
    if (aps.empty()) continue;
    Group g{o, static_cast<std::uint32_t>(group_aps_.size()), 0, aps.size() > 1 ? kInf : 0.0};
    for (std::uint32_t a : aps)
      for (std::uint32_t r : aps)
        if (a != r) g.gap = std::min(g.gap, region_gap_[std::size_t{a} * P_ + r]);
    if (g.gap == kInf) plan.dead = true;   // no carry leads from one of the regions to another
    group_aps_.insert(group_aps_.end(), aps.begin(), aps.end());
    g.end = static_cast<std::uint32_t>(group_aps_.size());
    groups_.push_back(g);
  }
  plan.group_end = static_cast<std::uint32_t>(groups_.size());
  // Arrival clauses: the mandatory propositions, then the other landmark
  // clauses that none of them already implies.
  std::vector<Letter> cls;
  for (Letter b = m; b != 0; b &= b - 1) cls.push_back(b & (~b + 1));
  for (Letter c : p_->dfa().clauses(q)) {
    if (c == 0) plan.dead = true;
    else if (std::popcount(c) > 1 && (c & m) == 0) cls.push_back(c);
  }
  if (cls.size() > 64) cls.resize(64);
  plan.clause_begin = static_cast<std::uint32_t>(clauses_.size());
  for (Letter c : cls) {
    Clause cl{static_cast<std::uint32_t>(pairs_.size()), 0, 0};
    for (std::uint32_t o = 0; o < O_; ++o)
      for (std::uint32_t l = 0; l < L_; ++l)
        if (p_->mask(o, l) & c) pairs_.emplace_back(o, l);
    cl.end = static_cast<std::uint32_t>(pairs_.size());
    if (cl.begin == cl.end) plan.dead = true;   // nothing can make the clause true
    clauses_.push_back(cl);
  }
  plan.clause_end = static_cast<std::uint32_t>(clauses_.size());
  for (std::uint32_t i = plan.clause_begin; i < plan.clause_end; ++i)
    for (std::uint32_t j = plan.clause_begin; j < plan.clause_end; ++j) {
      if (i == j) continue;
      bool shared = false;
      for (std::uint32_t a = clauses_[i].begin; a < clauses_[i].end && !shared; ++a)
        for (std::uint32_t b = clauses_[j].begin; b < clauses_[j].end && !shared; ++b) shared = pairs_[a] == pairs_[b];
      if (shared) clauses_[i].conflicts |= std::uint64_t{1} << (j - plan.clause_begin);
    }
  plans_.push_back(plan);
  return static_cast<std::uint32_t>(plans_.size() - 1);
}

}  // namespace ltlmp::product
