// Tasks too large for an explicit DFA (issue: lazy automata): the product
// and every strategy on the on-the-fly tier give the explicit tier's costs,
// A* with the mandatory-proposition heuristic stays optimal (= Dijkstra)
// under the synergistic layer's weight changes, and the PR2-2 family plans
// far beyond where an explicit DFA can be built.
#include <random>

#include <ltlmp/product/dispatch.hpp>
#include <ltlmp/product/mandatory_heuristic.hpp>

#include "helpers.hpp"
#include "random_tasks.hpp"

using namespace ltlmp;
using namespace ltlmp::product;
using automaton::Semantics;
using automaton::Tier;
using search::Status;

namespace {

automaton::Dfa tier_of(const std::string& f, Semantics sem, Tier tier) {
  auto t = automaton::translate(f, sem, tier);
  INFO(t.error);
  REQUIRE(t);
  return *t.dfa;
}

// The same task on both tiers, the same weight changes applied to both.
template <class A>
void compare(std::mt19937& rng, const scene::Scenario& s, const std::string& f, Semantics sem, int& solved) {
  const automaton::Dfa ex = tier_of(f, sem, Tier::Explicit), lz = tier_of(f, sem, Tier::Lazy);
  REQUIRE(lz.on_the_fly());
  A abs(s);
  Product<A> pe(abs, ex, s), pl(abs, lz, s);
  std::uniform_real_distribution<double> amount(0.1, 4.0);
  std::uniform_int_distribution<int> coin(0, 2);
  for (int round = 0; round < 3; ++round) {
    auto d = find_guide(pe, Strategy::Dijkstra);
    auto ld = find_guide(pl, Strategy::Dijkstra);
    auto la = find_guide(pl, Strategy::AStar);
    auto lw = find_guide(pl, Strategy::WeightedAStar, 1.5);
    auto lg = find_guide(pl, Strategy::Greedy);
    auto lany = find_guide(pl, Strategy::Anytime);
    auto lb = find_guide(pl, Strategy::BglAStar);
    // The heuristic on the explicit tier (exact mandatory sets) is optimal too.
    auto ea = search::best_first(pe, MandatoryHeuristic<A>(pe), search::AStarReopening{});
    INFO(f << " / " << to_string(sem) << " / " << abs.name() << " / round " << round);
    REQUIRE(ld.status == d.status);
    REQUIRE(la.status == d.status);
    REQUIRE(lw.status == d.status);
    REQUIRE(lg.status == d.status);
    REQUIRE(lany.status == d.status);
    REQUIRE(lb.status == d.status);
    REQUIRE(bool(ea) == bool(d));
    if (!d) return;
    ++solved;
    REQUIRE(ld.cost == Approx(d.cost).margin(1e-9));
    REQUIRE(la.cost == Approx(d.cost).margin(1e-9));
    REQUIRE(la.optimal);
    REQUIRE(lany.cost == Approx(d.cost).margin(1e-9));
    REQUIRE(lany.optimal);
    REQUIRE(lb.cost == Approx(d.cost).margin(1e-9));
    REQUIRE(ea.cost == Approx(d.cost).margin(1e-9));
    CHECK(lw.cost <= 1.5 * d.cost + 1e-9);
    CHECK(lg.cost >= d.cost - 1e-9);
    CHECK(MandatoryHeuristic<A>(pl)(pl.initial()) <= d.cost + 1e-9);
    // The lazy guide replays on the explicit DFA to acceptance.
    automaton::State q = ex.initial();
    for (std::size_t i = 0; i < la.states.size(); ++i) {
      const auto v = pl.node(la.states[i]);
      if (i == 0 || pl.letter(v) != pl.letter(pl.node(la.states[i - 1]))) q = ex.step(q, pl.letter(v));
    }
    CHECK(ex.accepting(q));
    // Weight changes along the guide and along a random walk.
    for (const auto& [x, y] : testing::reweighted_edges(rng, pe, abs, d.states, 10)) {
      const int c = coin(rng);
      const double a = s.num_locations() % 2 ? std::floor(amount(rng)) + 1 : amount(rng);
      if (c == 0) pe.raise_weight(x, y, a), pl.raise_weight(x, y, a);
      if (c == 1) pe.zero_weight(x, y), pl.zero_weight(x, y);
    }
  }
}

}  // namespace

TEST_CASE("lazy automata: every strategy gives the explicit tier's cost, A* = Dijkstra, under weight changes",
          "[product][lazy]") {
  std::mt19937 rng(20261215);
  int scenarios = 0, solved = 0;
  while (scenarios < 160) {
    const testing::RandomTask task = testing::random_task(rng);
    const auto& s = task.scene;
    const std::string& f = task.formula;
    const std::string& yaml = task.yaml;
    const Semantics sem = scenarios % 4 == 3 ? Semantics::Ltlf : Semantics::CoSafe;
    if (!automaton::translate(f, sem)) continue;
    ++scenarios;
    INFO(yaml);
    compare<abstraction::Manipulation>(rng, s, f, sem, solved);
    compare<abstraction::Naive>(rng, s, f, sem, solved);
  }
  CHECK(solved > 500);
}

TEST_CASE("lazy automata on the PR2-2 family: the thesis' costs where explicit works, and beyond it",
          "[product][lazy]") {
  for (int k : {2, 4, 6, 8}) {
    auto s = testing::load("generated/pr2_2_k" + std::to_string(k) + ".yaml");
    for (const char* task : {"phi3", "phi2", "mix"}) {
      const std::string f = *s.task(task);
      const automaton::Dfa lz = tier_of(f, Semantics::CoSafe, Tier::Lazy);
      abstraction::Manipulation abs(s);
      Product<abstraction::Manipulation> pl(abs, lz, s);
      INFO("k = " << k << ", " << task);
      auto a = find_guide(pl, Strategy::AStar);
      REQUIRE(a.optimal);
      if (std::string(task) == "phi3") CHECK(a.initial_cost == 2 * k + 5);   // thesis Table 5.1
      // The explicit tier (the carry heuristic's A*) where it is quick: phi2
      // has 6,562 states at k = 8, and A* on mix needs seconds there.
      if ((std::string(task) == "phi2" && k > 4) || (std::string(task) == "mix" && k > 6)) continue;
      const automaton::Dfa ex = tier_of(f, Semantics::CoSafe, Tier::Explicit);
      Product<abstraction::Manipulation> pe(abs, ex, s);
      auto e = find_guide(pe, Strategy::AStar);
      CHECK(a.cost == e.cost);
      CHECK(lz.num_states() < ex.num_states() + 2);
    }
  }
  // Beyond any explicit DFA: 2^24 states for phi3, about 3^24 for phi2.
  auto s = testing::load("generated/pr2_2_k24.yaml");
  for (const char* task : {"phi3", "phi2", "mix"}) {
    const std::string f = *s.task(task);
    const automaton::Dfa d = tier_of(f, Semantics::CoSafe, Tier::Auto);
    REQUIRE(d.on_the_fly());
    with_abstraction("manipulation", s, d, [&]<class A>() {
      A abs(s);
      Product<A> p(abs, d, s);
      INFO(task);
      auto a = find_guide(p, Strategy::AStar);
      REQUIRE(a.optimal);
      if (std::string(task) == "phi3") CHECK(a.initial_cost == 2 * 24 + 5);
      auto g = find_guide(p, Strategy::Greedy);
      REQUIRE(g);
      CHECK(g.cost >= a.cost);
      CHECK(a.stats.stored < 100000);
      CHECK(d.num_states() < 1000);
      auto ff = *ltl::parse(f).formula;
      CHECK(testing::good_prefix(ff, testing::word_of(s, ff, a.steps)));
    });
  }
}

TEST_CASE("lazy automata: a full DFA-state field stops the search and says so", "[product][lazy]") {
  auto s = testing::load("generated/pr2_2_k4.yaml");
  const automaton::Dfa d = tier_of(*s.task("phi3"), Semantics::CoSafe, Tier::Lazy);
  abstraction::Manipulation abs(s);
  // PR2-2 leaves the field every free bit of the word, up to 31.
  Product<abstraction::Manipulation> p(abs, d, s);
  CHECK(p.automaton_limit() == (std::uint64_t{1} << kMaxStateBits));
  auto ok = find_guide(p, Strategy::Dijkstra);
  CHECK(ok.optimal);
  CHECK_FALSE(p.automaton_full());
  // Three bits hold 8 of the 17 states Dijkstra meets: the search stops,
  // names the automaton, and claims nothing.
  const automaton::Dfa d2 = tier_of(*s.task("phi3"), Semantics::CoSafe, Tier::Lazy);
  Product<abstraction::Manipulation> small(abs, d2, s, 3);
  CHECK(small.automaton_limit() == 8);
  for (Strategy st : {Strategy::Dijkstra, Strategy::AStar, Strategy::Greedy}) {
    auto g = find_guide(small, st);
    INFO(to_string(st));
    if (st == Strategy::Dijkstra) REQUIRE(small.automaton_full());
    if (!small.automaton_full()) {   // A* and greedy may stay within the 8 numbers
      REQUIRE(g);
      CHECK(g.cost >= ok.cost);
    } else if (g) {
      CHECK_FALSE(g.optimal);
      CHECK(g.cost >= ok.cost);
    } else {
      CHECK(g.status == Status::Stopped);
      CHECK(g.stats.stop_reason == search::StopReason::Automaton);
    }
  }
  CHECK(search::describe(search::StopReason::Automaton, {}).find("automaton") != std::string::npos);
}
