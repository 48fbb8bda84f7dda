#pragma once
// Symmetry reduction of the product (docs/search.md, "Symmetry"). At task
// level two kinds of things are interchangeable:
//
//  - objects that no proposition of the formula mentions (all-zero rows of
//    the labelling masks): which of them stands where never changes a letter;
//  - locations of interest with the same labelling masks for every object and
//    the same neighbours in the location graph (twins): swapping them is an
//    automorphism of the abstraction that preserves every letter.
//
// A state is replaced by a canonical member of its orbit under the group
// these permutations generate, so the search visits one state per orbit.
// The group preserves the initial weights (they depend on the rule only). A
// weight the synergistic layer changed belongs to one concrete transition,
// so with changed weights the group is cut down to permutations that fix
// every changed transition: no object permutation, and only locations that
// are free and not under the end effector in every changed node stay
// interchangeable. Then every weight in force is invariant too, and the
// reduced search stays exact. GRASP/PLACE pairs the product forbids
// (Product::forbid_grasp_place) cut it the same way: an object with a
// forbidden location is never permuted, and twins must have the same
// forbidden objects, so the permutations map the product's edges onto its
// edges. ReducedProduct::concretize() turns a path of
// canonical states back into a path of the product itself.
//
// Not thread-safe: canonical() uses scratch buffers of the object.

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include <ltlmp/abstraction/abstraction.hpp>
#include <ltlmp/product/product.hpp>

namespace ltlmp::product {

template <abstraction::Abstraction A>
class Symmetry {
 public:
  using node_type = typename A::node_type;

  // Reads the product's masks, location graph and weights in force; build a
  // new one after changing weights. `enabled = false` gives the identity.
  explicit Symmetry(const Product<A>& p, bool enabled = true);

  // Whether any two objects or locations are interchangeable.
  bool active() const noexcept { return !classes_.empty() || interchangeable_.size() > 1; }
  // Objects that may be permuted (the formula mentions none of them).
  const std::vector<std::uint32_t>& interchangeable_objects() const noexcept { return interchangeable_; }
  // Classes of interchangeable locations (each sorted, at least two).
  const std::vector<std::vector<std::uint32_t>>& location_classes() const noexcept { return classes_; }

  // The canonical member of v's orbit (v itself when nothing is active).
  node_type canonical(const node_type& v) const;

 private:
  const A* abs_;
  std::uint32_t L_ = 0, O_ = 0;
  std::vector<std::uint32_t> interchangeable_;     // sorted object indices
  std::vector<bool> is_interchangeable_;
  std::vector<std::vector<std::uint32_t>> classes_;
  mutable std::vector<std::uint32_t> content_;     // by location, see canonical()
  mutable std::vector<std::uint32_t> keys_;
};

template <abstraction::Abstraction A>
Symmetry<A>::Symmetry(const Product<A>& p, bool enabled) : abs_(&p.abstraction()) {
  const A& abs = p.abstraction();
  const auto& scene = abs.scenario();
  L_ = static_cast<std::uint32_t>(scene.num_locations());
  O_ = static_cast<std::uint32_t>(abs.num_objects());
  content_.assign(L_, 0);
  is_interchangeable_.assign(O_, false);
  if (!enabled) return;

  // What changed transitions pin down: their nodes' occupied locations and
  // end-effector locations; and every object.
  std::vector<bool> pinned(L_, false);
  const bool weights_changed = !p.weights().all_initial();
  p.weights().for_each_changed([&](const node_type& from, const node_type& to, double) {
    for (const node_type* n : {&from, &to}) {
      for (std::uint32_t o = 0; o < O_; ++o) {
        const std::uint32_t l = abs.object_location(*n, o);
        if (l < L_) pinned[l] = true;
      }
      for (unsigned k = 0; k < abs.num_arms(); ++k)
        if (abs.ee(*n, k) < L_) pinned[abs.ee(*n, k)] = true;
    }
  });

  if (!weights_changed) {
    for (std::uint32_t o = 0; o < O_; ++o) {
      bool mentioned = false, forbidden = false;
      for (std::uint32_t l = 0; l < L_ && !mentioned; ++l) mentioned = p.mask(o, l) != 0;
      for (std::uint32_t l = 0; l < L_ && !forbidden; ++l) forbidden = p.grasp_place_forbidden(l, o);
      if (!mentioned && !forbidden) interchangeable_.push_back(o);
    }
    if (interchangeable_.size() < 2) interchangeable_.clear();
    for (std::uint32_t o : interchangeable_) is_interchangeable_[o] = true;
  }

  // Twins: same mask and the same forbidden GRASP/PLACE for every object,
  // same neighbour set (which excludes adjacent pairs, whose neighbour sets
  // differ by each other), reached by the same arms and a handoff node or
  // not alike (several arms: scene::Arm::reach; one arm reaches all).
  using Signature =
      std::tuple<std::vector<Letter>, std::vector<bool>, std::vector<std::uint32_t>, std::vector<bool>>;
  std::map<Signature, std::vector<std::uint32_t>> groups;
  for (std::uint32_t l = 0; l < L_; ++l) {
    if (pinned[l]) continue;
    std::vector<Letter> col(O_);
    std::vector<bool> forbidden;  // per object and arm
    for (std::uint32_t o = 0; o < O_; ++o) {
      col[o] = p.mask(o, l);
      for (std::uint32_t k = 0; k < p.num_arms(); ++k) forbidden.push_back(p.grasp_place_forbidden(l, o, k));
    }
    std::vector<bool> arms;
    for (const auto& a : scene.arms()) arms.push_back(a.reach[l]);
    arms.push_back(scene.is_handoff(l));
    groups[{std::move(col), std::move(forbidden), scene.adjacency()[l], std::move(arms)}].push_back(l);
  }
  for (auto& [sig, locs] : groups)
    if (locs.size() >= 2) classes_.push_back(std::move(locs));
  std::sort(classes_.begin(), classes_.end());
  keys_.reserve(L_);
}

template <abstraction::Abstraction A>
typename Symmetry<A>::node_type Symmetry<A>::canonical(const node_type& v) const {
  if (!active()) return v;
  const A& abs = *abs_;
  const unsigned K = abs.num_arms();   // a constant 1 for the one-arm abstractions
  // Content of each location: 0 free, 1 an interchangeable object, o + 2
  // object o (which the formula mentions, or any object once weights
  // changed).
  for (std::uint32_t l = 0; l < L_; ++l) content_[l] = 0;
  for (std::uint32_t o = 0; o < O_; ++o) {
    const std::uint32_t l = abs.object_location(v, o);
    if (l < L_) content_[l] = is_interchangeable_[o] ? 1 : o + 2;
  }
  std::array<std::uint32_t, scene::kMaxArms> ee{};
  for (unsigned k = 0; k < K; ++k) ee[k] = abs.ee(v, k);
  // Within a class only the multiset of (content, which end effectors are
  // here) matters: sort it and lay it out in location order.
  for (const auto& cls : classes_) {
    keys_.clear();
    bool ee_here = false;
    for (std::uint32_t l : cls) {
      std::uint32_t arms_here = 0;
      for (unsigned k = 0; k < K; ++k)
        if (ee[k] == l) arms_here |= 1u << k;
      ee_here = ee_here || arms_here != 0;
      keys_.push_back(content_[l] << K | arms_here);
    }
    // Insertion sort: a successor's contents differ from its (canonical)
    // parent's in one or two places, so they are nearly sorted.
    for (std::size_t i = 1; i < keys_.size(); ++i) {
      const std::uint32_t k = keys_[i];
      std::size_t j = i;
      for (; j > 0 && keys_[j - 1] > k; --j) keys_[j] = keys_[j - 1];
      keys_[j] = k;
    }
    for (std::size_t i = 0; i < cls.size(); ++i) {
      content_[cls[i]] = keys_[i] >> K;
      if (ee_here)
        for (unsigned k = 0; k < K; ++k)
          if (keys_[i] >> k & 1) ee[k] = cls[i];
    }
  }
  node_type out = v;
  for (unsigned k = 0; k < K; ++k) out = abs.with_ee(out, k, ee[k]);
  std::size_t next = 0;
  // Held interchangeable objects become the first of them, in arm order;
  // the resting ones follow in location order.
  for (unsigned k = 0; k < K; ++k)
    if (auto held = abs.holding(v, k); held && is_interchangeable_[*held]) {
      out = abs.with_object_held(out, interchangeable_[next], k);
      out = abs.with_holding(out, k, interchangeable_[next]);
      ++next;
    }
  for (std::uint32_t l = 0; l < L_; ++l) {
    const std::uint32_t c = content_[l];
    if (c == 1) out = abs.with_object_location(out, interchangeable_[next++], l);
    else if (c >= 2) out = abs.with_object_location(out, c - 2, l);
  }
  return out;
}

}  // namespace ltlmp::product
