#pragma once
// Least weights in force between abstraction nodes, shared by the
// admissible heuristics (heuristic.hpp, mandatory_heuristic.hpp): for each
// object its carry graph's all-pairs distances (an edge a -> b weighs the
// least weight in force of any transition carrying the object from a to
// b), the empty moves' all-pairs distances, and per location the least
// empty move into it from another location (d_in, docs/search.md) or
// handoff node.

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include <ltlmp/abstraction/abstraction.hpp>
#include <ltlmp/product/product.hpp>
#include <ltlmp/product/task_tables.hpp>

namespace ltlmp::product {

// The approach term's first trips (docs/search.md, "Approach"): each empty
// trip to an object that must be grasped starts where an arm became empty —
// a location of interest after a place (d_in), or a handoff node — except
// that each arm whose gripper is empty now may make its first trip from its
// end effector instead. An arm saves at most its largest difference, so
// subtracting the sum of those maxima keeps the bound admissible (one arm:
// the single `first` of the one-arm argument).
template <class A, class Node>
struct FirstTrips {
  std::array<double, scene::kMaxArms> save{};
  // Object to grasp at location l, whose trip weighs at least d_in_l from
  // where an arm last became empty.
  void offer(const A& abs, const Node& v, std::uint32_t l, double d_in_l, const std::vector<double>& dmove,
             std::uint32_t N) noexcept {
    for (unsigned k = 0; k < abs.num_arms(); ++k)
      if (!abs.holding(v, k)) save[k] = std::max(save[k], d_in_l - dmove[std::size_t{abs.ee(v, k)} * N + l]);
  }
  double total(const A& abs) const noexcept {
    double t = 0;
    for (unsigned k = 0; k < abs.num_arms(); ++k) t += save[k];
    return t;
  }
};

struct MoveTables {
  std::uint32_t nodes = 0;                  // N: every node of the location graph
  std::vector<std::vector<double>> carry;   // by object, N * N
  std::vector<double> move;                 // N * N
  std::vector<double> d_in;                 // by location
};

template <abstraction::Abstraction A>
MoveTables move_tables(const Product<A>& p) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const A& abs = p.abstraction();
  const auto& scene = abs.scenario();
  const auto N = static_cast<std::uint32_t>(scene.num_nodes());
  const auto L = static_cast<std::uint32_t>(scene.num_locations());
  const auto O = static_cast<std::uint32_t>(abs.num_objects());
  MoveTables t;
  t.nodes = N;
  t.carry.assign(O, std::vector<double>(std::size_t{N} * N, kInf));
  for (std::uint32_t o = 0; o < O; ++o) {
    for (std::uint32_t a = 0; a < N; ++a) t.carry[o][a * N + a] = 0;
    for (const auto& e : abs.carry_edges())
      t.carry[o][e.from * N + e.to] = std::min(t.carry[o][e.from * N + e.to], e.weight);
  }
  p.weights().for_each_changed([&](const auto& from, const auto& to, double w) {
    if (auto c = abs.carried(from, to))
      t.carry[c->object][c->from * N + c->to] = std::min(t.carry[c->object][c->from * N + c->to], w);
  });
  t.move.assign(std::size_t{N} * N, kInf);
  for (std::uint32_t a = 0; a < N; ++a) t.move[a * N + a] = 0;
  for (const auto& e : abs.move_edges()) t.move[e.from * N + e.to] = std::min(t.move[e.from * N + e.to], e.weight);
  p.weights().for_each_changed([&](const auto& from, const auto& to, double w) {
    if (auto m = abs.moved(from, to)) t.move[m->first * N + m->second] = std::min(t.move[m->first * N + m->second], w);
  });
  floyd_warshall(t.move.data(), N);
  t.d_in.assign(L, 0);
  for (std::uint32_t l = 0; l < L; ++l) {
    double m = kInf;
    for (std::uint32_t a = 0; a < L; ++a)
      if (a != l) m = std::min(m, t.move[a * N + l]);
    // With several arms an arm also becomes empty where it hands its object
    // over (at l itself too: then it may grasp there at once).
    for (std::uint32_t h = 0; h < N; ++h)
      if (scene.is_handoff(h)) m = std::min(m, t.move[h * N + l]);
    t.d_in[l] = m == kInf ? 0 : m;   // no other location: no trip to count
  }
  for (auto& m : t.carry) floyd_warshall(m.data(), N);
  return t;
}

}  // namespace ltlmp::product
