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
#include <ltlmp/product/task_tables.hpp>
#include <ltlmp/search/state_registry.hpp>

namespace ltlmp::product {
namespace detail {

// CarryHeuristic's tables and what builds them from the task (TaskTables)
// and the distances under the weights in force (MoveTables): everything
// but reading a product node, so that it is compiled once
// (src/carry_tables.cpp) rather than for every abstraction and node width.
class CarryCore {
 public:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  bool capacity_active() const noexcept { return !cap_.empty(); }
  std::uint64_t weights_version() const noexcept { return version_; }
  // Integral weights give integral values (sums and minima of weights).
  bool integral() const noexcept { return integral_; }
  // H(q): the DFA-level part of the bound (exposed for tests and docs).
  double dfa_bound(automaton::State q) const { return H_[q]; }

 protected:
  CarryCore(bool blocking, bool approach, bool capacity) noexcept
      : blocking_(blocking), approach_(approach), capacity_(capacity) {}
  // Every table, from the task, the distances and the number of arms;
  // `version` and `integral` are the weights'.
  void rebuild(const TaskTables& task, MoveTables tables, unsigned arms, std::uint64_t version, bool integral_weights);
  // One object's chained bounds (object_chain, the makespan's).
  void build_object_chains();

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

  // H restricted to DFA paths whose edges touch none of the regions in `blocked`.
  const double* avoiding(std::uint64_t blocked) const;
  bool must_visit(std::uint32_t o, automaton::State q) const noexcept {
    const std::uint64_t* row = &visit_[std::size_t{visit_index_[o]} * must_words_];
    return (row[q >> 6] >> (q & 63)) & 1;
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
  const automaton::Dfa* dfa_ = nullptr;    // the task's (the product's), kept by rebuild()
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
  void build_capacity(const std::vector<std::vector<double>>& d, const TaskTables& task);
  mutable std::vector<std::uint64_t> memo_keys_;
  mutable std::vector<double> memo_vals_;
  mutable std::vector<double> memo_plain_;   // the bound without the blocking penalty
  mutable std::size_t memo_size_ = 0;
};

}  // namespace detail

template <abstraction::Abstraction A>
class CarryHeuristic : public detail::CarryCore {
 public:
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
      : CarryCore(blocking && p.abstraction().num_arms() == 1, approach,
                  capacity && p.abstraction().num_arms() == 1),
        p_(&p) {
    refresh();
  }

  void refresh() {
    rebuild(task_tables(*p_), move_tables(*p_), p_->abstraction().num_arms(), p_->weights().version(),
            p_->weights().integral());
  }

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

  // The capacity term alone at (v, q) (tests and docs).
  double capacity(const typename A::node_type& v, automaton::State q) const {
    return cap_.empty() ? 0.0 : capacity_term(v, q);
  }

 private:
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

  std::uint32_t pos(const typename A::node_type& v, std::uint32_t o) const noexcept {
    return p_->abstraction().object_node(v, o);
  }

  const Product<A>* p_;
};

}  // namespace ltlmp::product
