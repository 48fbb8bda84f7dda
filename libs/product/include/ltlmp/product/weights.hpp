#pragma once
// Weights of abstraction transitions (thesis Sec. 4.2.3). Every transition
// starts at its rule's initial weight (GRASP/PLACE edges 0, others 1); the
// synergistic layer raises the weights of failed segments and sets those of
// solved segments to zero. Only changed transitions are stored, so the common
// case (nothing changed) costs one branch per edge. Node is the
// abstraction's packed node type.

#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>

#include <ltlmp/abstraction/abstraction.hpp>
#include <ltlmp/search/packed_state.hpp>

namespace ltlmp::product {

template <class Node = std::uint64_t>
class Weights {
 public:
  using Key = std::pair<Node, Node>;   // (from node, to node)

  double get(const Node& from, const Node& to, abstraction::Rule r) const {
    if (changed_.empty()) [[likely]] return abstraction::initial_weight(r);
    auto it = changed_.find({from, to});
    return it == changed_.end() ? abstraction::initial_weight(r) : it->second;
  }
  // Adds `amount` (>= 0) to the transition's current weight.
  void raise(const Node& from, const Node& to, abstraction::Rule r, double amount) {
    const double w = get(from, to, r) + amount;
    changed_[{from, to}] = w;
    integral_ = integral_ && w == std::floor(w);
    ++version_;
  }
  // Removes the transition (the synergistic layer's dead segments,
  // docs/planner.md): its weight becomes +infinity, which the product reads
  // as "no such transition" and skips.
  void remove(const Node& from, const Node& to) {
    changed_[{from, to}] = std::numeric_limits<double>::infinity();
    ++num_removed_;
    ++version_;
  }
  static bool removed(double w) noexcept { return w == std::numeric_limits<double>::infinity(); }
  std::size_t num_removed() const noexcept { return num_removed_; }
  void set_zero(const Node& from, const Node& to) {
    changed_[{from, to}] = 0.0;
    ++version_;
  }
  void reset() { changed_.clear(); integral_ = true; num_removed_ = 0; ++version_; }
  // Whether every weight in force is an integer (bucket queues apply).
  bool integral() const noexcept { return integral_; }

  bool all_initial() const noexcept { return changed_.empty(); }
  std::size_t num_changed() const noexcept { return changed_.size(); }
  // Bumped by every change: heuristics built on older weights must refresh.
  std::uint64_t version() const noexcept { return version_; }
  template <class F>
  void for_each_changed(F&& f) const {
    for (const auto& [k, w] : changed_) f(k.first, k.second, w);
  }

 private:
  struct KeyHash {
    std::size_t operator()(const Key& k) const noexcept {
      return static_cast<std::size_t>(search::state_hash(k.first) * 0x9e3779b97f4a7c15ull ^ search::state_hash(k.second));
    }
  };
  std::unordered_map<Key, double, KeyHash> changed_;
  std::uint64_t version_ = 0;
  std::size_t num_removed_ = 0;
  bool integral_ = true;   // conservative: stays false once a fractional weight was set
};

}  // namespace ltlmp::product
