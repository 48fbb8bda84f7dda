#pragma once
// What every search engine keeps per state, and how it checks its budgets.
// States are registered once (state_registry.hpp); g (double) and the parent
// id live in chunked arrays indexed by the state's id, the parent's top bit
// marking closed states. Budgets (stop.hpp) are checked every 1024
// expansions; memory counts these tables, the open list and the heuristic's
// own tables, plus room for the hash table's next doubling.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <ltlmp/search/state_registry.hpp>
#include <ltlmp/search/stop.hpp>

namespace ltlmp::search {

template <PackedState S>
class SearchSpace {
 public:
  static constexpr StateId kClosed = 0x80000000u;
  static constexpr StateId kNoParent = 0x7fffffffu;

  // The id of `s`, whether it is new (then g and parent are set), or
  // {kNoState, false} when the registry is full.
  std::pair<StateId, bool> insert(const S& s, double g, StateId parent) {
    auto r = registry_.insert(s);
    if (r.second) {
      g_.push_back(g);
      parent_.push_back(parent);
    }
    return r;
  }
  S state(StateId id) const noexcept { return registry_[id]; }
  std::size_t size() const noexcept { return registry_.size(); }
  double g(StateId id) const noexcept { return g_[id]; }
  bool closed(StateId id) const noexcept { return (parent_[id] & kClosed) != 0; }
  void close(StateId id) noexcept { parent_[id] |= kClosed; }
  void reopen(StateId id) noexcept { parent_[id] &= ~kClosed; }
  // A cheaper path to an open state.
  void relax(StateId id, double g, StateId parent) noexcept {
    g_[id] = g;
    parent_[id] = parent;
  }
  StateId parent(StateId id) const noexcept {
    const StateId p = parent_[id] & ~kClosed;
    return p == kNoParent ? kNoState : p;
  }
  // Initial state first, `goal` last.
  std::vector<S> path_to(StateId goal) const {
    std::vector<S> path;
    for (StateId id = goal; id != kNoState; id = parent(id)) path.push_back(registry_[id]);
    std::reverse(path.begin(), path.end());
    return path;
  }
  std::size_t bytes() const noexcept { return registry_.bytes() + g_.bytes() + parent_.bytes(); }
  // What the next doubling of the hash table would add.
  std::size_t growth_bytes() const noexcept { return registry_.table_bytes(); }

 private:
  StateRegistry<S> registry_;
  ChunkedArray<double> g_;
  ChunkedArray<StateId> parent_;
};

// Bytes a graph's own tables take (an on-the-fly automaton's states), when
// it says (`bytes()`); 0 otherwise.
template <class G>
std::size_t graph_bytes(const G& g) {
  if constexpr (requires { g.bytes(); }) return static_cast<std::size_t>(g.bytes());
  else return 0;
}

// Bytes a heuristic's tables take, when it says (`bytes()`); 0 otherwise.
template <class H>
std::size_t heuristic_bytes(const H& h) {
  if constexpr (requires { h.bytes(); }) return static_cast<std::size_t>(h.bytes());
  else return 0;
}

// The budgets of one search run.
class Budget {
 public:
  using Clock = std::chrono::steady_clock;
  explicit Budget(const StopCondition& stop) : stop_(stop), t0_(Clock::now()) {}

  const StopCondition& condition() const noexcept { return stop_; }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }

  // Call once per expansion. Memory (the space's tables, plus
  // `extra_bytes()` for the open list and the heuristic) is measured every
  // 1024 expansions, with the hash table's next doubling counted as used.
  template <class Space, class Extra>
  std::optional<StopReason> check(const Stats& st, const Space& space, Extra&& extra_bytes) {
    if (st.expanded > stop_.max_expanded) return StopReason::Expanded;
    if (space.size() > stop_.max_stored) return StopReason::Stored;
    if ((st.expanded & 1023) != 0) return std::nullopt;
    if (stop_.cancel && stop_.cancel->load(std::memory_order_relaxed)) return StopReason::Interrupted;
    if (elapsed() > stop_.time_limit_s) return StopReason::Time;
    const std::size_t b = space.bytes() + static_cast<std::size_t>(extra_bytes());
    peak_ = std::max(peak_, b);
    if (b + space.growth_bytes() > stop_.max_memory_bytes) return StopReason::Memory;
    return std::nullopt;
  }
  void note_bytes(std::size_t b) noexcept { peak_ = std::max(peak_, b); }
  std::size_t peak_bytes() const noexcept { return peak_; }

 private:
  StopCondition stop_;
  Clock::time_point t0_;
  std::size_t peak_ = 0;
};

}  // namespace ltlmp::search
