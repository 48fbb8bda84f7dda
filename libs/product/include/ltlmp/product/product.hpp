#pragma once
// The on-the-fly product of an abstraction with the task's DFA (thesis
// Sec. 3.3.3). A product state packs (abstraction node, DFA state) in one
// word. An edge reads a new letter only when the labelling changes
// (contracts §2): the letter of a node is the OR of one precomputed mask per
// resting object, and it is compared with the parent's. Successors whose DFA
// state is the rejecting sink are pruned. Edge costs are the abstraction
// transitions' weights in force (weights.hpp).

#include <bit>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <ltlmp/abstraction/abstraction.hpp>
#include <ltlmp/automaton/dfa.hpp>
#include <ltlmp/product/weights.hpp>
#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::product {

using automaton::Letter;

template <abstraction::Abstraction A>
class Product {
 public:
  using state_type = std::uint64_t;
  using node_type = typename A::node_type;

  // Throws std::length_error when a product state does not fit in 64 bits,
  // std::invalid_argument when a DFA proposition is not one of the scenario's.
  Product(const A& abs, const automaton::Dfa& dfa, const scene::Scenario& scene)
      : abs_(&abs), dfa_(&dfa), masks_(scene.letter_masks(dfa.aps())),
        num_locations_(static_cast<std::uint32_t>(scene.num_locations())),
        num_objects_(static_cast<std::uint32_t>(scene.num_objects())),
        node_bits_(abs.node_bits()) {
    const unsigned qbits = dfa.num_states() <= 1 ? 1 : static_cast<unsigned>(std::bit_width(dfa.num_states() - 1));
    if (node_bits_ + qbits > 64)
      throw std::length_error("a product state needs " + std::to_string(node_bits_ + qbits) +
                              " bits (more than one 64-bit word)");
    node_mask_ = node_bits_ == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << node_bits_) - 1;
    const node_type v0 = abs.initial();
    initial_ = pack(v0, dfa.step(dfa.initial(), letter(v0)));   // the word starts with the initial letter
  }

  const A& abstraction() const noexcept { return *abs_; }
  const automaton::Dfa& dfa() const noexcept { return *dfa_; }
  Weights& weights() noexcept { return weights_; }
  const Weights& weights() const noexcept { return weights_; }

  state_type pack(node_type v, automaton::State q) const noexcept {
    return static_cast<state_type>(v) | (static_cast<state_type>(q) << node_bits_);
  }
  node_type node(state_type s) const noexcept { return static_cast<node_type>(s & node_mask_); }
  automaton::State dfa_state(state_type s) const noexcept {
    return static_cast<automaton::State>(node_bits_ == 64 ? 0 : s >> node_bits_);
  }

  // The labelling function: propositions true at node v.
  Letter letter(node_type v) const noexcept {
    Letter l = 0;
    for (std::uint32_t i = 0; i < num_objects_; ++i) {
      const std::uint32_t p = abs_->object_location(v, i);
      if (p < num_locations_) l |= masks_[i * num_locations_ + p];
    }
    return l;
  }
  // Mask of the propositions about object i at location loc.
  Letter mask(std::uint32_t i, std::uint32_t loc) const noexcept { return masks_[i * num_locations_ + loc]; }

  state_type initial() const noexcept { return initial_; }
  // All edge costs are integers (the initial weights are 0/1).
  bool integral_costs() const noexcept { return weights_.integral(); }
  bool is_goal(state_type s) const noexcept { return dfa_->accepting(dfa_state(s)); }

  template <class F>
  void for_each_successor(state_type s, F&& f) const {
    const node_type v = node(s);
    const automaton::State q = dfa_state(s);
    if (dfa_->is_sink(q)) [[unlikely]] return;   // only the initial state can be there
    Letter lv = 0;
    bool have_lv = false;
    abs_->for_each_successor(v, [&](node_type w, abstraction::Rule r) {
      automaton::State q2 = q;
      if (abstraction::relabels(r)) {
        if (!have_lv) { lv = letter(v); have_lv = true; }
        const Letter lw = letter(w);
        if (lw != lv) {
          q2 = dfa_->step(q, lw);
          if (dfa_->is_sink(q2)) return;
        }
      }
      f(pack(w, q2), weights_.get(v, w, r));
    });
  }

  // The rule of abstraction transition from -> to, if it is one.
  std::optional<abstraction::Rule> rule(node_type from, node_type to) const {
    std::optional<abstraction::Rule> out;
    abs_->for_each_successor(from, [&](node_type w, abstraction::Rule r) {
      if (w == to) out = r;
    });
    return out;
  }
  // Weight changes of the synergistic layer; throw std::invalid_argument for
  // a pair that is not a transition of the abstraction.
  void raise_weight(node_type from, node_type to, double amount) {
    auto r = rule(from, to);
    if (!r) throw std::invalid_argument("not an abstraction transition");
    weights_.raise(from, to, *r, amount);
  }
  void zero_weight(node_type from, node_type to) {
    if (!rule(from, to)) throw std::invalid_argument("not an abstraction transition");
    weights_.set_zero(from, to);
  }

 private:
  const A* abs_;
  const automaton::Dfa* dfa_;
  std::vector<Letter> masks_;
  std::uint32_t num_locations_, num_objects_;
  unsigned node_bits_;
  std::uint64_t node_mask_ = 0;
  state_type initial_ = 0;
  Weights weights_;
};

}  // namespace ltlmp::product
