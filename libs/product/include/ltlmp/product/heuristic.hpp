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
  explicit CarryHeuristic(const Product<A>& p, bool blocking = false, bool approach = true)
      : p_(&p), blocking_(blocking), approach_(approach) {
    refresh();
  }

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
    const std::uint32_t ee = abs.ee(v);
    const auto held = abs.holding(v);
    std::uint64_t key = q;
    if (memoise_) {
      for (std::uint32_t o : relevant_) key = key * num_nodes_ + pos(v, o);
      key = (key * num_nodes_ + ee) * (num_objects_ + 1) + (held ? *held + 1 : 0);
      if (block_) key = (key << regions_.size()) | blocked;
      if (double* hit = memo_find(key)) return *hit;
    }
    const double* avoid = blocked ? avoiding(blocked) : H_.data();
    double best = kInf;
    for (std::uint32_t k = exits_begin_[q]; k < exits_begin_[q + 1]; ++k) {
      const Exit& e = exits_[k];
      // The blocking penalty: kappa once the DFA path meets a blocked region.
      double sum = (e.touch & blocked) ? H_[e.target] + kappa_ : std::min(H_[e.target] + kappa_, avoid[e.target]);
      for (std::uint32_t j = e.need_begin; j < e.need_end && sum < best; ++j)
        sum += need_[j].dist[pos(v, need_[j].object)];
      best = std::min(best, sum);
    }
    if (approach_ && best < kInf) {
      double sum = 0, first = 0;
      for (std::uint32_t o : constrained_) {
        const std::uint32_t l = abs.object_location(v, o);
        if (l >= num_locations_ || !must_grasp(o, l, q)) continue;
        sum += d_in_[l];
        if (!held) first = std::max(first, d_in_[l] - dmove_[ee * num_nodes_ + l]);
      }
      best += sum - first;
    }
    if (memoise_) memo_insert(key, best);
    return best;
  }

  // H(q): the DFA-level part of the bound (exposed for tests and docs).
  double dfa_bound(automaton::State q) const { return H_[q]; }

 private:
  struct Need {
    std::uint32_t object;
    std::vector<double> dist;   // by position (location-graph node)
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
    if (auto h = abs.holding(v); h && !is_relevant_[*h]) {
      const std::uint32_t e = abs.ee(v);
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

  std::uint32_t pos(const typename A::node_type& v, std::uint32_t o) const noexcept {
    const std::uint32_t l = p_->abstraction().object_location(v, o);
    return l == abstraction::kGripper ? p_->abstraction().ee(v) : l;
  }

  double* memo_find(std::uint64_t key) const {
    const std::size_t mask = memo_keys_.size() - 1;
    for (std::size_t i = search::mix_hash(key) & mask;; i = (i + 1) & mask) {
      if (memo_keys_[i] == key) return &memo_vals_[i];
      if (memo_keys_[i] == kEmpty) return nullptr;
    }
  }
  void memo_insert(std::uint64_t key, double val) const {
    if ((memo_size_ + 1) * 2 > memo_keys_.size()) {
      std::vector<std::uint64_t> keys(memo_keys_.size() * 2, kEmpty);
      std::vector<double> vals(keys.size());
      const std::size_t mask = keys.size() - 1;
      for (std::size_t i = 0; i < memo_keys_.size(); ++i)
        if (memo_keys_[i] != kEmpty) {
          std::size_t j = search::mix_hash(memo_keys_[i]) & mask;
          while (keys[j] != kEmpty) j = (j + 1) & mask;
          keys[j] = memo_keys_[i];
          vals[j] = memo_vals_[i];
        }
      memo_keys_.swap(keys);
      memo_vals_.swap(vals);
    }
    const std::size_t mask = memo_keys_.size() - 1;
    std::size_t i = search::mix_hash(key) & mask;
    while (memo_keys_[i] != kEmpty) i = (i + 1) & mask;
    memo_keys_[i] = key;
    memo_vals_[i] = val;
    ++memo_size_;
  }

  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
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
  mutable std::vector<std::uint64_t> memo_keys_;
  mutable std::vector<double> memo_vals_;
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
    std::vector<std::vector<std::pair<automaton::State, const automaton::Cube*>>> into(Q);
    for (automaton::State q = 0; q < Q; ++q)
      if (!dfa.is_sink(q))
        for (const auto& e : dfa.edges(q))
          if (e.target != q && !dfa.is_sink(e.target)) into[e.target].emplace_back(q, &e.cube);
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
        std::fill(ok.begin(), ok.end(), false);
        stack.clear();
        for (automaton::State q = 0; q < Q; ++q)
          if (dfa.accepting(q)) { ok[q] = true; stack.push_back(q); }
        while (!stack.empty()) {
          const automaton::State t = stack.back();
          stack.pop_back();
          for (const auto& [q, cube] : into[t])
            if (!ok[q] && allowed(o, *cube, l)) { ok[q] = true; stack.push_back(q); }
        }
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
  double key_space = static_cast<double>(Q) * N * (O + 1);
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
  memo_size_ = 0;
}

}  // namespace ltlmp::product
