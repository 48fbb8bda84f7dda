// The capacity term of the carry heuristic (docs/search.md, "Capacity"):
// admissible at every reachable product state of crowded random scenes
// (checked against the exact cost to go, computed backwards over the whole
// product) under random weight changes, active on a good share of them, and
// A* with it (which reopens) returns Dijkstra's cost.
#include <cmath>
#include <map>
#include <optional>
#include <queue>
#include <random>
#include <unordered_map>

#include "helpers.hpp"
#include "random_tasks.hpp"

using namespace ltlmp;
using namespace ltlmp::product;

namespace {

// Crowded scenes: a region of two or three spots partly taken by objects no
// task names, and tasks that send two or three objects there (and maybe one
// elsewhere), so that someone has to make room.
std::string crowded_scene(std::mt19937& rng, int& named) {
  std::uniform_int_distribution<int> coin(0, 1), spots(2, 3);
  const int a = spots(rng), free = 1;
  // A third named object only in the smallest scenes (the test explores
  // the whole product).
  named = a == 2 && coin(rng) ? 3 : 2;
  const int blockers = std::uniform_int_distribution<int>(1, a - 1)(rng);
  std::string y = "name: crowded\nlocations:\n";
  for (int i = 0; i < a; ++i) y += "  - {name: A" + std::to_string(i) + ", labels: [a]}\n";
  y += "  - {name: B0, labels: [b]}\n";
  for (int i = 0; i < named + free; ++i) y += "  - {name: S" + std::to_string(i) + "}\n";
  y += "objects:\n";
  for (int o = 0; o < named; ++o) y += "  - {name: o" + std::to_string(o) + ", at: S" + std::to_string(o) + "}\n";
  for (int x = 0; x < blockers; ++x) y += "  - {name: x" + std::to_string(x) + ", at: A" + std::to_string(x) + "}\n";
  if (coin(rng)) {   // two intermediate areas: the region and B0 on N, the S spots on M
    y += "location_graph:\n  intermediate: [M, N]\n  edges: [[M, N], [B0, N]";
    for (int i = 0; i < a; ++i) y += ", [A" + std::to_string(i) + ", N]";
    for (int i = 0; i < named + free; ++i) y += ", [S" + std::to_string(i) + ", M]";
    y += "]\n";
  }
  return y;
}

std::string crowded_task(std::mt19937& rng, int named) {
  std::uniform_int_distribution<int> t(0, 4);
  auto o = [](int i) { return "o" + std::to_string(i); };
  const std::string last = named == 3 ? " & F(" + o(2) + "@a)" : "";
  switch (t(rng)) {
    case 0: return "F(" + o(0) + "@a) & F(" + o(1) + "@a)" + last;
    case 1: return "F(" + o(0) + "@a & F(" + o(1) + "@a))" + last;
    case 2: return "F(" + o(0) + "@a & " + o(1) + "@a)" + (named == 3 ? " & F(" + o(2) + "@b)" : "");
    case 3: return "F(" + o(0) + "@a) & F(" + o(1) + "@a) & (F(" + o(0) + "@b) | F(" + o(1) + "@b))";
    default: return "F(" + o(0) + "@a & F(" + o(1) + "@a & F(" + o(0) + "@b)))";
  }
}

struct Hash {
  template <class S>
  std::size_t operator()(const S& s) const noexcept { return search::state_hash(s); }
};

// Exact cost to go of every reachable product state: the whole product,
// then Dijkstra backwards from the goals.
template <class P>
std::optional<std::unordered_map<typename P::state_type, double, Hash>> cost_to_go(const P& p) {
  using S = typename P::state_type;
  std::unordered_map<S, std::uint32_t, Hash> id;
  std::vector<S> states;
  std::vector<std::vector<std::pair<std::uint32_t, double>>> in;
  auto add = [&](const S& s) {
    auto [it, fresh] = id.emplace(s, static_cast<std::uint32_t>(states.size()));
    if (fresh) { states.push_back(s); in.emplace_back(); }
    return it->second;
  };
  add(p.initial());
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (states.size() > 300'000) return std::nullopt;   // too large to check whole
    const S s = states[i];
    p.for_each_successor(s, [&](const S& t, double w) { in[add(t)].emplace_back(static_cast<std::uint32_t>(i), w); });
  }
  std::vector<double> dist(states.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (std::uint32_t i = 0; i < states.size(); ++i)
    if (p.is_goal(states[i])) { dist[i] = 0; open.emplace(0.0, i); }
  while (!open.empty()) {
    auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    for (auto [j, w] : in[i])
      if (d + w < dist[j]) { dist[j] = d + w; open.emplace(d + w, j); }
  }
  std::unordered_map<S, double, Hash> out;
  for (std::uint32_t i = 0; i < states.size(); ++i) out.emplace(states[i], dist[i]);
  return out;
}

struct Counts {
  int scenes = 0, solved = 0, active_states = 0, raised_initial = 0, checked = 0, too_large = 0;
};

template <class A>
void check(std::mt19937& rng, const scene::Scenario& s, const automaton::Dfa& dfa, const std::string& f, Counts& c) {
  A abs(s);
  Product<A> p(abs, dfa, s);
  std::uniform_real_distribution<double> amount(0.1, 4.0);
  std::uniform_int_distribution<int> coin(0, 2);
  for (int round = 0; round < 3; ++round) {
    INFO(f << " / " << abs.name() << " / round " << round << " / changed " << p.weights().num_changed());
    const CarryHeuristic<A> h(p, true, true, true), plain(p, true);
    const auto exact = cost_to_go(p);
    if (!exact) { ++c.too_large; return; }
    ++c.checked;
    for (const auto& [st, hstar] : *exact) {
      const double v = h(st);
      if (v > plain(st) + 1e-9) ++c.active_states;
      if (v > hstar + 1e-9) {
        INFO("h " << v << " (without capacity " << plain(st) << ", capacity " << h.capacity(p.node(st), p.dfa_state(st))
                  << ") > cost to go " << hstar);
        REQUIRE(v <= hstar + 1e-9);
      }
    }
    auto d = find_guide(p, Strategy::Dijkstra);
    auto a = find_guide(p, Strategy::AStar);
    auto any = find_guide(p, Strategy::Anytime);
    REQUIRE(d.status == a.status);
    if (!d) return;
    ++c.solved;
    if (h(p.initial()) > plain(p.initial()) + 1e-9) ++c.raised_initial;
    REQUIRE(a.cost == Approx(d.cost).margin(1e-9));
    REQUIRE(any.cost == Approx(d.cost).margin(1e-9));
    for (const auto& [x, y] : testing::reweighted_edges(rng, p, abs, d.states, 12)) {
      switch (coin(rng)) {
        case 0: p.raise_weight(x, y, s.num_locations() % 2 ? std::floor(amount(rng)) + 1 : amount(rng)); break;
        case 1: p.zero_weight(x, y); break;
        default: break;
      }
    }
  }
}

}  // namespace

TEST_CASE("the capacity term is admissible on crowded and random scenes under weight changes",
          "[product][admissible][capacity]") {
  std::mt19937 rng(20261217);
  Counts c;
#ifdef LTLMP_SANITIZED
  const int crowded = 12, random = 12;
#else
  const int crowded = 100, random = 100;
#endif
  for (int i = 0; i < crowded + random; ++i) {
    std::string yaml, f;
    if (i < crowded) {
      int named = 0;
      yaml = crowded_scene(rng, named);
      f = crowded_task(rng, named);
    } else {
      auto t = testing::random_task(rng);
      yaml = t.yaml;
      f = t.formula;
    }
    const auto s = testing::from_yaml(yaml);
    auto t = automaton::translate(f);
    if (!t) continue;
    ++c.scenes;
    INFO(yaml);
    check<abstraction::Manipulation>(rng, s, *t.dfa, f, c);
    check<abstraction::Naive>(rng, s, *t.dfa, f, c);
  }
  WARN("scenes " << c.scenes << ", products checked whole " << c.checked << " (too large: " << c.too_large
                 << "), solved cases " << c.solved << ", states where the capacity term raised h " << c.active_states
                 << ", raised at the initial state in " << c.raised_initial);
#ifndef LTLMP_SANITIZED
  CHECK(c.too_large < c.checked / 10);
  CHECK(c.solved > 500);
  CHECK(c.raised_initial > 50);
  CHECK(c.active_states > 10'000);
#endif
}

TEST_CASE("the capacity term counts the room the scale family's regions lack", "[product][capacity]") {
  // 20 objects in 40 locations: a has 3 spots, one taken by x0, and three
  // objects to receive; b has 3, two taken, and two to receive. Each needs
  // one departure (2 carry steps): the capacity term is 4. The seven
  // deliveries are 2 carries each (landmark carries 14) and 2 empty moves
  // but the first (approach 13): h at the start is the optimum, 31, where
  // the bound without these terms is 15.
  const auto s = testing::load("generated/scale_n20_m40.yaml");
  const auto dfa = testing::dfa_of(*s.task("deliver"));
  abstraction::BasicManipulation<abstraction::NodeWords<4>> abs(s);
  Product<decltype(abs)> p(abs, dfa, s);
  const CarryHeuristic<decltype(abs)> h(p, true, true, true), plain(p, true);
  REQUIRE(h.capacity_active());
  CHECK(h.capacity(p.node(p.initial()), p.dfa_state(p.initial())) == 4);
  CHECK(plain(p.initial()) == 15);
  CHECK(h(p.initial()) == 31);
}
