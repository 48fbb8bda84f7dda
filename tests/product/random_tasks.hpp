#pragma once
// Random small scenes and tasks for the property tests (A* = Dijkstra under
// weight changes; lazy = explicit automata).
#include <algorithm>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include <ltlmp/scene/load.hpp>
#include <ltlmp/scene/scenario.hpp>

namespace testing {

inline std::string random_scenario(std::mt19937& rng) {
  std::uniform_int_distribution<int> nl(3, 5), no(1, 3), coin(0, 1), lab(0, 2);
  const int L = nl(rng), O = std::min(no(rng), L - 1);
  std::string y = "locations:\n";
  const char* labels[] = {"a", "b", "c"};
  for (int i = 0; i < L; ++i) {
    y += "  - {name: L" + std::to_string(i) + ", labels: [";
    const int which = lab(rng);
    if (coin(rng)) y += labels[which];
    y += "]}\n";
  }
  std::vector<int> locs(L);
  for (int i = 0; i < L; ++i) locs[i] = i;
  std::shuffle(locs.begin(), locs.end(), rng);
  y += "objects:\n";
  for (int o = 0; o < O; ++o) y += "  - {name: o" + std::to_string(o) + ", at: L" + std::to_string(locs[o]) + "}\n";
  if (coin(rng)) {   // a chain-ish location graph with two intermediate areas
    y += "location_graph:\n  intermediate: [M, N]\n  edges: [[M, N]";
    for (int i = 0; i < L; ++i) y += std::string(", [L") + std::to_string(i) + (i % 2 ? ", M]" : ", N]");
    y += "]\n";
  }
  return y;
}

inline std::string random_formula(std::mt19937& rng, const ltlmp::scene::Scenario& s) {
  std::vector<std::string> props;
  for (const auto& o : s.objects())
    for (const auto& l : s.labels()) props.push_back(o.name + "@" + l);
  std::uniform_int_distribution<std::size_t> pick(0, props.size() - 1);
  auto p = [&] { return props[pick(rng)]; };
  std::uniform_int_distribution<int> t(0, 8);
  switch (t(rng)) {
    case 0: return "F(" + p() + ")";
    case 1: return "F(" + p() + " & F(" + p() + "))";
    case 2: return "F(" + p() + ") & F(" + p() + ")";
    case 3: return "!" + p() + " U " + p();
    case 4: return "F(" + p() + " & " + p() + ")";
    case 5: return "F(" + p() + ") | (F(" + p() + ") & F(" + p() + "))";
    case 6: return p() + " U (" + p() + " & F(" + p() + "))";
    case 7: return "F(" + p() + " & X(" + p() + "))";
    default: return "F(" + p() + " & F(" + p() + " & F(" + p() + ")))";
  }
}

// A random scene and a task over its propositions.
struct RandomTask {
  std::string yaml;
  ltlmp::scene::Scenario scene;
  std::string formula;
};
inline RandomTask random_task(std::mt19937& rng) {
  std::string yaml = random_scenario(rng);
  auto r = ltlmp::scene::load_scenario_string(yaml);
  INFO(yaml << r.error);
  REQUIRE(r);
  std::string f = random_formula(rng, *r.scenario);
  return {std::move(yaml), std::move(*r.scenario), std::move(f)};
}

// The abstraction edges a synergistic round might re-weight: those of a
// guide (product states) and of a random walk of `steps` from the initial
// node.
template <class Product, class Abs>
std::vector<std::pair<typename Abs::node_type, typename Abs::node_type>> reweighted_edges(
    std::mt19937& rng, const Product& p, const Abs& abs, const std::vector<typename Product::state_type>& guide,
    int steps) {
  std::vector<std::pair<typename Abs::node_type, typename Abs::node_type>> edges;
  for (std::size_t i = 1; i < guide.size(); ++i) edges.push_back({p.node(guide[i - 1]), p.node(guide[i])});
  auto v = abs.initial();
  for (int k = 0; k < steps; ++k) {
    std::vector<typename Abs::node_type> next;
    abs.for_each_successor(v, [&](typename Abs::node_type u, auto) { next.push_back(u); });
    if (next.empty()) break;
    auto u = next[std::uniform_int_distribution<std::size_t>(0, next.size() - 1)(rng)];
    edges.push_back({v, u});
    v = u;
  }
  return edges;
}

}  // namespace testing
