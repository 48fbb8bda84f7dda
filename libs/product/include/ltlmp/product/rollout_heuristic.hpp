#pragma once
// The rollout heuristic (inadmissible; docs/search.md, "Satisficing
// search"): the cost of a plan that a simple delivery policy would carry
// out from the state, simulated on the placements without searching.
//
//   h(v, q) = 0 if q accepts; otherwise
//     min over exits c (q -> u, u not the sink) of  make(c) + T(u)
//   where make(c) is the simulated cost of making c true from v and T(u)
//   the policy's cost from the placements that leaves, along the DFA path
//   it picks greedily: at each DFA state the exit whose make cost plus H~
//   of its target is least, until acceptance. T is memoised per
//   (placements, DFA state), so successors that lead to the same simulated
//   placements share it.
//
// "Make c true" on the simulated placements, with the weights in force per
// location-graph edge of empty moves and of carries (the least changed
// weight where a transition was lowered, else the largest where one was
// raised):
//  - an object in the gripper that c does not need is put down first, on
//    the nearest free location where it stands least in the way (see
//    drop_spot: allowed by c's literals on it, and preferably no spot of a
//    need of c or of any later cube);
//  - then, repeatedly, the cheapest pending need: an object c wants on a
//    location of S(c, o) and that is not there; its cost is the empty move
//    to the object, the carry to the spot, and -- when every usable spot is
//    taken by objects c does not need there -- clearing the cheapest spot
//    first (empty move to it, carry its occupant out of the way, empty move
//    back to the object). The spot is then kept for the rest of c. With two
//    or three pending needs every choice of the first is tried (the
//    cheapest first is not always the cheapest order: clearing a spot can
//    make room that a cheaper need then takes);
//  - last, objects resting where c's negative literals forbid are carried
//    to the nearest allowed free location.
// H~(u) is a static estimate of the rest (per DFA edge: empty move plus the
// least carry of each needed object from where the search started;
// Dijkstra over the DFA), used only to choose among exits.
//
// The policy's plan is a real plan of the abstraction except for how the
// DFA reads intermediate letters, so h is usually close to the cost that
// remains; it is neither admissible nor consistent. Preferred successors in
// greedy_search.hpp are those that continue the simulated plan.
//
// Not thread-safe: evaluation uses scratch buffers of the object.

#include <algorithm>
#include <cmath>
#include <bit>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <queue>
#include <unordered_map>
#include <vector>

#include <ltlmp/abstraction/abstraction.hpp>
#include <ltlmp/abstraction/manipulation.hpp>
#include <ltlmp/product/product.hpp>
#include <ltlmp/product/task_tables.hpp>
#include <ltlmp/search/state_registry.hpp>

namespace ltlmp::product {

template <abstraction::Abstraction A>
class RolloutHeuristic {
 public:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  // What the policy is charged when it cannot make a cube true (no free
  // location to clear to): large, but finite, so that the state is kept.
  static constexpr double kStuck = 1e6;

  explicit RolloutHeuristic(const Product<A>& p) : p_(&p), task_(task_tables(p)) { refresh(); }
  void refresh();

  double operator()(const typename Product<A>::state_type& s) const;
  std::size_t bytes() const noexcept {
    return (dmove_.size() + carry_.size()) * sizeof(double) + allowed_.size() * sizeof(std::uint64_t) +
           exits_.size() * sizeof(Exit) + cons_.size() * sizeof(Constraint) + spots_.size() * 4 + memo_->bytes() +
           memo_vals_.size() * sizeof(double);
  }

 private:
  using State = automaton::State;
  static constexpr std::uint32_t kNone = 0xffffffffu;

  // An object a cube constrains: `positive` when it needs the object
  // resting on one of the allowed locations; otherwise the object may be
  // held or rest on an allowed one.
  struct Constraint {
    std::uint32_t object;
    bool positive;
    std::uint32_t allowed;   // offset of a location bitset in allowed_
    std::uint32_t spots_begin = 0, spots_end = 0;   // the allowed locations, listed in spots_
  };
  struct Exit {
    State target;
    std::uint32_t cons_begin, cons_end;
    std::uint32_t area;      // offset of the union of the positive needs' locations
  };
  struct Sim {
    std::vector<std::uint32_t> pos;   // by object: location or kGripper
    std::vector<std::uint32_t> occ;   // by location: object + 1, or 0
    std::vector<std::uint8_t> keep;   // by location: a need of the current cube stands there
    std::uint32_t ee = 0;
    std::uint32_t held = kNone;
    void assign(const Sim& o) {
      pos = o.pos;
      occ = o.occ;
      keep = o.keep;
      ee = o.ee;
      held = o.held;
    }
  };

  bool bit(std::uint32_t offset, std::uint32_t l) const noexcept {
    return (allowed_[offset + (l >> 6)] >> (l & 63)) & 1;
  }
  double move(std::uint32_t a, std::uint32_t b) const noexcept { return dmove_[std::size_t{a} * N_ + b]; }
  double carry(std::uint32_t o, std::uint32_t a, std::uint32_t b) const noexcept {
    return carry_[carry_of_[o] + std::size_t{a} * N_ + b];
  }
  // Grasping / putting down object o at location l: 0 under the initial
  // weights; the changed weights of those transitions otherwise.
  double grasp(std::uint32_t o, std::uint32_t l) const noexcept {
    return grasp_.empty() ? 0.0 : grasp_[std::size_t{o} * L_ + l];
  }
  double place(std::uint32_t o, std::uint32_t l) const noexcept {
    return place_.empty() ? 0.0 : place_[std::size_t{o} * L_ + l];
  }
  void build_exits(State q) const;
  // Make e's pending needs true on m; `first` (a constraint index or kNone)
  // is taken first. Returns the cost, kInf when some need has no spot.
  double place_needs(Sim& m, const Exit& e, std::uint32_t first) const;
  // Cost of making exit e's cube true on m (applied to m); kStuck if the
  // policy cannot.
  double make_true(Sim& m, const Exit& e) const;
  // The nearest free location from `from` where object o may be put down
  // while making e's cube true; kNone if there is none.
  std::uint32_t drop_spot(const Sim& m, const Exit& e, std::uint32_t o, std::uint32_t from) const;
  // T: the greedy policy's cost from m at DFA state u (m is consumed).
  double tail(Sim& m, State u) const;
  typename Product<A>::state_type encode(const Sim& m, State u) const {
    const A& abs = p_->abstraction();
    typename A::node_type n{};
    for (std::uint32_t o = 0; o < O_; ++o) n = abs.with_object_location(n, o, m.pos[o]);
    n = abs.with_ee(n, m.ee);
    n = abs.with_holding(n, m.held == kNone ? std::nullopt : std::optional<std::uint32_t>(m.held));
    return p_->pack(n, u);
  }
  void put(Sim& m, std::uint32_t o, std::uint32_t l) const {
    if (m.pos[o] < L_) m.occ[m.pos[o]] = 0;
    if (m.held == o) m.held = kNone;
    m.pos[o] = l;
    m.occ[l] = o + 1;
  }

  const Product<A>* p_;
  TaskTables task_;   // the task's letters per object (task_tables.hpp)
  std::uint32_t N_ = 0, L_ = 0, O_ = 0, words_ = 0;
  std::vector<double> dmove_;                 // all pairs of nodes
  std::vector<double> carry_;                 // shared table first, then per object when weights differ
  std::vector<std::size_t> carry_of_;         // by object: offset of its table in carry_
  std::vector<double> grasp_, place_;         // by (object, location); empty while no such weight changed
  std::vector<std::uint32_t> order_;          // by node: locations by increasing shared carry distance
  // Locations some cube on a DFA path from a state needs an object on
  // (positive literals; a superset is fine, it only ranks drop spots).
  std::vector<std::uint64_t> future_;         // by DFA state, words_ each
  std::vector<double> H_;                     // H~ by DFA state
  mutable std::vector<std::int64_t> exits_begin_;   // by DFA state: -1 until built
  mutable std::vector<std::uint32_t> exits_end_;
  mutable std::vector<Exit> exits_;
  mutable std::vector<Constraint> cons_;
  mutable std::vector<std::uint64_t> allowed_;
  mutable std::vector<std::uint32_t> spots_;
  mutable Sim sim_, trial_, try_, best_;   // the state, a first exit, the tail's trial and best
  mutable Sim order_try_, order_best_;      // make_true's choice of the first need
  mutable std::vector<std::uint8_t> visited_;  // DFA states on the current rollout
  mutable std::vector<State> path_;
  mutable std::vector<typename Product<A>::state_type> chain_;
  mutable std::vector<double> chain_cost_;
  // T by (placements, DFA state); cleared when it reaches kMemoLimit entries.
  static constexpr std::size_t kMemoLimit = std::size_t{1} << 20;
  mutable std::unique_ptr<search::StateRegistry<typename Product<A>::state_type>> memo_ =
      std::make_unique<search::StateRegistry<typename Product<A>::state_type>>();
  mutable std::vector<double> memo_vals_;
};

template <abstraction::Abstraction A>
void RolloutHeuristic<A>::refresh() {
  const A& abs = p_->abstraction();
  const auto& scene = abs.scenario();
  const automaton::Dfa& dfa = p_->dfa();
  N_ = static_cast<std::uint32_t>(scene.num_nodes());
  L_ = static_cast<std::uint32_t>(scene.num_locations());
  O_ = static_cast<std::uint32_t>(abs.num_objects());
  words_ = (L_ + 63) / 64;
  const std::size_t NN = std::size_t{N_} * N_;
  auto floyd = [&](double* d) { floyd_warshall(d, N_); };
  auto base = [&](const std::vector<abstraction::CarryEdge>& edges, double* d) {
    for (std::size_t i = 0; i < NN; ++i) d[i] = kInf;
    for (std::uint32_t a = 0; a < N_; ++a) d[a * N_ + a] = 0;
    for (const auto& e : edges) d[e.from * N_ + e.to] = std::min(d[e.from * N_ + e.to], e.weight);
  };
  // Changed weights, per edge of the location graph: a zeroed (or lowered)
  // transition makes the edge cheap, as solved segments should; a raised
  // one makes it dear when nothing lowered it, so that the policy steers
  // around the segments motion planning failed on. (The carry heuristic,
  // a bound, may only take the least.)
  struct Range {
    double lo = kInf, hi = -kInf;
  };
  auto settle = [](double initial, const Range& r) { return r.lo < initial ? r.lo : std::max(initial, r.hi); };
  std::unordered_map<std::size_t, Range> moved;
  p_->weights().for_each_changed([&](const auto& from, const auto& to, double w) {
    if (std::isinf(w)) return;  // removed: absent, not expensive (an inf would read as a dead end)
    if (auto m = abs.moved(from, to)) {
      Range& r = moved[std::size_t{m->first} * N_ + m->second];
      r.lo = std::min(r.lo, w);
      r.hi = std::max(r.hi, w);
    }
  });
  dmove_.assign(NN, kInf);
  base(abs.move_edges(), dmove_.data());
  for (const auto& [k, r] : moved) dmove_[k] = settle(dmove_[k], r);
  floyd(dmove_.data());
  // Carries: one table for every object unless a changed weight concerns it.
  const auto carry_edges = abs.carry_edges();
  std::vector<std::unordered_map<std::size_t, Range>> changed(O_);
  p_->weights().for_each_changed([&](const auto& from, const auto& to, double w) {
    if (std::isinf(w)) return;  // removed: absent, not expensive (an inf would read as a dead end)
    if (auto c = abs.carried(from, to)) {
      Range& r = changed[c->object][std::size_t{c->from} * N_ + c->to];
      r.lo = std::min(r.lo, w);
      r.hi = std::max(r.hi, w);
    }
  });
  carry_.assign(NN, kInf);
  base(carry_edges, carry_.data());
  floyd(carry_.data());
  carry_of_.assign(O_, 0);
  for (std::uint32_t o = 0; o < O_; ++o) {
    if (changed[o].empty()) continue;
    const std::size_t off = carry_.size();
    carry_.resize(off + NN);
    base(carry_edges, carry_.data() + off);
    for (const auto& [k, r] : changed[o]) carry_[off + k] = settle(carry_[off + k], r);
    floyd(carry_.data() + off);
    carry_of_[o] = off;
  }

  // Grasps and places: the two transitions of each, by (object, location).
  std::unordered_map<std::size_t, Range> grasps[2], places[2];
  p_->weights().for_each_changed([&](const auto& from, const auto& to, double w) {
    if (std::isinf(w)) return;  // removed: absent, not expensive (an inf would read as a dead end)
    const auto r = p_->rule(from, to);
    if (!r) return;
    const std::uint32_t e = abs.ee(from);
    if (e >= L_) return;
    std::unordered_map<std::size_t, Range>* table = nullptr;
    std::optional<std::uint32_t> o;
    switch (*r) {
      case abstraction::Rule::MoveGrasp: table = &grasps[0]; o = abs.object_at(from, e); break;
      case abstraction::Rule::GraspHold:
      case abstraction::Rule::NaiveGrasp: table = &grasps[1]; o = abs.holding(to); break;
      case abstraction::Rule::HoldPlace: table = &places[0]; o = abs.holding(from); break;
      case abstraction::Rule::PlaceMove:
      case abstraction::Rule::NaivePlace: table = &places[1]; o = abs.holding(from); break;
      default: return;
    }
    if (!o) return;
    Range& x = (*table)[std::size_t{*o} * L_ + e];
    x.lo = std::min(x.lo, w);
    x.hi = std::max(x.hi, w);
  });
  auto fill = [&](std::vector<double>& out, std::unordered_map<std::size_t, Range>* parts) {
    out.clear();
    if (parts[0].empty() && parts[1].empty()) return;
    out.assign(std::size_t{O_} * L_, 0.0);
    for (int i = 0; i < 2; ++i)
      for (const auto& [k, r] : parts[i]) out[k] += settle(0.0, r);
  };
  fill(grasp_, grasps);
  fill(place_, places);

  order_.resize(std::size_t{N_} * L_);
  for (std::uint32_t a = 0; a < N_; ++a) {
    std::uint32_t* row = &order_[std::size_t{a} * L_];
    for (std::uint32_t l = 0; l < L_; ++l) row[l] = l;
    std::stable_sort(row, row + L_, [&](std::uint32_t x, std::uint32_t y) { return carry_[a * N_ + x] < carry_[a * N_ + y]; });
  }

  // H~: per DFA edge, an empty move and the least carry of each object its
  // cube needs, from the search's initial placements; Dijkstra backwards.
  const std::size_t Q = dfa.num_states();
  const auto v0 = p_->node(p_->initial());
  std::vector<std::uint32_t> start(O_);
  for (std::uint32_t o = 0; o < O_; ++o) {
    const std::uint32_t l = abs.object_location(v0, o);
    start[o] = l == abstraction::kGripper ? abs.ee(v0) : l;
  }
  auto agrees = [&](std::uint32_t o, const automaton::Cube& c, std::uint32_t l) { return task_.allowed(o, c, l); };
  std::vector<std::vector<std::pair<State, double>>> into(Q);
  for (State q = 0; q < Q; ++q) {
    if (dfa.is_sink(q) || dfa.accepting(q)) continue;
    for (const auto& e : dfa.edges(q)) {
      if (e.target == q || dfa.is_sink(e.target)) continue;
      double est = 0;
      for (std::uint32_t o = 0; o < O_ && est < kInf; ++o) {
        if (!task_.needs(o, e.cube)) continue;
        double best = kInf;
        for (std::uint32_t l = 0; l < L_; ++l)
          if (agrees(o, e.cube, l)) best = std::min(best, carry(o, start[o], l));
        double in = kInf;
        for (std::uint32_t a = 0; a < L_; ++a)
          if (a != start[o]) in = std::min(in, move(a, start[o]));
        est += best + (in == kInf ? 0 : in);
      }
      if (est < kInf) into[e.target].emplace_back(q, est);
    }
  }
  // Future areas: per AP the locations where it can hold; a state's area
  // is the union over the edges it can still take (fixpoint).
  std::vector<std::vector<std::uint64_t>> ap_locs(dfa.aps().size(), std::vector<std::uint64_t>(words_, 0));
  for (std::uint32_t o = 0; o < O_; ++o)
    for (std::uint32_t l = 0; l < L_; ++l)
      for (Letter m = p_->mask(o, l); m != 0; m &= m - 1)
        ap_locs[static_cast<std::size_t>(std::countr_zero(m))][l >> 6] |= std::uint64_t{1} << (l & 63);
  future_.assign(Q * words_, 0);
  for (bool grew = true; grew;) {
    grew = false;
    for (State q = 0; q < Q; ++q) {
      if (dfa.is_sink(q) || dfa.accepting(q)) continue;
      std::uint64_t* f = &future_[q * words_];
      for (const auto& e : dfa.edges(q)) {
        if (e.target == q || dfa.is_sink(e.target)) continue;
        const std::uint64_t* g = &future_[std::size_t{e.target} * words_];
        for (std::uint32_t w = 0; w < words_; ++w) {
          std::uint64_t add = g[w];
          for (Letter m = e.cube.value; m != 0; m &= m - 1) add |= ap_locs[static_cast<std::size_t>(std::countr_zero(m))][w];
          if ((f[w] | add) != f[w]) { f[w] |= add; grew = true; }
        }
      }
    }
  }

  H_.assign(Q, kInf);
  using Item = std::pair<double, State>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> pq;
  for (State q = 0; q < Q; ++q)
    if (dfa.accepting(q)) { H_[q] = 0; pq.push({0.0, q}); }
  while (!pq.empty()) {
    auto [d, t] = pq.top();
    pq.pop();
    if (d > H_[t]) continue;
    for (const auto& [q, c] : into[t])
      if (d + c < H_[q]) { H_[q] = d + c; pq.push({H_[q], q}); }
  }

  exits_begin_.assign(Q, -1);
  exits_end_.assign(Q, 0);
  exits_.clear();
  cons_.clear();
  allowed_.clear();
  spots_.clear();
  visited_.assign(Q, 0);
  memo_ = std::make_unique<search::StateRegistry<typename Product<A>::state_type>>();
  memo_vals_.clear();
  for (Sim* m : {&sim_, &trial_, &try_, &best_, &order_try_, &order_best_}) {
    m->pos.assign(O_, 0);
    m->occ.assign(L_, 0);
    m->keep.assign(L_, 0);
  }
}

template <abstraction::Abstraction A>
void RolloutHeuristic<A>::build_exits(State q) const {
  const automaton::Dfa& dfa = p_->dfa();
  exits_begin_[q] = static_cast<std::int64_t>(exits_.size());
  if (!dfa.is_sink(q) && !dfa.accepting(q))
    for (const auto& e : dfa.edges(q)) {
      if (e.target == q || dfa.is_sink(e.target) || H_[e.target] == kInf) continue;
      Exit x{e.target, static_cast<std::uint32_t>(cons_.size()), 0, 0};
      const std::size_t area = allowed_.size();
      allowed_.resize(area + words_, 0);
      bool possible = true;
      for (std::uint32_t o = 0; o < O_ && possible; ++o) {
        if (!task_.constrains(o, e.cube)) continue;
        const bool positive = task_.needs(o, e.cube);
        const std::size_t off = allowed_.size();
        allowed_.resize(off + words_, 0);
        bool any = false;
        for (std::uint32_t l = 0; l < L_; ++l)
          if (task_.allowed(o, e.cube, l)) {
            allowed_[off + (l >> 6)] |= std::uint64_t{1} << (l & 63);
            if (positive) allowed_[area + (l >> 6)] |= std::uint64_t{1} << (l & 63);
            any = true;
          }
        if (positive && !any) possible = false;
        Constraint c{o, positive, static_cast<std::uint32_t>(off)};
        c.spots_begin = static_cast<std::uint32_t>(spots_.size());
        for (std::uint32_t l = 0; l < L_; ++l)
          if (bit(static_cast<std::uint32_t>(off), l)) spots_.push_back(l);
        c.spots_end = static_cast<std::uint32_t>(spots_.size());
        cons_.push_back(c);
      }
      if (!possible) {
        cons_.resize(x.cons_begin);
        allowed_.resize(area);
        continue;
      }
      x.cons_end = static_cast<std::uint32_t>(cons_.size());
      x.area = static_cast<std::uint32_t>(area);
      exits_.push_back(x);
    }
  exits_end_[q] = static_cast<std::uint32_t>(exits_.size());
}

template <abstraction::Abstraction A>
std::uint32_t RolloutHeuristic<A>::drop_spot(const Sim& m, const Exit& e, std::uint32_t o, std::uint32_t from) const {
  // Objects e constrains must be put where e allows them.
  std::uint32_t must = kNone;
  for (std::uint32_t k = e.cons_begin; k < e.cons_end; ++k)
    if (cons_[k].object == o) must = cons_[k].allowed;
  const std::uint64_t* later = &future_[std::size_t{e.target} * words_];
  auto in_later = [&](std::uint32_t l) { return (later[l >> 6] >> (l & 63)) & 1; };
  // A spot of a pending need of e is fine while that need keeps another
  // spot that is free or about to be (its object is pending too).
  auto spare = [&](std::uint32_t l) {
    for (std::uint32_t k = e.cons_begin; k < e.cons_end; ++k) {
      const Constraint& c = cons_[k];
      if (!c.positive || !bit(c.allowed, l)) continue;
      const std::uint32_t p = m.pos[c.object];
      if (p < L_ && bit(c.allowed, p)) continue;   // met already
      bool other = false;
      for (std::uint32_t i = c.spots_begin; i < c.spots_end && !other; ++i) {
        const std::uint32_t x = spots_[i];
        if (x == l || m.keep[x]) continue;
        const std::uint32_t y = m.occ[x];
        if (y == 0) { other = true; continue; }
        for (std::uint32_t j = e.cons_begin; j < e.cons_end && !other; ++j) {
          const Constraint& d = cons_[j];
          other = d.positive && d.object == y - 1 && !bit(d.allowed, x);
        }
      }
      if (!other) return false;
    }
    return true;
  };
  // Ranks: 0 in no need's way, 1 a spare spot of e (no later cube needs
  // it), 2 a spot later cubes need, 3 anything free.
  auto rank = [&](std::uint32_t l) -> int {
    const bool now = bit(e.area, l), then = in_later(l);
    if (!now && !then) return 0;
    if (now && !then && spare(l)) return 1;
    if (!now) return 2;
    return 3;
  };
  std::uint32_t best = kNone;
  int best_rank = 4;
  double bd = kInf;
  const bool shared = carry_of_[o] == 0;
  for (std::uint32_t i = 0; i < L_; ++i) {
    // By increasing distance when the shared carry table applies.
    const std::uint32_t l = shared ? order_[std::size_t{from} * L_ + i] : i;
    if (m.occ[l] != 0 || m.keep[l] || (must != kNone && !bit(must, l))) continue;
    const int r = rank(l);
    const double d = carry(o, from, l);
    if (r < best_rank || (r == best_rank && d < bd)) {
      best = l;
      best_rank = r;
      bd = d;
      if (r == 0 && shared) break;   // nearest of the best rank
    }
  }
  return best;
}

template <abstraction::Abstraction A>
double RolloutHeuristic<A>::place_needs(Sim& m, const Exit& e, std::uint32_t first) const {
  auto pending = [&](const Constraint& c) {
    const std::uint32_t l = m.pos[c.object];
    return c.positive && !(l < L_ && bit(c.allowed, l));
  };
  double cost = 0;
  for (;;) {
    double best = kInf;
    std::uint32_t bk = kNone, bspot = kNone, bdrop = kNone;
    for (std::uint32_t k = e.cons_begin; k < e.cons_end; ++k) {
      const Constraint& c = cons_[k];
      if (!pending(c) || (first != kNone && k != first)) continue;
      const std::uint32_t o = c.object;
      const bool in_hand = m.held == o;
      if (m.held != kNone && !in_hand) continue;   // the object in the gripper goes first
      const std::uint32_t src = in_hand ? m.ee : m.pos[o];
      const double approach = in_hand ? 0 : move(m.ee, src);
      for (std::uint32_t i = c.spots_begin; i < c.spots_end; ++i) {
        const std::uint32_t l = spots_[i];
        if (m.keep[l]) continue;
        const std::uint32_t y = m.occ[l];
        if (y == 0) {
          const double d = approach + carry(o, src, l) + (in_hand ? 0 : grasp(o, src)) + place(o, l);
          if (d < best) { best = d; bk = k; bspot = l; bdrop = kNone; }
          continue;
        }
        // Occupied by an object that will not move on its own: clear it.
        bool moves = false;
        for (std::uint32_t j = e.cons_begin; j < e.cons_end && !moves; ++j)
          moves = cons_[j].object == y - 1 && pending(cons_[j]);
        if (moves || in_hand) continue;
        const std::uint32_t b = drop_spot(m, e, y - 1, l);
        if (b == kNone) continue;
        const double d = move(m.ee, l) + grasp(y - 1, l) + carry(y - 1, l, b) + place(y - 1, b) + move(b, src) +
                         (in_hand ? 0 : grasp(o, src)) + carry(o, src, l) + place(o, l);
        if (d < best) { best = d; bk = k; bspot = l; bdrop = b; }
      }
    }
    first = kNone;
    if (bk == kNone) return cost;   // none left, or none placeable (make_true sees which)
    if (best == kInf) return kInf;
    const std::uint32_t o = cons_[bk].object;
    if (bdrop != kNone) put(m, m.occ[bspot] - 1, bdrop);
    cost += best;
    put(m, o, bspot);
    m.ee = bspot;
    m.keep[bspot] = 1;
  }
}

template <abstraction::Abstraction A>
double RolloutHeuristic<A>::make_true(Sim& m, const Exit& e) const {
  double cost = 0;
  std::fill(m.keep.begin(), m.keep.end(), 0);
  // Needs already met stay where they are.
  for (std::uint32_t k = e.cons_begin; k < e.cons_end; ++k) {
    const Constraint& c = cons_[k];
    const std::uint32_t l = m.pos[c.object];
    if (c.positive && l < L_ && bit(c.allowed, l)) m.keep[l] = 1;
  }
  auto pending = [&](const Constraint& c) {
    const std::uint32_t l = m.pos[c.object];
    return c.positive && !(l < L_ && bit(c.allowed, l));
  };
  // An object in the gripper that no pending need wants: put it down.
  if (m.held != kNone) {
    bool wanted = false;
    for (std::uint32_t k = e.cons_begin; k < e.cons_end; ++k)
      if (cons_[k].object == m.held && pending(cons_[k])) wanted = true;
    if (!wanted) {
      const std::uint32_t b = drop_spot(m, e, m.held, m.ee);
      if (b == kNone) return kStuck;
      cost += carry(m.held, m.ee, b) + place(m.held, b);
      put(m, m.held, b);
      m.ee = b;
    }
  }
  // Pending needs: every choice of the first when there are two or three,
  // the cheapest first after that.
  std::uint32_t npending = 0;
  for (std::uint32_t k = e.cons_begin; k < e.cons_end; ++k) npending += pending(cons_[k]) ? 1 : 0;
  if (npending >= 2 && npending <= 3 && m.held == kNone) {
    double best = kInf;
    for (std::uint32_t k = e.cons_begin; k < e.cons_end; ++k) {
      if (!pending(cons_[k])) continue;
      order_try_.assign(m);
      const double c = place_needs(order_try_, e, k);
      if (c < best) {
        best = c;
        std::swap(order_try_, order_best_);
      }
    }
    if (best == kInf) return kStuck;
    cost += best;
    m.assign(order_best_);
  } else {
    const double c = place_needs(m, e, kNone);
    if (c == kInf) return kStuck;
    cost += c;
  }
  // Still pending (e.g. the object in the gripper has no free spot): stuck.
  for (std::uint32_t k = e.cons_begin; k < e.cons_end; ++k)
    if (pending(cons_[k])) {
      const std::uint32_t o = cons_[k].object;
      if (m.held != o) return kStuck;
      // In the gripper with every spot taken: put it down nearby, then clear.
      const std::uint32_t b = drop_spot(m, e, o, m.ee);
      if (b == kNone) return kStuck;
      cost += carry(o, m.ee, b) + place(o, b);
      put(m, o, b);
      m.ee = b;
      return cost + make_true(m, e);
    }
  // Objects resting where a negative literal forbids.
  for (std::uint32_t k = e.cons_begin; k < e.cons_end; ++k) {
    const Constraint& c = cons_[k];
    const std::uint32_t l = m.pos[c.object];
    if (c.positive || l >= L_ || bit(c.allowed, l)) continue;
    const std::uint32_t b = drop_spot(m, e, c.object, l);
    if (b == kNone) return kStuck;
    cost += move(m.ee, l) + grasp(c.object, l) + carry(c.object, l, b) + place(c.object, b);
    put(m, c.object, b);
    m.ee = b;
  }
  return cost;
}

template <abstraction::Abstraction A>
double RolloutHeuristic<A>::operator()(const typename Product<A>::state_type& s) const {
  const automaton::Dfa& dfa = p_->dfa();
  State q = p_->dfa_state(s);
  if (dfa.accepting(q)) return 0;
  if (H_[q] == kInf) return kInf;   // acceptance unreachable in the DFA
  const A& abs = p_->abstraction();
  const auto v = p_->node(s);
  Sim& m = sim_;
  std::fill(m.occ.begin(), m.occ.end(), 0);
  for (std::uint32_t o = 0; o < O_; ++o) {
    m.pos[o] = abs.object_location(v, o);
    if (m.pos[o] < L_) m.occ[m.pos[o]] = o + 1;
  }
  m.ee = abs.ee(v);
  m.held = abs.holding(v) ? *abs.holding(v) : kNone;
  // The action commits the next step: a GRASP node grasps what is there, a
  // PLACE node puts the held object down (neither has successors otherwise).
  if constexpr (abstraction::is_manipulation_v<A>) {
    const auto act = abs.action(v);
    if (act == abstraction::Action::Grasp) {
      if (m.ee >= L_ || m.occ[m.ee] == 0) return kInf;
      const std::uint32_t y = m.occ[m.ee] - 1;
      m.occ[m.ee] = 0;
      m.pos[y] = abstraction::kGripper;
      m.held = y;
    } else if (act == abstraction::Action::Place) {
      if (m.ee >= L_ || m.occ[m.ee] != 0 || m.held == kNone) return kInf;
      put(m, m.held, m.ee);
    }
  }
  if (exits_begin_[q] < 0) build_exits(q);
  double best = kInf;
  for (auto k = static_cast<std::uint32_t>(exits_begin_[q]); k < exits_end_[q]; ++k) {
    const Exit& e = exits_[k];
    trial_.assign(m);
    const double c = make_true(trial_, e);
    if (c >= best) continue;
    best = std::min(best, c + tail(trial_, e.target));
  }
  return best == kInf ? H_[q] : best;
}

template <abstraction::Abstraction A>
double RolloutHeuristic<A>::tail(Sim& m, State u) const {
  const automaton::Dfa& dfa = p_->dfa();
  if (dfa.accepting(u)) return 0;
  if (memo_->size() >= kMemoLimit) {
    memo_ = std::make_unique<search::StateRegistry<typename Product<A>::state_type>>();
    memo_vals_.clear();
  }
  {
    auto [id, fresh] = memo_->insert(encode(m, u));
    if (!fresh) return memo_vals_[id];
    memo_vals_.push_back(0);   // filled below
  }
  // The greedy chain from (m, u); every (placements, state) on it is
  // memoised with the cost from there.
  chain_.clear();
  chain_cost_.clear();
  chain_.push_back(encode(m, u));
  double rest = 0;
  State q = u;
  path_.clear();
  while (!dfa.accepting(q)) {
    if (exits_begin_[q] < 0) build_exits(q);
    visited_[q] = 1;
    path_.push_back(q);
    double best = kInf, best_cost = 0;
    State next = q;
    for (auto k = static_cast<std::uint32_t>(exits_begin_[q]); k < exits_end_[q]; ++k) {
      const Exit& e = exits_[k];
      if (visited_[e.target]) continue;
      try_.assign(m);
      const double c = make_true(try_, e);
      if (c + H_[e.target] < best) {
        best = c + H_[e.target];
        best_cost = c;
        next = e.target;
        std::swap(try_, best_);
      }
    }
    if (next == q) { rest = H_[q]; break; }   // no way on without revisiting: estimate the rest
    chain_cost_.push_back(best_cost);
    std::swap(m, best_);
    q = next;
    if (!dfa.accepting(q)) chain_.push_back(encode(m, q));
  }
  for (State t : path_) visited_[t] = 0;
  // Suffix sums: the cost from each point of the chain.
  double total = rest;
  for (std::size_t i = chain_.size(); i-- > 0;) {
    if (i < chain_cost_.size()) total += chain_cost_[i];
    auto [id, fresh] = memo_->insert(chain_[i]);
    if (id == search::kNoState) continue;
    if (fresh) memo_vals_.push_back(total);
    else memo_vals_[id] = total;
  }
  return total;
}

}  // namespace ltlmp::product
