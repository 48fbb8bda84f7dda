#pragma once
// Tidying a multi-arm guide (docs/search.md, "Several arms"): grasps and
// places weigh 0, so an optimal guide may let an arm grasp an object and put
// it back where it was without moving in between — nothing done, at no
// cost, yet two more motion queries for the synergistic layer and two
// pointless lines for the reader. With several arms A* meets such detours
// (its approach term is not consistent there, so it may expand them first).
// tidy_idle_grasps() removes each such MOVE -> GRASP -> HOLD -> PLACE ->
// MOVE of one arm (the other arms' steps in between kept, with that arm
// standing in MOVE at the location and the object resting there) when the
// result is still a path of the product — every pair an edge, the DFA
// replayed, the last state accepting — and costs no more under the weights
// in force. Otherwise the guide stays as it is.

#include <cstdint>
#include <optional>
#include <vector>

#include <ltlmp/abstraction/multi_arm.hpp>
#include <ltlmp/product/product.hpp>

namespace ltlmp::product {

namespace detail {
// The product path through `nodes` from the initial state (DFA states
// replayed, each step an edge), and its cost; nullopt if it is not one.
template <class A>
std::optional<std::vector<typename Product<A>::state_type>> product_path(const Product<A>& p,
                                                                        const std::vector<typename A::node_type>& nodes,
                                                                        double& cost) {
  using S = typename Product<A>::state_type;
  std::vector<S> out{p.initial()};
  if (nodes.empty() || p.node(out[0]) != nodes[0]) return std::nullopt;
  cost = 0;
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    std::optional<S> next;
    double w = 0;
    p.for_each_successor(out.back(), [&](const S& t, double c) {
      if (!next && p.node(t) == nodes[i]) { next = t; w = c; }
    });
    if (!next) return std::nullopt;
    out.push_back(*next);
    cost += w;
  }
  if (!p.is_goal(out.back())) return std::nullopt;
  return out;
}
}  // namespace detail

template <class Node>
std::vector<typename Product<abstraction::BasicMultiArm<Node>>::state_type> tidy_idle_grasps(
    const Product<abstraction::BasicMultiArm<Node>>& p,
    std::vector<typename Product<abstraction::BasicMultiArm<Node>>::state_type> path, double& cost) {
  using abstraction::Action;
  const auto& abs = p.abstraction();
  using N = Node;
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<N> nodes;
    for (const auto& s : path) nodes.push_back(p.node(s));
    for (unsigned k = 0; k < abs.num_arms() && !changed; ++k)
      for (std::size_t i = 1; i < nodes.size() && !changed; ++i) {
        if (abs.action(nodes[i - 1], k) != Action::Move || abs.action(nodes[i], k) != Action::Grasp) continue;
        // Arm k's next three transitions: GRASP -> HOLD, HOLD -> PLACE,
        // PLACE -> MOVE, at the same node (nothing else of arm k between).
        std::size_t at[3] = {0, 0, 0};
        std::size_t found = 0;
        const Action want[3][2] = {{Action::Grasp, Action::Hold}, {Action::Hold, Action::Place}, {Action::Place, Action::Move}};
        bool ok = true;
        for (std::size_t m = i + 1; m < nodes.size() && found < 3 && ok; ++m) {
          const bool acts = abs.action(nodes[m - 1], k) != abs.action(nodes[m], k) ||
                            abs.ee(nodes[m - 1], k) != abs.ee(nodes[m], k) ||
                            abs.holding(nodes[m - 1], k) != abs.holding(nodes[m], k);
          if (!acts) continue;
          ok = abs.action(nodes[m - 1], k) == want[found][0] && abs.action(nodes[m], k) == want[found][1] &&
               abs.ee(nodes[m], k) == abs.ee(nodes[i], k);
          at[found++] = m;
        }
        if (!ok || found < 3) continue;
        const auto object = abs.holding(nodes[at[0]], k);
        if (!object) continue;
        const std::uint32_t l = abs.ee(nodes[i], k);
        std::vector<N> tidy(nodes.begin(), nodes.begin() + static_cast<std::ptrdiff_t>(i));
        for (std::size_t m = i; m <= at[2]; ++m) {
          if (m == i || m == at[0] || m == at[1] || m == at[2]) continue;
          N n = abs.with_action(nodes[m], k, Action::Move);
          n = abs.with_holding(n, k, std::nullopt);
          tidy.push_back(abs.with_object_location(n, *object, l));
        }
        tidy.insert(tidy.end(), nodes.begin() + static_cast<std::ptrdiff_t>(at[2]) + 1, nodes.end());
        double c = 0;
        if (auto q = detail::product_path(p, tidy, c); q && c <= cost + 1e-9) {
          path = std::move(*q);
          cost = c;
          changed = true;
        }
      }
  }
  return path;
}

}  // namespace ltlmp::product
