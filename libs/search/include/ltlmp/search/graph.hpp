#pragma once
// The implicit-graph concept the search engine works on: a packed state type
// (one or more machine words, packed_state.hpp), an initial state, a goal
// test and a successor generator that calls f(next, cost) for each outgoing
// edge. Nothing here knows about LTL or manipulation.

#include <concepts>
#include <cstdint>

#include <ltlmp/search/packed_state.hpp>

namespace ltlmp::search {

template <class G>
concept ImplicitGraph = requires(const G& g, typename G::state_type s) {
  requires PackedState<typename G::state_type>;
  { g.initial() } -> std::convertible_to<typename G::state_type>;
  { g.is_goal(s) } -> std::convertible_to<bool>;
  g.for_each_successor(s, [](typename G::state_type, double) {});
};

// The heuristic that knows nothing: Dijkstra's.
struct ZeroHeuristic {
  template <class S>
  double operator()(S) const noexcept { return 0.0; }
  static constexpr bool integral() noexcept { return true; }
};

}  // namespace ltlmp::search
