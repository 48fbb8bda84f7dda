#pragma once
// The carry heuristic (docs/search.md has the proof that it is consistent,
// hence admissible, for every weight assignment the synergistic layer can
// produce: weights raised above, or set below, their initial values).
//
// Idea: to leave DFA state q along a cube c, every object that c needs at
// some label (a positive literal) must be carried to a location that
// satisfies c's literals on it; carrying costs at least the shortest path in
// that object's *carry graph* (location graph; an edge a->b weighs the least
// weight in force of any transition carrying the object from a to b, never
// more than the initial weight). Grasps, places and empty moves are counted
// as free. Summed over objects (each carry transition moves one object) and
// chained along the DFA: H(t) is the least sum of such per-transition bounds
// from t to acceptance, where the bound of a DFA edge leaving t minimises
// over the positions an object can have when t is entered.
//
//   h(v, q) = 0                                       if q accepts
//           = min over cubes c: q -> t != q of  sum_o need(c, o, pos_o(v)) + H(t)
//             + A(v, q)
//
// pos_o(v) is the object's location, or the end effector's node when held.
// A(v, q) (the approach term, docs/search.md) counts the empty moves to the
// objects that must be grasped: an object resting at l must be grasped when
// no DFA path from q to acceptance is consistent with it staying at l; each
// such object needs its own empty trip to l from another location of
// interest (where the last object was put down), of weight at least d_in(l),
// except that the first trip may start from the end effector's node instead.
// Values are memoised per (q, positions of the objects the DFA mentions, end
// effector, held object).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <ltlmp/abstraction/abstraction.hpp>
#include <ltlmp/product/distances.hpp>
#include <ltlmp/product/product.hpp>
#include <ltlmp/search/state_registry.hpp>

namespace ltlmp::product {

template <abstraction::Abstraction A>
class CarryHeuristic {
 public:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  // Reads the product's weights in force now; build a new one (or refresh())
  // after changing weights. `blocking` adds the blocking penalty (consistent
  // too, docs/search.md; guide.hpp uses it for weighted A* and greedy).
  // `approach` adds the approach term (consistent too, docs/search.md).
  // `capacity` adds the capacity term (admissible, not consistent:
  // docs/search.md, "Capacity"); capacity_active() says whether it found a
  // region to count, in which case an optimal search must reopen states.
  // With several arms the blocking penalty and the capacity term are off: one
  // arm can hold a blocker where it stands while another uses the spot, so
  // no carry out of the region is forced (docs/search.md, "Several arms").
  explicit CarryHeuristic(const Product<A>& p, bool blocking = false, bool approach = true, bool capacity = false)
      : p_(&p),
        blocking_(blocking && p.abstraction().num_arms() == 1),
        approach_(approach),
        capacity_(capacity && p.abstraction().num_arms() == 1) {
    refresh();
  }
  bool capacity_active() const noexcept { return !cap_.empty(); }

  void refresh();
  std::uint64_t weights_version() const noexcept { return version_; }
  // Integral weights give integral values (sums and minima of weights).
  bool integral() const noexcept { return integral_; }

  double operator()(const typename Product<A>::state_type& s) const {
    const auto q = p_->dfa_state(s);
    if (exits_begin_[q] == exits_begin_[q + 1]) return base_[q];   // accepting (0) or dead (inf)
    const auto v = p_->node(s);
    const A& abs = p_->abstraction();
    const std::uint64_t blocked = block_ ? blocked_regions(v) : 0;
    std::uint64_t key = q;
    if (memoise_) {
      for (std::uint32_t o : relevant_) key = key * num_nodes_ + pos(v, o);
      for (unsigned k = 0; k < abs.num_arms(); ++k) {
        const auto held = abs.holding(v, k);
        key = (key * num_nodes_ + abs.ee(v, k)) * (num_objects_ + 1) + (held ? *held + 1 : 0);
      }
      if (block_) key = (key << regions_.size()) | blocked;
      if (const std::size_t i = memo_find(key); i != kNoSlot) return combine(memo_vals_[i], memo_plain_[i], v, q);
    }
    const double* avoid = blocked ? avoiding(blocked) : H_.data();
    // best: with the blocking penalty; plain: without it (what the capacity
    // term adds to, docs/search.md "Capacity").
    double best = kInf, plain = kInf;
    for (std::uint32_t k = exits_begin_[q]; k < exits_begin_[q + 1]; ++k) {
      const Exit& e = exits_[k];
      // The blocking penalty: kappa once the DFA path meets a blocked region.
      const double lead =
          (e.touch & blocked) ? H_[e.target] + kappa_ : std::min(H_[e.target] + kappa_, avoid[e.target]);
      // Neither sum improves once the needs reach this.
      const double enough = cap_.empty() ? best - lead : std::max(best - lead, plain - H_[e.target]);
      double needs = 0;
      for (std::uint32_t j = e.need_begin; j < e.need_end && needs < enough; ++j)
        needs += need_[j].dist[pos(v, need_[j].object)];
      best = std::min(best, lead + needs);
      plain = std::min(plain, H_[e.target] + needs);
    }
    double approach = 0;
    if (approach_ && best < kInf) {
      double sum = 0;
      FirstTrips<A, typename A::node_type> first;
      for (std::uint32_t o : constrained_) {
        const std::uint32_t l = abs.object_location(v, o);
        if (l >= num_locations_ || !must_grasp(o, l, q)) continue;
        sum += d_in_[l];
        first.offer(abs, v, l, d_in_[l], dmove_, num_nodes_);
      }
      approach = sum - first.total(abs);
      best += approach;
      plain += approach;
    }
    // The landmark carries (with the capacity term): every object bound to a
    // region that must still visit it is carried there from where it is.
    // They count carries the chained bound may count too, hence the max.
    if (!cap_.empty() && best < kInf) {
      double lm = 0;
      for (std::uint32_t o : bound_objects_) {
        const std::uint32_t l = abs.object_location(v, o);
        if (l < num_locations_ && cap_of_loc_[l] == bound_to_[o]) continue;
        if (must_visit(o, q)) lm += to_region_[std::size_t{o} * num_nodes_ + pos(v, o)];
      }
      plain = std::max(plain, lm + approach);
    }
    if (memoise_) memo_insert(key, best, plain);
    return combine(best, plain, v, q);
  }

  // One object's carries (the makespan's bound, makespan.hpp): the same
  // chained bound with only object o's needs counted, for each object some
  // cube needs; object_chain() is the largest of them at a state — a lower
  // bound on the carries of one object still to come, which follow one
  // another. enable_object_chains() computes the tables (and refresh()
  // keeps them).
  void enable_object_chains() {
    chains_ = true;
    build_object_chains();
  }
  double object_chain(const typename Product<A>::state_type& s) const {
    const auto q = p_->dfa_state(s);
    if (exits_begin_[q] == exits_begin_[q + 1]) return base_[q];
    const auto v = p_->node(s);
    const std::size_t Q = H_.size();
    double worst = 0;
    for (std::size_t r = 0; r < relevant_.size(); ++r) {
      const std::uint32_t o = relevant_[r];
      const std::uint32_t at = pos(v, o);
      double best = kInf;
      for (std::uint32_t k = exits_begin_[q]; k < exits_begin_[q + 1]; ++k) {
        const Exit& e = exits_[k];
        double need = 0;
        for (std::uint32_t j = e.need_begin; j < e.need_end; ++j)
          if (need_[j].object == o) need = need_[j].dist[at];
        best = std::min(best, chain_[r * Q + e.target] + need);
      }
      worst = std::max(worst, best);
    }
    return worst;
  }

  // H(q): the DFA-level part of the bound (exposed for tests and docs).
  double dfa_bound(automaton::State q) const { return H_[q]; }
  // The capacity term alone at (v, q) (tests and docs).
  double capacity(const typename A::node_type& v, automaton::State q) const {
    return cap_.empty() ? 0.0 : capacity_term(v, q);
  }

 private:
  struct Need {
    std::uint32_t object;
    std::vector<double> dist;   // by position (location-graph node)
    double least = 0;           // the least over the positions the object may have entering the state
  };
  struct Exit {
    automaton::State target;
    std::uint32_t need_begin, need_end;
    std::uint64_t touch = 0;   // regions (bit i: regions_[i]) its cube needs an object in
  };

  // Regions every location of which is occupied by an object no cube needs:
  // the resting object, or else the held one at the end effector's node.
  std::uint64_t blocked_regions(const typename A::node_type& v) const noexcept {
    const A& abs = p_->abstraction();
    std::uint64_t rest = 0, irr = 0;
    for (std::uint32_t o = 0; o < num_objects_; ++o) {
      const std::uint32_t l = abs.object_location(v, o);
      if (l < num_locations_) {
        rest |= std::uint64_t{1} << l;
        if (!is_relevant_[o]) irr |= std::uint64_t{1} << l;
      }
    }
    for (unsigned k = 0; k < abs.num_arms(); ++k)
      if (auto h = abs.holding(v, k); h && !is_relevant_[*h]) {
        const std::uint32_t e = abs.ee(v, k);
        if (e < num_locations_ && !(rest >> e & 1)) irr |= std::uint64_t{1} << e;
      }
    std::uint64_t b = 0;
    for (std::size_t i = 0; i < regions_.size(); ++i)
      if ((regions_[i] & ~irr) == 0) b |= std::uint64_t{1} << i;
    return b;
  }
  // H restricted to DFA paths whose edges touch none of the regions in `blocked`.
  const double* avoiding(std::uint64_t blocked) const {
    for (const auto& [m, h] : avoid_cache_)
      if (m == blocked) return h.data();
    std::vector<double> h(H_.size(), kInf);
    for (std::size_t q = 0; q < h.size(); ++q)
      if (p_->dfa().accepting(static_cast<automaton::State>(q))) h[q] = 0;
    for (bool changed = true; changed;) {
      changed = false;
      for (const auto& de : dfa_edges_)
        if (!(de.touch & blocked) && h[de.target] + de.bound < h[de.from]) {
          h[de.from] = h[de.target] + de.bound;
          changed = true;
        }
    }
    avoid_cache_.emplace_back(blocked, std::move(h));
    return avoid_cache_.back().second.data();
  }

  // The capacity term: per region r of cap_, kappa_r times the departures
  // the region's occupancy forces, max(0, resting + arriving - spots), where
  // `resting` counts the objects at r that are bound to r or need no region
  // at all, and `arriving` the objects bound to r that must visit it from q
  // and rest elsewhere (docs/search.md, "Capacity").
  double capacity_term(const typename A::node_type& v, automaton::State q) const noexcept {
    const A& abs = p_->abstraction();
    std::array<std::int32_t, kMaxCapRegions> count{};
    for (std::uint32_t o = 0; o < num_objects_; ++o) {
      const std::uint32_t l = abs.object_location(v, o);
      const std::int32_t r = l < num_locations_ ? cap_of_loc_[l] : -1;
      const std::int32_t b = bound_to_[o];
      if (r >= 0 && (b == kFree || b == r)) ++count[static_cast<std::size_t>(r)];
      else if (b >= 0 && must_visit(o, q)) ++count[static_cast<std::size_t>(b)];
    }
    double sum = 0;
    for (std::size_t r = 0; r < cap_.size(); ++r)
      if (count[r] > cap_[r].size) sum += cap_[r].kappa * (count[r] - cap_[r].size);
    return sum;
  }
  // The bound with the blocking penalty, or the one without it plus the
  // capacity term, whichever is larger: both count a blocker's carry, so
  // they do not add up.
  double combine(double best, double plain, const typename A::node_type& v, automaton::State q) const noexcept {
    if (cap_.empty() || best == kInf) return best;
    return std::max(best, plain + capacity_term(v, q));
  }
  bool must_visit(std::uint32_t o, automaton::State q) const noexcept {
    const std::uint64_t* row = &visit_[std::size_t{visit_index_[o]} * must_words_];
    return (row[q >> 6] >> (q & 63)) & 1;
  }

  std::uint32_t pos(const typename A::node_type& v, std::uint32_t o) const noexcept {
    return p_->abstraction().object_node(v, o);
  }

  static constexpr std::size_t kNoSlot = ~std::size_t{0};
  std::size_t memo_find(std::uint64_t key) const {
    const std::size_t mask = memo_keys_.size() - 1;
    for (std::size_t i = search::mix_hash(key) & mask;; i = (i + 1) & mask) {
      if (memo_keys_[i] == key) return i;
      if (memo_keys_[i] == kEmpty) return kNoSlot;
    }
  }
  void memo_insert(std::uint64_t key, double val, double plain) const {
    if ((memo_size_ + 1) * 2 > memo_keys_.size()) {
      std::vector<std::uint64_t> keys(memo_keys_.size() * 2, kEmpty);
      std::vector<double> vals(keys.size()), plains(keys.size());
      const std::size_t mask = keys.size() - 1;
      for (std::size_t i = 0; i < memo_keys_.size(); ++i)
        if (memo_keys_[i] != kEmpty) {
          std::size_t j = search::mix_hash(memo_keys_[i]) & mask;
          while (keys[j] != kEmpty) j = (j + 1) & mask;
          keys[j] = memo_keys_[i];
          vals[j] = memo_vals_[i];
          plains[j] = memo_plain_[i];
        }
      memo_keys_.swap(keys);
      memo_vals_.swap(vals);
      memo_plain_.swap(plains);
    }
    const std::size_t mask = memo_keys_.size() - 1;
    std::size_t i = search::mix_hash(key) & mask;
    while (memo_keys_[i] != kEmpty) i = (i + 1) & mask;
    memo_keys_[i] = key;
    memo_vals_[i] = val;
    memo_plain_[i] = plain;
    ++memo_size_;
  }

  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  // Each DFA state's entering edges (from another state, not the sink).
  using Into = std::vector<std::vector<std::pair<automaton::State, const automaton::Cube*>>>;
  static Into edges_into(const automaton::Dfa& dfa) {
    Into into(dfa.num_states());
    for (automaton::State q = 0; q < dfa.num_states(); ++q)
      if (!dfa.is_sink(q))
        for (const auto& e : dfa.edges(q))
          if (e.target != q && !dfa.is_sink(e.target)) into[e.target].emplace_back(q, &e.cube);
    return into;
  }
  // ok[q]: acceptance is reachable from q along edges whose cubes `keep`
  // (backward search from the accepting states). The landmark tables are
  // the states where it is not.
  template <class Keep>
  static void reach_acceptance(const automaton::Dfa& dfa, const Into& into, Keep&& keep, std::vector<bool>& ok,
                               std::vector<automaton::State>& stack) {
    std::fill(ok.begin(), ok.end(), false);
    stack.clear();
    for (automaton::State q = 0; q < dfa.num_states(); ++q)
      if (dfa.accepting(q)) { ok[q] = true; stack.push_back(q); }
    while (!stack.empty()) {
      const automaton::State t = stack.back();
      stack.pop_back();
      for (const auto& [q, cube] : into[t])
        if (!ok[q] && keep(*cube)) { ok[q] = true; stack.push_back(q); }
    }
  }
  const Product<A>* p_;
  bool blocking_ = false;
  bool approach_ = true;
  std::uint64_t version_ = 0;
  std::uint32_t num_nodes_ = 0;
  bool integral_ = true;
  bool memoise_ = true;                     // false when the key would not fit a word
  std::vector<std::uint32_t> relevant_;     // objects some cube needs somewhere
  std::vector<bool> is_relevant_;
  std::uint32_t num_locations_ = 0, num_objects_ = 0;
  // Blocking: location sets S(c, o) as bitsets, the least weight of carrying
  // an object no cube needs out of one of their locations, whether in use.
  std::vector<std::uint64_t> regions_;
  double kappa_ = 0;
  bool block_ = false;
  struct DfaEdge {
    automaton::State from, target;
    double bound;
    std::uint64_t touch;
  };
  std::vector<DfaEdge> dfa_edges_;
  mutable std::vector<std::pair<std::uint64_t, std::vector<double>>> avoid_cache_;
  std::vector<double> base_;                // per DFA state when it has no exit: 0 or inf
  std::vector<double> H_;
  bool chains_ = false;
  std::vector<double> chain_;               // [relevant index * |Q| + q]: H with one object's needs
  void build_object_chains();
  std::vector<std::uint32_t> exits_begin_;
  std::vector<Exit> exits_;
  std::vector<Need> need_;
  // The approach term: objects some cube constrains; for each of them and
  // each location, a bitset over DFA states (bit q: no DFA path from q to
  // acceptance keeps the object resting there); empty-move distances.
  std::vector<std::uint32_t> constrained_;
  std::vector<std::uint32_t> must_index_;   // by object: row block in must_, or ~0
  std::vector<std::uint64_t> must_;
  std::size_t must_words_ = 0;
  std::vector<double> dmove_;               // all pairs of nodes, least empty-move weight
  std::vector<double> d_in_;                // by location: least dmove_ from another location of interest
  bool must_grasp(std::uint32_t o, std::uint32_t l, automaton::State q) const noexcept {
    const std::uint64_t* row = &must_[(std::size_t{must_index_[o]} * num_locations_ + l) * must_words_];
    return (row[q >> 6] >> (q & 63)) & 1;
  }
  // The capacity term's tables.
  static constexpr std::size_t kMaxCapRegions = 16;
  static constexpr std::int32_t kFree = -2;   // bound_to_: needs no region, counts at every one
  struct CapRegion {
    std::int32_t size;   // spots
    double kappa;        // least uncounted carry weight of a departure
  };
  bool capacity_ = false;
  std::vector<CapRegion> cap_;
  std::vector<std::int32_t> cap_of_loc_;     // by location: index in cap_, or -1
  std::vector<std::int32_t> bound_to_;       // by object: cap_ index, kFree, or -1 (counts nowhere)
  std::vector<std::uint32_t> visit_index_;   // by bound object: row in visit_
  std::vector<std::uint64_t> visit_;         // bit q: every accepting path from q has the object in its region
  std::vector<std::uint32_t> bound_objects_; // objects with bound_to_ >= 0
  std::vector<double> to_region_;            // by (bound object, node): carry distance into its region
  void build_capacity(const std::vector<std::vector<double>>& d, const std::vector<Letter>& obits);
  mutable std::vector<std::uint64_t> memo_keys_;
  mutable std::vector<double> memo_vals_;
  mutable std::vector<double> memo_plain_;   // the bound without the blocking penalty
  mutable std::size_t memo_size_ = 0;
};

template <abstraction::Abstraction A>
void CarryHeuristic<A>::refresh() {
  const A& abs = p_->abstraction();
  const automaton::Dfa& dfa = p_->dfa();
  const auto& scene = abs.scenario();
  version_ = p_->weights().version();
  integral_ = p_->weights().integral();
  const auto N = static_cast<std::uint32_t>(scene.num_nodes());
  const auto L = static_cast<std::uint32_t>(scene.num_locations());
  const auto O = static_cast<std::uint32_t>(abs.num_objects());
  num_nodes_ = N;
  num_locations_ = L;
  num_objects_ = O;

  // Carry graphs, empty moves and d_in (distances.hpp).
  MoveTables tables = move_tables(*p_);
  std::vector<std::vector<double>>& d = tables.carry;
  dmove_ = std::move(tables.move);
  d_in_ = std::move(tables.d_in);

  // Object o's part of a cube: care/value restricted to o's propositions.
  auto obj_bits = [&](std::uint32_t o) {
    Letter m = 0;
    for (std::uint32_t l = 0; l < L; ++l) m |= p_->mask(o, l);
    return m;
  };
  std::vector<Letter> obits(O);
  for (std::uint32_t o = 0; o < O; ++o) obits[o] = obj_bits(o);
  auto allowed = [&](std::uint32_t o, const automaton::Cube& c, std::uint32_t l) {
    return (p_->mask(o, l) & c.care & obits[o]) == (c.value & obits[o]);
  };

  const std::size_t Q = dfa.num_states();
  // Positions an object can have when a state is entered: all, or those
  // allowed by an incoming cube that needs the object somewhere.
  std::vector<std::vector<std::vector<bool>>> enter(Q, std::vector<std::vector<bool>>(O, std::vector<bool>(N, false)));
  std::vector<bool> enter_any(Q * O, false);
  for (std::uint32_t o = 0; o < O; ++o) enter_any[dfa.initial() * O + o] = true;
  for (automaton::State q = 0; q < Q; ++q)
    for (const auto& e : dfa.edges(static_cast<automaton::State>(q))) {
      if (e.target == q || dfa.is_sink(e.target)) continue;
      for (std::uint32_t o = 0; o < O; ++o) {
        if ((e.cube.value & obits[o]) == 0) { enter_any[e.target * O + o] = true; continue; }
        for (std::uint32_t l = 0; l < L; ++l)
          if (allowed(o, e.cube, l)) enter[e.target][o][l] = true;
      }
    }

  relevant_.clear();
  regions_.clear();
  dfa_edges_.clear();
  avoid_cache_.clear();
  bool regions_fit = L <= 64;
  auto region_of = [&](std::uint64_t bits) -> std::uint64_t {
    for (std::size_t i = 0; i < regions_.size(); ++i)
      if (regions_[i] == bits) return std::uint64_t{1} << i;
    if (regions_.size() == 64) { regions_fit = false; return 0; }
    regions_.push_back(bits);
    return std::uint64_t{1} << (regions_.size() - 1);
  };
  need_.clear();
  exits_.clear();
  exits_begin_.assign(1, 0);
  base_.assign(Q, kInf);
  std::vector<std::vector<std::pair<automaton::State, double>>> dfa_edges(Q);   // q -> (t, bound)
  std::vector<bool> is_relevant(O, false);
  for (automaton::State q = 0; q < Q; ++q) {
    if (dfa.accepting(q)) { base_[q] = 0; exits_begin_.push_back(static_cast<std::uint32_t>(exits_.size())); continue; }
    if (!dfa.is_sink(q))
      for (const auto& e : dfa.edges(q)) {
        if (e.target == q || dfa.is_sink(e.target)) continue;
        Exit x{e.target, static_cast<std::uint32_t>(need_.size()), 0};
        bool possible = true;
        double bound = 0;
        for (std::uint32_t o = 0; o < O && possible; ++o) {
          if ((e.cube.value & obits[o]) == 0) continue;   // no positive literal: grasping is free
          Need nd{o, std::vector<double>(N, kInf)};
          bool any = false;
          std::uint64_t bits = 0;
          for (std::uint32_t l = 0; l < L && regions_fit; ++l)
            if (allowed(o, e.cube, l)) bits |= std::uint64_t{1} << l;
          for (std::uint32_t a = 0; a < N; ++a)
            for (std::uint32_t l = 0; l < L; ++l)
              if (allowed(o, e.cube, l)) { nd.dist[a] = std::min(nd.dist[a], d[o][a * N + l]); any = true; }
          if (!any) { possible = false; break; }
          double m = kInf;
          for (std::uint32_t a = 0; a < N; ++a)
            if (enter_any[q * O + o] || (a < L && enter[q][o][a])) m = std::min(m, nd.dist[a]);
          bound += m;
          nd.least = m;
          if (regions_fit) x.touch |= region_of(bits);
          is_relevant[o] = true;
          need_.push_back(std::move(nd));
        }
        if (!possible) { need_.resize(x.need_begin); continue; }
        x.need_end = static_cast<std::uint32_t>(need_.size());

        exits_.push_back(x);
        dfa_edges[q].emplace_back(e.target, bound);
        dfa_edges_.push_back({q, e.target, bound, x.touch});
      }
    exits_begin_.push_back(static_cast<std::uint32_t>(exits_.size()));
  }
  for (std::uint32_t o = 0; o < O; ++o)
    if (is_relevant[o]) relevant_.push_back(o);
  is_relevant_ = is_relevant;

  // Must-grasp tables: for object o resting at l, the DFA states from which
  // acceptance is reachable along edges whose cubes agree with o at l
  // (backward search); the others are where o must be grasped.
  constrained_.clear();
  must_index_.assign(O, ~std::uint32_t{0});
  must_.clear();
  must_words_ = (Q + 63) / 64;
  if (approach_) {
    const Into into = edges_into(dfa);
    std::vector<automaton::State> stack;
    std::vector<bool> ok(Q);
    for (std::uint32_t o = 0; o < O; ++o) {
      bool constrained = false;
      for (automaton::State q = 0; q < Q && !constrained; ++q)
        for (const auto& e : dfa.edges(q))
          if (e.cube.care & obits[o]) { constrained = true; break; }
      if (!constrained) continue;
      must_index_[o] = static_cast<std::uint32_t>(constrained_.size());
      constrained_.push_back(o);
      is_relevant_[o] = true;
      for (std::uint32_t l = 0; l < L; ++l) {
        reach_acceptance(dfa, into, [&](const automaton::Cube& c) { return allowed(o, c, l); }, ok, stack);
        const std::size_t base = must_.size();
        must_.resize(base + must_words_, 0);
        for (automaton::State q = 0; q < Q; ++q)
          if (!ok[q]) must_[base + (q >> 6)] |= std::uint64_t{1} << (q & 63);
      }
    }
    relevant_.clear();
    for (std::uint32_t o = 0; o < O; ++o)
      if (is_relevant_[o]) relevant_.push_back(o);
  }
  // kappa: the least weight of carrying an object no cube needs one step out
  // of a location of some region (docs/search.md, "Blocking").
  std::uint64_t all_regions = 0;
  for (std::uint64_t r : regions_) all_regions |= r;
  kappa_ = kInf;
  for (std::uint32_t o = 0; o < O; ++o) {
    if (is_relevant[o]) continue;
    for (std::uint32_t a = 0; a < L; ++a)
      if (all_regions >> a & 1)
        for (std::uint32_t b = 0; b < N; ++b)
          if (b != a) kappa_ = std::min(kappa_, d[o][a * N + b]);
  }
  block_ = blocking_ && regions_fit && !regions_.empty() && kappa_ > 0 && kappa_ < kInf;
  if (!block_) kappa_ = 0;
  cap_.clear();
  if (capacity_) build_capacity(d, obits);
  double key_space = static_cast<double>(Q);
  for (unsigned k = 0; k < abs.num_arms(); ++k) key_space *= static_cast<double>(N) * (O + 1);
  for (std::size_t i = 0; i < relevant_.size(); ++i) key_space *= N;
  if (block_) key_space *= std::ldexp(1.0, static_cast<int>(regions_.size()));
  memoise_ = key_space < 1e18;

  // H: least bound to acceptance over the DFA (Bellman-Ford; DFAs are small).
  H_.assign(Q, kInf);
  for (automaton::State q = 0; q < Q; ++q)
    if (dfa.accepting(q)) H_[q] = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (automaton::State q = 0; q < Q; ++q)
      for (const auto& [t, b] : dfa_edges[q])
        if (H_[t] + b < H_[q]) { H_[q] = H_[t] + b; changed = true; }
  }
  memo_keys_.assign(1024, kEmpty);
  memo_vals_.assign(1024, 0.0);
  memo_plain_.assign(1024, 0.0);
  memo_size_ = 0;
  if (chains_) build_object_chains();
}

template <abstraction::Abstraction A>
void CarryHeuristic<A>::build_object_chains() {
  // Bellman-Ford per object over the exits, as H_ over all needs.
  const std::size_t Q = H_.size();
  const automaton::Dfa& dfa = p_->dfa();
  chain_.assign(relevant_.size() * Q, kInf);
  for (std::size_t r = 0; r < relevant_.size(); ++r) {
    const std::uint32_t o = relevant_[r];
    double* h = &chain_[r * Q];
    for (automaton::State q = 0; q < Q; ++q)
      if (dfa.accepting(q)) h[q] = 0;
    for (bool changed = true; changed;) {
      changed = false;
      for (automaton::State q = 0; q < Q; ++q)
        for (std::uint32_t k = exits_begin_[q]; k < exits_begin_[q + 1]; ++k) {
          const Exit& e = exits_[k];
          double b = 0;
          for (std::uint32_t j = e.need_begin; j < e.need_end; ++j)
            if (need_[j].object == o) b = need_[j].least;
          if (h[e.target] + b < h[q]) { h[q] = h[e.target] + b; changed = true; }
        }
    }
  }
}

template <abstraction::Abstraction A>
void CarryHeuristic<A>::build_capacity(const std::vector<std::vector<double>>& d, const std::vector<Letter>& obits) {
  const automaton::Dfa& dfa = p_->dfa();
  const auto Q = static_cast<automaton::State>(dfa.num_states());
  const std::uint32_t L = num_locations_, N = num_nodes_, O = num_objects_;
  auto allowed = [&](std::uint32_t o, const automaton::Cube& c, Letter m) {
    return (m & c.care & obits[o]) == (c.value & obits[o]);
  };
  // An object is bound to a region when every cube with a positive literal
  // on it allows exactly that set of locations; free when no cube has one.
  std::vector<std::vector<bool>> region(O);   // by object: its one region, if bound
  std::vector<int> kind(O, 0);                // 0 free, 1 bound, 2 neither
  for (automaton::State q = 0; q < Q; ++q) {
    if (dfa.is_sink(q)) continue;
    for (const auto& e : dfa.edges(q)) {
      if (dfa.is_sink(e.target)) continue;
      for (std::uint32_t o = 0; o < O; ++o) {
        if ((e.cube.value & obits[o]) == 0 || kind[o] == 2) continue;
        std::vector<bool> s(L);
        for (std::uint32_t l = 0; l < L; ++l) s[l] = allowed(o, e.cube, p_->mask(o, l));
        if (kind[o] == 0) { kind[o] = 1; region[o] = std::move(s); }
        else if (region[o] != s) kind[o] = 2;
      }
    }
  }
  // Pairwise disjoint regions, first come first kept.
  std::vector<std::vector<bool>> regs;
  cap_of_loc_.assign(L, -1);
  bound_to_.assign(O, -1);
  for (std::uint32_t o = 0; o < O; ++o) {
    if (kind[o] == 0) { bound_to_[o] = kFree; continue; }
    if (kind[o] != 1) continue;
    std::int32_t idx = -1;
    for (std::size_t i = 0; i < regs.size(); ++i)
      if (regs[i] == region[o]) idx = static_cast<std::int32_t>(i);
    if (idx < 0) {
      bool disjoint = regs.size() < kMaxCapRegions;
      for (std::uint32_t l = 0; l < L && disjoint; ++l)
        if (region[o][l] && cap_of_loc_[l] >= 0) disjoint = false;
      if (!disjoint) continue;
      idx = static_cast<std::int32_t>(regs.size());
      regs.push_back(region[o]);
      for (std::uint32_t l = 0; l < L; ++l)
        if (region[o][l]) cap_of_loc_[l] = idx;
    }
    bound_to_[o] = idx;
  }
  // A bound object counts only where its carry distances are symmetric
  // (always under the initial weights): then a carry x -> y raises its
  // distance to r by at most d(y, x) = d(x, y), its weight. A changed
  // weight can make one direction cheaper; such an object counts nowhere.
  for (std::uint32_t o = 0; o < O; ++o) {
    if (bound_to_[o] < 0) continue;
    bool symmetric = true;
    for (std::uint32_t x = 0; x < N && symmetric; ++x)
      for (std::uint32_t y = x + 1; y < N && symmetric; ++y) symmetric = d[o][x * N + y] == d[o][y * N + x];
    if (!symmetric) bound_to_[o] = -1;
  }
  // kappa_r: the least weight, under the weights in force, that a departure
  // from r (grasped at r, next put down elsewhere) leaves to no other term:
  // for an object with no region its whole carry, min d(a, b) over a in r
  // and b outside it; for one bound to r the carries that move it away from
  // r, at least min over b outside r of d(b, r).
  std::vector<CapRegion> cap(regs.size(), CapRegion{0, kInf});
  for (std::size_t r = 0; r < regs.size(); ++r)
    for (std::uint32_t l = 0; l < L; ++l) cap[r].size += regs[r][l] ? 1 : 0;
  for (std::uint32_t o = 0; o < O; ++o) {
    const std::int32_t b = bound_to_[o];
    if (b == -1) continue;
    for (std::size_t r = 0; r < regs.size(); ++r) {
      if (b != kFree && b != static_cast<std::int32_t>(r)) continue;
      double k = kInf;
      for (std::uint32_t x = 0; x < L; ++x) {
        if (regs[r][x]) continue;
        for (std::uint32_t a = 0; a < L; ++a)
          if (regs[r][a]) k = std::min(k, b == kFree ? d[o][a * N + x] : d[o][x * N + a]);
      }
      cap[r].kappa = std::min(cap[r].kappa, k);
    }
  }
  // Must-visit tables for the bound objects: backward search from the
  // accepting states over edges a letter with the object outside its region
  // (elsewhere, or held: no proposition of it true) can take.
  const Into into = edges_into(dfa);
  visit_index_.assign(O, 0);
  visit_.clear();
  std::vector<bool> ok(Q);
  std::vector<automaton::State> stack;
  for (std::uint32_t o = 0; o < O; ++o) {
    if (bound_to_[o] < 0) continue;
    const auto& reg = regs[static_cast<std::size_t>(bound_to_[o])];
    auto outside = [&](const automaton::Cube& c) {
      if (allowed(o, c, 0)) return true;
      for (std::uint32_t l = 0; l < L; ++l)
        if (!reg[l] && allowed(o, c, p_->mask(o, l))) return true;
      return false;
    };
    reach_acceptance(dfa, into, outside, ok, stack);
    visit_index_[o] = static_cast<std::uint32_t>(visit_.size() / must_words_);
    visit_.resize(visit_.size() + must_words_, 0);
    for (automaton::State q = 0; q < Q; ++q)
      if (!ok[q]) visit_[visit_index_[o] * must_words_ + (q >> 6)] |= std::uint64_t{1} << (q & 63);
  }
  // Regions whose departures cost nothing uncounted, or cannot happen, are
  // left out (their objects count nowhere).
  std::vector<std::int32_t> renum(cap.size(), -1);
  for (std::size_t r = 0; r < cap.size(); ++r)
    if (cap[r].kappa > 0 && cap[r].kappa < kInf) {
      renum[r] = static_cast<std::int32_t>(cap_.size());
      cap_.push_back(cap[r]);
    }
  for (auto& c : cap_of_loc_)
    if (c >= 0) c = renum[static_cast<std::size_t>(c)];
  for (auto& b : bound_to_)
    if (b >= 0) b = renum[static_cast<std::size_t>(b)];
  bound_objects_.clear();
  to_region_.assign(std::size_t{O} * N, kInf);
  for (std::uint32_t o = 0; o < O && !cap_.empty(); ++o) {
    if (bound_to_[o] < 0) continue;
    bound_objects_.push_back(o);
    for (std::uint32_t x = 0; x < N; ++x)
      for (std::uint32_t a = 0; a < L; ++a)
        if (cap_of_loc_[a] == bound_to_[o]) to_region_[std::size_t{o} * N + x] = std::min(to_region_[std::size_t{o} * N + x], d[o][x * N + a]);
  }
  if (cap_.empty()) {
    cap_of_loc_.clear();
    bound_to_.clear();
    to_region_.clear();
  }
}

}  // namespace ltlmp::product
