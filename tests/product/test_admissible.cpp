// A* with the carry heuristic must return Dijkstra's cost on random scenarios
// and tasks, under random sequences of the synergistic layer's weight changes
// (raise the transitions of a "failed" segment, zero those of a "solved" one).
#include <cmath>
#include <random>

#include "helpers.hpp"
#include "random_tasks.hpp"

using namespace ltlmp;
using namespace ltlmp::product;

namespace {

int blocking_active = 0;   // cases where the blocking penalty raised h at the initial state

template <class A>
void compare(std::mt19937& rng, const scene::Scenario& s, const automaton::Dfa& dfa, const std::string& f,
             int& solved_cases) {
  A abs(s);
  Product<A> p(abs, dfa, s);
  std::uniform_real_distribution<double> amount(0.1, 4.0);
  std::uniform_int_distribution<int> coin(0, 2);
  for (int round = 0; round < 4; ++round) {
    auto d = find_guide(p, Strategy::Dijkstra);
    auto a = find_guide(p, Strategy::AStar);
    auto w = find_guide(p, Strategy::WeightedAStar, 1.5);
    auto g = find_guide(p, Strategy::Greedy);
    auto any = find_guide(p, Strategy::Anytime);
    // A* with the blocking penalty (what weighted A* and greedy use) is optimal too.
    CarryHeuristic<A> hb(p, true);
    auto ab = search::best_first(p, hb, search::AStar{});
    INFO(f << " / " << abs.name() << " / round " << round << " / changed " << p.weights().num_changed());
    REQUIRE(d.status == a.status);
    REQUIRE(d.status == w.status);
    REQUIRE(d.status == g.status);
    REQUIRE((d.status == search::Status::Solved) == bool(ab));
    if (!d) return;
    if (hb(p.initial()) > CarryHeuristic<A>(p)(p.initial())) ++blocking_active;
    ++solved_cases;
    REQUIRE(a.cost == Approx(d.cost).margin(1e-9));
    REQUIRE(ab.cost == Approx(d.cost).margin(1e-9));
    REQUIRE(any.cost == Approx(d.cost).margin(1e-9));   // its last round is A*
    CHECK(w.cost <= 1.5 * d.cost + 1e-9);
    // Weight changes along the guide (segments = random runs of transitions)
    // and along a random walk of the abstraction.
    for (const auto& [x, y] : testing::reweighted_edges(rng, p, abs, d.states, 12)) {
      switch (coin(rng)) {
        case 0:   // integral raises keep the bucket queue in use, fractional ones switch to the heap
          p.raise_weight(x, y, s.num_locations() % 2 ? std::floor(amount(rng)) + 1 : amount(rng));
          break;
        case 1: p.zero_weight(x, y); break;
        default: break;
      }
    }
  }
}

}  // namespace

TEST_CASE("A* cost equals Dijkstra cost on random scenarios under random weight changes", "[product][admissible]") {
  std::mt19937 rng(20150526);
  int scenarios = 0, solved_cases = 0;
  while (scenarios < 250) {
    const testing::RandomTask task = testing::random_task(rng);
    const auto& s = task.scene;
    const std::string& f = task.formula;
    const std::string& yaml = task.yaml;
    auto t = automaton::translate(f);
    if (!t) continue;
    ++scenarios;
    INFO(yaml);
    compare<abstraction::Manipulation>(rng, s, *t.dfa, f, solved_cases);
    compare<abstraction::Naive>(rng, s, *t.dfa, f, solved_cases);
  }
  CHECK(solved_cases > 1000);
  CHECK(blocking_active > 50);
  WARN("solved cases " << solved_cases << ", blocking penalty active at the start in " << blocking_active);
}

TEST_CASE("the carry heuristic is informative on PR2-2 phi3", "[product][admissible]") {
  auto s = testing::load("generated/pr2_2_k3.yaml");
  abstraction::Manipulation abs(s);
  auto dfa = testing::dfa_of(*s.task("phi3"));
  Product<abstraction::Manipulation> p(abs, dfa, s);
  CarryHeuristic<abstraction::Manipulation> h(p);
  auto d = find_guide(p, Strategy::Dijkstra);
  REQUIRE(d);
  CHECK(h(p.initial()) <= d.cost);
  CHECK(h(p.initial()) >= 6);   // three carries of two HOLD moves each
}

TEST_CASE("the blocking penalty: greedy is optimal on PR2-2 phi3 and Baxter phi4", "[product][admissible]") {
  auto check = [](const std::string& file, const std::string& task, double k) {
    auto s = testing::load(file);
    auto dfa = testing::dfa_of(*s.task(task));
    auto run = [&](auto abs) {
      using A = decltype(abs);
      Product<A> p(abs, dfa, s);
      auto a = find_guide(p, Strategy::AStar);
      auto g = find_guide(p, Strategy::Greedy);
      auto w = find_guide(p, Strategy::WeightedAStar, 2.0);
      INFO(file << " / " << abs.name());
      REQUIRE(a);
      CHECK(g.cost == a.cost);
      // Weighted A* (w = 2) is optimal on Baxter; on PR2-2 it still clears
      // the customer-1 location after serving customer k (docs/search.md).
      CHECK(w.cost <= a.cost + k);
      CarryHeuristic<A> h(p), hb(p, true);
      CHECK(hb(p.initial()) <= a.cost);
      CHECK(hb(p.initial()) >= h(p.initial()));
    };
    run(abstraction::Manipulation(s));
    run(abstraction::Naive(s));
  };
  for (int k = 2; k <= 6; ++k) check("generated/pr2_2_k" + std::to_string(k) + ".yaml", "phi3", 2);
  check("baxter.yaml", "phi4", 0);
}
