#pragma once
// A random weighted digraph with small integer costs (zeros included), as an
// ImplicitGraph, and its exact distances to the goal: for tests of search
// engines against each other and against Bellman-Ford.
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace ltlmp::test {

struct RandomGraph {
  using state_type = std::uint64_t;
  std::vector<std::vector<std::pair<std::uint64_t, double>>> adj;
  std::uint64_t goal = 0;
  state_type initial() const { return 0; }
  bool is_goal(state_type s) const { return s == goal; }
  template <class F>
  void for_each_successor(state_type s, F&& f) const {
    for (auto [t, c] : adj[s]) f(t, c);
  }
};

inline RandomGraph make(std::mt19937& rng, std::size_t n) {
  RandomGraph g;
  g.adj.resize(n);
  std::uniform_int_distribution<std::size_t> node(0, n - 1);
  std::uniform_int_distribution<int> cost(0, 3);
  for (std::size_t e = 0; e < 3 * n; ++e) g.adj[node(rng)].push_back({node(rng), cost(rng)});
  g.goal = node(rng);
  return g;
}

// Exact distances to the goal (reverse Bellman-Ford).
inline std::vector<double> distances_to_goal(const RandomGraph& g) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> h(g.adj.size(), inf);
  h[g.goal] = 0;
  for (std::size_t it = 0; it < g.adj.size(); ++it)
    for (std::size_t u = 0; u < g.adj.size(); ++u)
      for (auto [t, c] : g.adj[u]) h[u] = std::min(h[u], c + h[t]);
  return h;
}

}  // namespace ltlmp::test
