#include <catch2/catch.hpp>

#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <ltlmp/search/best_first.hpp>
#include <ltlmp/search/greedy_search.hpp>

#include "random_graph.hpp"

using namespace ltlmp::search;

namespace {
using ltlmp::test::RandomGraph;
using ltlmp::test::make;
using ltlmp::test::distances_to_goal;
static_assert(ImplicitGraph<RandomGraph>);

double bellman_ford(const RandomGraph& g) {
  std::vector<double> d{0.0};
  d.resize(g.adj.size(), kInfinity);
  for (std::size_t it = 0; it < g.adj.size(); ++it)
    for (std::size_t u = 0; u < g.adj.size(); ++u)
      for (auto [t, c] : g.adj[u]) d[t] = std::min(d[t], d[u] + c);
  return d[g.goal];
}

// An infinite chain.
struct Chain {
  using state_type = std::uint64_t;
  state_type initial() const { return 0; }
  bool is_goal(state_type) const { return false; }
  template <class F> void for_each_successor(state_type s, F&& f) const { f(s + 1, 1.0); }
};

struct CountingVisitor {
  std::uint64_t examined = 0, generated = 0;
  void examine(std::uint64_t, double) { ++examined; }
  void generate(std::uint64_t, std::uint64_t, double) { ++generated; }
};
}  // namespace

TEST_CASE("Dijkstra finds least costs on random graphs, the path is valid", "[search]") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    RandomGraph g = make(rng, 40);
    const double want = bellman_ford(g);
    auto r = best_first(g);
    if (want == kInfinity) {
      CHECK(r.status == Status::Infeasible);
      continue;
    }
    REQUIRE(r.status == Status::Solved);
    CHECK(r.cost == want);
    REQUIRE(r.path.front() == 0);
    REQUIRE(r.path.back() == g.goal);
    double c = 0;
    for (std::size_t i = 1; i < r.path.size(); ++i) {
      double best = kInfinity;
      for (auto [t, w] : g.adj[r.path[i - 1]]) if (t == r.path[i]) best = std::min(best, w);
      REQUIRE(best < kInfinity);
      c += best;
    }
    CHECK(c == want);
  }
}

TEST_CASE("A* with an exact heuristic, weighted A* bound, greedy", "[search]") {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    RandomGraph g = make(rng, 30);
    // exact distances to the goal are consistent
    const std::vector<double> h = distances_to_goal(g);
    auto H = [&](std::uint64_t s) { return h[s]; };
    auto d = best_first(g);
    auto a = best_first(g, H, AStar{});
    auto w = best_first(g, H, WeightedAStar{3.0});
    auto gr = best_first(g, H, Greedy{});
    REQUIRE(d.status == a.status);
    REQUIRE(d.status == gr.status);
    if (!d) continue;
    CHECK(a.cost == d.cost);
    CHECK(w.cost <= 3.0 * d.cost + 1e-9);
    CHECK(a.stats.expanded <= d.stats.expanded);
  }
}

TEST_CASE("visitor hooks and statistics", "[search]") {
  std::mt19937 rng(3);
  RandomGraph g = make(rng, 50);
  g.goal = 1u << 30;   // unreachable: exhausts
  CountingVisitor v;
  auto r = best_first(g, ZeroHeuristic{}, Dijkstra{}, StopCondition{}, v);
  CHECK(r.status == Status::Infeasible);
  CHECK(v.examined == r.stats.expanded);
  CHECK(v.generated == r.stats.generated);
  CHECK(r.stats.stored >= r.stats.expanded);
  CHECK(r.stats.bytes_per_node > 0);
  auto all = explore_all(g);
  CHECK(all.stored == r.stats.stored);
}

TEST_CASE("stop conditions: node budget", "[search]") {
  Chain chain;
  auto r = best_first(chain, ZeroHeuristic{}, Dijkstra{}, StopCondition::nodes(1000));
  CHECK(r.status == Status::Stopped);
  CHECK(r.stats.stored <= 1002);
  auto t = best_first(chain, ZeroHeuristic{}, Dijkstra{}, StopCondition::time(0.05));
  CHECK(t.status == Status::Stopped);
}

TEST_CASE("state registry: ids are dense and stable", "[search]") {
  StateRegistry<std::uint64_t> reg;
  for (std::uint64_t i = 0; i < 100000; ++i) REQUIRE(reg.insert(i * 7919).first == i);
  for (std::uint64_t i = 0; i < 100000; ++i) {
    auto [id, fresh] = reg.insert(i * 7919);
    REQUIRE(id == i);
    REQUIRE_FALSE(fresh);
  }
  CHECK(reg.size() == 100000);
}

TEST_CASE("state registry: ids outgrow their first width, a full registry says so", "[search]") {
  StateRegistry<std::uint64_t> reg(10);   // 10-bit ids at first: widened past 1023 states
  for (std::uint64_t i = 0; i < 5000; ++i) REQUIRE(reg.insert(i * 104729 + 3).first == i);
  for (std::uint64_t i = 0; i < 5000; ++i) REQUIRE(reg.insert(i * 104729 + 3) == std::pair<StateId, bool>{StateId(i), false});
  StateRegistry<Words<3>> small(27, 100);
  for (std::uint64_t i = 0; i < 100; ++i) REQUIRE(small.insert(Words<3>{{i, ~i, i * i}}).second);
  CHECK(small.insert(Words<3>{{1000, 0, 0}}).first == kNoState);
  CHECK(small.insert(Words<3>{{7, ~std::uint64_t{7}, 49}}).first == 7);   // known states still found
}

TEST_CASE("stop conditions: memory budget, with its reason and the peak", "[search]") {
  Chain chain;
  auto r = best_first(chain, ZeroHeuristic{}, Dijkstra{}, StopCondition::memory(4u << 20));
  CHECK(r.status == Status::Stopped);
  CHECK(r.stats.stop_reason == StopReason::Memory);
  CHECK(r.stats.peak_bytes > 0);
  CHECK(r.stats.peak_bytes <= (4u << 20) + (1u << 20));
  CHECK(std::string(to_string(r.status, r.stats.stop_reason)) == "stopped");
  CHECK(describe(StopReason::Memory, StopCondition::memory(4u << 20)).find("--max-memory") != std::string::npos);
  auto t = best_first(chain, ZeroHeuristic{}, Dijkstra{}, StopCondition::time(0.02));
  CHECK(t.stats.stop_reason == StopReason::Time);
  CHECK(std::string(to_string(t.status, t.stats.stop_reason)) == "timeout");
}

TEST_CASE("greedy search: finds a goal, prefers the heuristic's plan, stops on budgets", "[search]") {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    RandomGraph g = make(rng, 40);
    const std::vector<double> h = distances_to_goal(g);
    auto H = [&](std::uint64_t s) { return h[s]; };
    auto d = best_first(g);
    auto gr = greedy_search(g, H);
    REQUIRE(d.status == gr.status);
    if (!d) continue;
    REQUIRE(gr.path.front() == 0);
    REQUIRE(gr.path.back() == g.goal);
    // a path of the graph, and what it costs (least parallel edge)
    double c = 0;
    for (std::size_t i = 1; i < gr.path.size(); ++i) {
      double best = kInfinity;
      for (auto [t, w] : g.adj[gr.path[i - 1]]) if (t == gr.path[i]) best = std::min(best, w);
      REQUIRE(best < kInfinity);
      c += best;
    }
    CHECK(c <= gr.cost);
    CHECK(gr.cost >= d.cost);
    // with the exact distance it expands little: the preferred list follows the plan
    CHECK(gr.stats.expanded <= d.stats.expanded);
  }
  Chain chain;
  auto r = greedy_search(chain, [](std::uint64_t s) { return 1e9 - static_cast<double>(s); }, StopCondition::nodes(500));
  CHECK(r.status == Status::Stopped);
  CHECK(r.stats.stop_reason == StopReason::Stored);
}
