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
//
// tidy_parked_grasps() removes what an arm does at no cost after its last
// costly step, from an empty MOVE on: a GRASP (and the HOLD it picks up) no
// later step needs, which the synergistic layer would turn into a real
// motion and leave the object in the gripper instead of where it was
// placed. The arm is left standing in MOVE with the object where it rested,
// again only when the result is still a product path that costs no more.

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

template <class Node>
std::vector<typename Product<abstraction::BasicMultiArm<Node>>::state_type> tidy_parked_grasps(
    const Product<abstraction::BasicMultiArm<Node>>& p,
    std::vector<typename Product<abstraction::BasicMultiArm<Node>>::state_type> path, double& cost) {
  using abstraction::Action;
  const auto& abs = p.abstraction();
  using N = Node;
  for (unsigned k = 0; k < abs.num_arms(); ++k) {
    std::vector<N> nodes;
    for (const auto& s : path) nodes.push_back(p.node(s));
    const auto acts = [&](std::size_t m) {
      return abs.action(nodes[m - 1], k) != abs.action(nodes[m], k) || abs.ee(nodes[m - 1], k) != abs.ee(nodes[m], k) ||
             abs.holding(nodes[m - 1], k) != abs.holding(nodes[m], k);
    };
    // Arm k's trailing changes that cost nothing: GRASP and PLACE and the
    // transitions into and out of them (MOVE and HOLD steps and handoffs weigh).
    const auto free_change = [&](std::size_t m) {
      const Action a = abs.action(nodes[m - 1], k), b = abs.action(nodes[m], k);
      return abs.ee(nodes[m - 1], k) == abs.ee(nodes[m], k) && a != b &&
             !(a == Action::Hold && b == Action::Move) && !(a == Action::Move && b == Action::Hold);
    };
    std::size_t start = 0;  // the earliest trailing free change from an empty MOVE
    for (std::size_t m = nodes.size(); m-- > 1;) {
      if (!acts(m)) continue;
      if (!free_change(m)) break;
      if (abs.action(nodes[m - 1], k) == Action::Move && !abs.holding(nodes[m - 1], k)) start = m;
    }
    if (start == 0) continue;
    const N& base = nodes[start - 1];
    // Objects arm k holds from `start` on go back to where they were at base.
    std::vector<std::uint32_t> touched;
    for (std::size_t m = start; m < nodes.size(); ++m)
      if (const auto h = abs.holding(nodes[m], k)) touched.push_back(*h);
    std::vector<N> tidy(nodes.begin(), nodes.begin() + static_cast<std::ptrdiff_t>(start));
    for (std::size_t m = start; m < nodes.size(); ++m) {
      if (acts(m)) continue;
      N n = abs.with_action(nodes[m], k, abs.action(base, k));
      n = abs.with_holding(n, k, std::nullopt);
      n = abs.with_ee(n, k, abs.ee(base, k));
      for (const auto i : touched) n = abs.with_object_location(n, i, abs.packing().pos(base, i));
      tidy.push_back(n);
    }
    double c = 0;
    if (auto q = detail::product_path(p, tidy, c); q && c <= cost + 1e-9) {
      path = std::move(*q);
      cost = c;
    }
  }
  return path;
}

}  // namespace ltlmp::product
