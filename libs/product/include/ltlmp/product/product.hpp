#pragma once
// The on-the-fly product of an abstraction with the task's DFA (thesis
// Sec. 3.3.3). A product state is the abstraction's packed node with the DFA
// state in a field after the node's own (packing.hpp: the bits above the
// node in a single word; the state type is the node type). An edge reads a new letter only when the labelling changes
// (contracts §2): the letter of a node is the OR of one precomputed mask per
// resting object, and it is compared with the parent's. Successors whose DFA
// state is the rejecting sink are pruned. Edge costs are the abstraction
// transitions' weights in force (weights.hpp). GRASP and PLACE of an object
// at a location may be forbidden (the motion layer found no collision-free
// pre-image there): those transitions are left out.

#include <algorithm>
#include <bit>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <ltlmp/abstraction/abstraction.hpp>
#include <ltlmp/abstraction/packing.hpp>
#include <ltlmp/automaton/dfa.hpp>
#include <ltlmp/product/weights.hpp>
#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::product {

using automaton::Letter;

// An on-the-fly DFA has no known size: its field gets at least this many
// bits, and the Product widens it to every bit left free in the state's
// words (at most 31), so that it rarely fills (StopReason::Automaton).
inline constexpr unsigned kOnTheFlyStateBits = 20;
inline constexpr unsigned kMaxStateBits = 31;

// Bits of the DFA-state field for `dfa` (the least, on the fly).
inline unsigned dfa_state_bits(const automaton::Dfa& dfa) noexcept {
  return dfa.on_the_fly() ? kOnTheFlyStateBits : abstraction::bits_for(dfa.num_states());
}

template <abstraction::Abstraction A>
class Product {
 public:
  using state_type = typename A::node_type;
  using node_type = typename A::node_type;
  using weights_type = Weights<node_type>;

  // Throws std::length_error when a product state does not fit in the
  // abstraction's node type, std::invalid_argument when a DFA proposition is
  // not one of the scenario's.
  // `max_state_bits` caps the field of an on-the-fly DFA (tests use a small
  // one to see the search stop when it is full).
  // `reserve_bits` more bits are kept free after the DFA-state field for a
  // graph built on the product (makespan.hpp's round): reserved_field().
  Product(const A& abs, const automaton::Dfa& dfa, const scene::Scenario& scene,
          unsigned max_state_bits = kMaxStateBits, unsigned reserve_bits = 0)
      : abs_(&abs), dfa_(&dfa), masks_(scene.letter_masks(dfa.aps())),
        num_locations_(static_cast<std::uint32_t>(scene.num_locations())),
        num_objects_(static_cast<std::uint32_t>(scene.num_objects())),
        num_arms_(static_cast<std::uint32_t>(abs.num_arms())) {
    max_state_bits = std::clamp(max_state_bits, 1u, kMaxStateBits);
    unsigned qbits = dfa.on_the_fly() ? std::min(dfa_state_bits(dfa), max_state_bits) : dfa_state_bits(dfa);
    constexpr unsigned words = static_cast<unsigned>(search::word_count_v<node_type>);
    auto f = abs.packing().extra(qbits + reserve_bits, words);
    if (!f)
      throw std::length_error("a product state needs " + std::to_string(abs.node_bits() + qbits + reserve_bits) +
                              " bits (" + std::to_string(abs.node_bits()) + " for the abstraction node, " +
                              std::to_string(qbits) + " for the DFA state" +
                              (reserve_bits ? ", " + std::to_string(reserve_bits) + " for the makespan's round" : "") +
                              "): more than " +
                              (words == 1 ? std::string("one 64-bit word") : std::to_string(words) + " words"));
    if (dfa.on_the_fly())
      for (unsigned b = max_state_bits; b > qbits; --b)
        if (auto g = abs.packing().extra(b + reserve_bits, words)) {
          f = g;
          qbits = b;
          break;
        }
    // One field from extra(): the DFA state, then the reserved bits.
    q_field_ = abstraction::Field{f->word, f->shift, qbits};
    reserved_ = abstraction::Field{f->word, f->shift + qbits, reserve_bits};
    q_limit_ = dfa.on_the_fly() ? (std::uint64_t{1} << qbits) : ~std::uint64_t{0};
    const node_type v0 = abs.initial();
    initial_ = pack(v0, dfa.step(dfa.initial(), letter(v0)));   // the word starts with the initial letter
  }

  const A& abstraction() const noexcept { return *abs_; }
  const automaton::Dfa& dfa() const noexcept { return *dfa_; }
  weights_type& weights() noexcept { return weights_; }
  const weights_type& weights() const noexcept { return weights_; }

  state_type pack(const node_type& v, automaton::State q) const noexcept { return q_field_.set(v, q); }
  node_type node(const state_type& s) const noexcept { return q_field_.set(s, 0); }
  automaton::State dfa_state(const state_type& s) const noexcept { return q_field_.get(s); }
  // The bits kept by `reserve_bits` (zero in every state the product makes).
  const abstraction::Field& reserved_field() const noexcept { return reserved_; }

  // The labelling function: propositions true at node v.
  Letter letter(const node_type& v) const noexcept {
    Letter l = 0;
    for (std::uint32_t i = 0; i < num_objects_; ++i) {
      const std::uint32_t p = abs_->object_location(v, i);
      if (p < num_locations_) l |= masks_[i * num_locations_ + p];
    }
    return l;
  }
  // Mask of the propositions about object i at location loc.
  Letter mask(std::uint32_t i, std::uint32_t loc) const noexcept { return masks_[i * num_locations_ + loc]; }
  // All of them, [i * locations + loc] (task_tables.hpp reads them).
  const std::vector<Letter>& masks() const noexcept { return masks_; }

  state_type initial() const noexcept { return initial_; }
  // All edge costs are integers (the initial weights are 0/1).
  bool integral_costs() const noexcept { return weights_.integral(); }
  bool is_goal(const state_type& s) const { return dfa_->accepting(dfa_state(s)); }

  // On the fly: whether a successor was dropped because its DFA state's
  // number did not fit the field (a search that saw it is not exhaustive).
  bool automaton_full() const noexcept { return automaton_full_; }
  void clear_automaton_full() const noexcept { automaton_full_ = false; }
  // States an on-the-fly DFA may number (2^field bits; explicit: no limit).
  std::uint64_t automaton_limit() const noexcept { return q_limit_; }
  // The on-the-fly DFA's tables, counted in a search's memory budget.
  std::size_t bytes() const noexcept { return dfa_->on_the_fly() ? dfa_->bytes() : 0; }

  template <class F>
  void for_each_successor(const state_type& s, F&& f) const {
    for_each_transition(s, [&](const state_type& t, double c, abstraction::Rule) { f(t, c); });
  }
  // The same with the abstraction rule of each edge: f(next, cost, rule).
  template <class F>
  void for_each_transition(const state_type& s, F&& f) const {
    const node_type v = node(s);
    const automaton::State q = dfa_state(s);
    if (dfa_->is_sink(q)) [[unlikely]] return;   // only the initial state can be there
    Letter lv = 0;
    bool have_lv = false;
    abs_->for_each_successor(v, [&](const node_type& w, abstraction::Rule r) {
      automaton::State q2 = q;
      if (abstraction::relabels(r)) {
        if (!forbidden_.empty() && handles_forbidden(v, w, r)) [[unlikely]] return;
        if (!have_lv) { lv = letter(v); have_lv = true; }
        const Letter lw = letter(w);
        if (lw != lv) {
          q2 = dfa_->step(q, lw);
          if (dfa_->is_sink(q2)) return;
          if (q2 >= q_limit_) [[unlikely]] {   // on the fly: no room for the state's number
            automaton_full_ = true;
            return;
          }
        }
      }
      const double cost = weights_.get(v, w, r);
      if (weights_type::removed(cost)) [[unlikely]] return;
      f(pack(w, q2), cost, r);
    });
  }

  // Leaves out every transition that grasps `object` at `location` or places
  // it there (GRASP->HOLD and PLACE->MOVE; the naive grasp and place), by
  // any arm, or (several arms) by arm `arm` only. Only removes edges, so an
  // admissible or consistent heuristic stays so; call it before searching
  // (the symmetry group reads it, symmetry.hpp).
  void forbid_grasp_place(std::uint32_t location, std::uint32_t object) {
    for (std::uint32_t k = 0; k < num_arms_; ++k) forbid_grasp_place(location, object, k);
  }
  void forbid_grasp_place(std::uint32_t location, std::uint32_t object, std::uint32_t arm) {
    if (location >= num_locations_ || object >= num_objects_ || arm >= num_arms_)
      throw std::invalid_argument("forbid_grasp_place: no location " + std::to_string(location) + ", object " +
                                  std::to_string(object) + " or arm " + std::to_string(arm));
    if (forbidden_.empty()) forbidden_.assign(std::size_t{num_arms_} * num_locations_ * num_objects_, false);
    forbidden_[(std::size_t{arm} * num_objects_ + object) * num_locations_ + location] = true;
  }
  // By some arm (one arm: by the arm), or by arm `arm`.
  bool grasp_place_forbidden(std::uint32_t location, std::uint32_t object) const noexcept {
    for (std::uint32_t k = 0; k < num_arms_; ++k)
      if (grasp_place_forbidden(location, object, k)) return true;
    return false;
  }
  bool grasp_place_forbidden(std::uint32_t location, std::uint32_t object, std::uint32_t arm) const noexcept {
    return !forbidden_.empty() && forbidden_[(std::size_t{arm} * num_objects_ + object) * num_locations_ + location];
  }
  std::uint32_t num_arms() const noexcept { return num_arms_; }
  bool any_forbidden() const noexcept { return !forbidden_.empty(); }

  // The rule of abstraction transition from -> to, if it is one.
  std::optional<abstraction::Rule> rule(const node_type& from, const node_type& to) const {
    std::optional<abstraction::Rule> out;
    abs_->for_each_successor(from, [&](const node_type& w, abstraction::Rule r) {
      if (w == to) out = r;
    });
    return out;
  }
  // Weight changes of the synergistic layer; throw std::invalid_argument for
  // a pair that is not a transition of the abstraction.
  void raise_weight(const node_type& from, const node_type& to, double amount) {
    auto r = rule(from, to);
    if (!r) throw std::invalid_argument("not an abstraction transition");
    weights_.raise(from, to, *r, amount);
  }
  // Removes a transition for good (a dead segment's, docs/planner.md):
  // removing edges keeps every admissible or consistent heuristic so.
  void remove_transition(const node_type& from, const node_type& to) {
    if (!rule(from, to)) throw std::invalid_argument("not an abstraction transition");
    weights_.remove(from, to);
  }
  void zero_weight(const node_type& from, const node_type& to) {
    if (!rule(from, to)) throw std::invalid_argument("not an abstraction transition");
    weights_.set_zero(from, to);
  }

 private:
  // Whether relabelling transition v -> w grasps or places an object at a
  // forbidden location (the abstraction says where: site()).
  bool handles_forbidden(const node_type& v, const node_type& w, abstraction::Rule r) const noexcept {
    const auto site = abs_->site(v, w, r);
    return site && site->arm < num_arms_ && grasp_place_forbidden(site->location, site->object, site->arm);
  }

  const A* abs_;
  const automaton::Dfa* dfa_;
  std::vector<Letter> masks_;
  std::vector<bool> forbidden_;   // [(arm * |O| + object) * |L| + location]; empty: nothing forbidden
  std::uint32_t num_locations_, num_objects_;
  std::uint32_t num_arms_ = 1;
  abstraction::Field q_field_, reserved_;
  std::uint64_t q_limit_ = ~std::uint64_t{0};
  mutable bool automaton_full_ = false;
  state_type initial_{};
  weights_type weights_;
};

}  // namespace ltlmp::product
