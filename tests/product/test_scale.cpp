// Scenes of realistic size (issue: scale): product states of several words,
// symmetry reduction, the satisficing searches, budgets.
#include <cmath>
#include <random>

#include <ltlmp/product/dispatch.hpp>
#include <ltlmp/product/reduced.hpp>
#include <ltlmp/product/rollout_heuristic.hpp>
#include <ltlmp/product/symmetry.hpp>

#include "helpers.hpp"

using namespace ltlmp;
using namespace ltlmp::product;
using search::Status;

namespace {

using Wide = abstraction::BasicManipulation<abstraction::NodeWords<abstraction::kMaxWords>>;

// Every check a guide must pass, independent of its node width: the explicit
// steps are manipulation-abstraction edges from the initial node, the word
// is a good prefix of the formula (independent evaluator), the reported
// initial cost is the steps' cost.
template <class G>
void check_replay(const scene::Scenario& s, const std::string& formula, const G& g) {
  REQUIRE(g.status == Status::Solved);
  Wide m(s);
  CHECK(g.steps.front().step == m.decode(m.initial()));
  for (std::size_t i = 1; i < g.steps.size(); ++i) {
    bool edge = false;
    const auto to = m.encode(g.steps[i].step);
    m.for_each_successor(m.encode(g.steps[i - 1].step), [&](const Wide::node_type& y, abstraction::Rule) { edge |= y == to; });
    INFO("step " << i);
    REQUIRE(edge);
  }
  CHECK(g.initial_cost == initial_cost(g.steps));
  auto f = *ltl::parse(formula).formula;
  CHECK(testing::good_prefix(f, testing::word_of(s, f, g.steps)));
}

std::string family(const std::string& name) { return "generated/" + name + ".yaml"; }

}  // namespace

TEST_CASE("product states of several words: the same product as in one word", "[product][scale]") {
  // PR2-2 k = 3 fits one word; forced into two and four it must be the same
  // graph: same |P| anchor, same optimal costs.
  auto s = testing::load("generated/pr2_2_k3.yaml");
  auto dfa = testing::dfa_of(*s.task("phi3"));
  auto run = [&](auto abs) {
    using A = decltype(abs);
    Product<A> p(abs, dfa, s);
    CHECK(search::explore_all(p).stored == 273564);
    GuideOptions o;
    o.strategy = Strategy::Dijkstra;
    o.symmetry = false;
    auto d = find_guide(p, o);
    auto a = find_guide(p, Strategy::AStar);
    CHECK(d.cost == 11);
    CHECK(a.cost == 11);
    CHECK(a.optimal);
    check_replay(s, *s.task("phi3"), a);
  };
  run(abstraction::BasicManipulation<abstraction::NodeWords<1>>(s));
  run(abstraction::BasicManipulation<abstraction::NodeWords<2>>(s));
  run(abstraction::BasicManipulation<abstraction::NodeWords<4>>(s));
}

TEST_CASE("the state width is chosen from the scene, what cannot be packed is refused by name", "[product][scale]") {
  struct Case {
    const char* file;
    unsigned words;
  };
  for (auto [file, words] : {Case{"generated/scale_n8_m16.yaml", 1}, Case{"generated/scale_n10_m20.yaml", 2},
                             Case{"generated/scale_n16_m32.yaml", 2}, Case{"generated/scale_n24_m48.yaml", 3}}) {
    auto s = testing::load(file);
    auto dfa = testing::dfa_of(*s.task("deliver"));
    INFO(file);
    CHECK(state_words(s, dfa, 2) == words);
    unsigned used = with_abstraction("manipulation", s, dfa, [&]<class A>() { return A::kWords; });
    CHECK(used == words);
  }
  // Past four words the widths are 8 and 16.
  for (auto [file, width] : {Case{"generated/scale_n32_m64.yaml", 4}, Case{"generated/scale_n48_m96.yaml", 8},
                             Case{"generated/aisle_n64_m128.yaml", 16}}) {
    auto s = testing::load(file);
    auto dfa = testing::dfa_of(*s.task("deliver"));
    INFO(file);
    const unsigned words = state_words(s, dfa, 2);
    CHECK(abstraction::node_width(words) == width);
    CHECK((width <= 4 ? words == width : words > width / 2));
    unsigned used = with_abstraction("manipulation", s, dfa, [&]<class A>() { return A::kWords; });
    CHECK(used == width);
  }
  // 150 objects in 300 locations: 150 x 9 bits alone exceed 1024.
  std::string y = "locations:\n";
  for (int i = 0; i < 300; ++i) y += "  - {name: L" + std::to_string(i) + "}\n";
  y += "objects:\n";
  for (int i = 0; i < 150; ++i) y += "  - {name: o" + std::to_string(i) + ", at: L" + std::to_string(i) + "}\n";
  auto s = testing::from_yaml(y);
  auto dfa = testing::dfa_of("F(o0@L100)");
  try {
    with_abstraction("manipulation", s, dfa, [&]<class A>() { return 0; });
    FAIL("no error");
  } catch (const std::length_error& e) {
    const std::string msg = e.what();
    CHECK(msg.find("needs 1370 bits (150 objects x 9 bits") != std::string::npos);
    CHECK(msg.find("at most 16 words (1024 bits") != std::string::npos);
  }
  CHECK_THROWS_AS(with_abstraction("pddl", s, dfa, [&]<class A>() { return 0; }), std::invalid_argument);
}

TEST_CASE("symmetry: interchangeable objects and twin locations", "[product][scale]") {
  auto s = testing::load("generated/pr2_2_k3.yaml");
  auto dfa = testing::dfa_of(*s.task("phi3"));
  abstraction::Manipulation abs(s);
  Product<abstraction::Manipulation> p(abs, dfa, s);
  Symmetry<abstraction::Manipulation> sym(p);
  // phi3 names only the snack: drink1, drink2 and the tip jar are
  // interchangeable; P1 P2 and each customer's two spots are twins.
  CHECK(sym.interchangeable_objects() == std::vector<std::uint32_t>{1, 2, 3});
  CHECK(sym.location_classes().size() == 4);
  // Canonical forms are idempotent and shared by the members of an orbit.
  const auto v0 = abs.initial();
  const auto c0 = sym.canonical(v0);
  CHECK(sym.canonical(c0) == c0);
  auto swapped = abs.with_object_location(abs.with_object_location(v0, 2, 3), 3, 2);   // drink2 <-> tipjar
  CHECK(sym.canonical(swapped) == c0);
  // A changed weight pins what its nodes touch: no object symmetry, and the
  // touched locations leave their classes.
  p.raise_weight(v0, abs.with_ee(v0, 0), 2.0);
  Symmetry<abstraction::Manipulation> cut(p);
  CHECK(cut.interchangeable_objects().empty());
  for (const auto& cls : cut.location_classes())
    for (auto l : cls) CHECK((l != 0 && l != 1 && l != 2 && l != 3));
}

TEST_CASE("symmetry reduction is exact: same costs as the plain product, under weight changes", "[product][scale]") {
  // Random scenes with unlabelled spots and objects the task never names,
  // so that the reduction has something to do.
  std::mt19937 rng(777);
  int cases = 0, reduced_smaller = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::uniform_int_distribution<int> nl(4, 6), extra(1, 2), coin(0, 1);
    const int L = nl(rng), O = std::min(L - 1, 2 + extra(rng));
    std::string y = "locations:\n";
    for (int i = 0; i < L; ++i) y += "  - {name: L" + std::to_string(i) + (i < 2 ? ", labels: [a]}\n" : "}\n");
    y += "objects:\n";
    std::vector<int> at(L);
    for (int i = 0; i < L; ++i) at[i] = i;
    std::shuffle(at.begin(), at.end(), rng);
    for (int o = 0; o < O; ++o) y += "  - {name: o" + std::to_string(o) + ", at: L" + std::to_string(at[o]) + "}\n";
    if (trial % 3 == 2) {   // two intermediate areas: fewer twins
      y += "location_graph:\n  intermediate: [M, N]\n  edges: [[M, N]";
      for (int i = 0; i < L; ++i) y += std::string(", [L") + std::to_string(i) + (i % 2 ? ", M]" : ", N]");
      y += "]\n";
    }
    auto s = testing::from_yaml(y);
    const char* tasks[] = {"F(o0@a & F(o1@a))", "F(o0@a) & F(o1@a)", "!o1@a U (o0@a & F(o1@a))", "F(o0@a & o1@a)"};
    const std::string f = tasks[std::uniform_int_distribution<int>(0, 3)(rng)];
    auto dfa = testing::dfa_of(f);
    auto run = [&](auto abs) {
      using A = decltype(abs);
      Product<A> p(abs, dfa, s);
      std::uniform_real_distribution<double> amount(0.5, 3.0);
      for (int round = 0; round < 3; ++round) {
        GuideOptions plain;
        plain.strategy = Strategy::Dijkstra;
        plain.symmetry = false;
        auto d = find_guide(p, plain);
        auto dr = find_guide(p, Strategy::Dijkstra);
        auto ar = find_guide(p, Strategy::AStar);
        INFO(y << f << " / " << abs.name() << " / round " << round);
        REQUIRE(d.status == dr.status);
        REQUIRE(d.status == ar.status);
        if (!d) break;
        ++cases;
        CHECK(dr.cost == Approx(d.cost).margin(1e-9));
        CHECK(ar.cost == Approx(d.cost).margin(1e-9));
        if (dr.stats.stored < d.stats.stored) ++reduced_smaller;
        check_replay(s, f, dr);
        // the synergistic layer's changes, along the guide
        for (std::size_t i = 1; i < d.states.size(); ++i) {
          const auto a = p.node(d.states[i - 1]), b = p.node(d.states[i]);
          if (coin(rng)) p.raise_weight(a, b, amount(rng));
          else p.zero_weight(a, b);
        }
      }
    };
    run(abstraction::Manipulation(s));
    run(abstraction::Naive(s));
  }
  CHECK(cases > 200);
  CHECK(reduced_smaller > 80);
}

TEST_CASE("scale family: greedy plans every instance, anytime and A* agree on the optimum", "[product][scale]") {
  for (const char* name : {"scale_n6_m12", "scale_n8_m16", "aisle_n8_m16", "scale_n9_m16", "scale_n10_m20",
                           "scale_n12_m24", "aisle_n12_m24", "scale_n16_m32", "aisle_n16_m32", "scale_n24_m48"}) {
    auto s = testing::load(family(name));
    const std::string f = *s.task("deliver");
    auto dfa = testing::dfa_of(f);
    with_abstraction("manipulation", s, dfa, [&]<class A>() {
      A abs(s);
      Product<A> p(abs, dfa, s);
      INFO(name);
      auto g = find_guide(p, Strategy::Greedy);
      check_replay(s, f, g);
      CHECK(g.stats.expanded < 10 * g.steps.size());   // it does not wander
      if (s.num_objects() <= 9) {
        auto a = find_guide(p, Strategy::AStar);
        auto any = find_guide(p, Strategy::Anytime);
        REQUIRE(a.optimal);
        REQUIRE(any.optimal);
        CHECK(any.cost == a.cost);
        CHECK(g.cost >= a.cost);
        check_replay(s, f, any);
      }
    });
  }
}

TEST_CASE("the rollout heuristic: 0 at goals, finite where a plan exists, exact on a lone delivery", "[product][scale]") {
  auto s = testing::from_yaml("locations:\n  - {name: A, labels: [a]}\n  - {name: B}\n  - {name: C}\n"
                              "objects:\n  - {name: o, at: B}\n  - {name: x, at: A}\n");
  auto dfa = testing::dfa_of("F(o@a)");
  abstraction::Manipulation abs(s);
  Product<abstraction::Manipulation> p(abs, dfa, s);
  RolloutHeuristic<abstraction::Manipulation> h(p);
  auto a = find_guide(p, Strategy::AStar);
  REQUIRE(a);
  // The policy: clear A (move to A, carry x to C), move to o, carry it to A:
  // 1 + 2 + 2 + 2 = 7 = the optimum.
  CHECK(a.cost == 7);
  CHECK(h(p.initial()) == 7);
  CHECK(h(a.states.back()) == 0);
}

TEST_CASE("budgets: a search that reaches one stops and says which", "[product][scale]") {
  auto s = testing::load("generated/scale_n16_m32.yaml");
  auto dfa = testing::dfa_of(*s.task("deliver"));
  with_abstraction("manipulation", s, dfa, [&]<class A>() {
    A abs(s);
    Product<A> p(abs, dfa, s);
    GuideOptions o;
    o.strategy = Strategy::Dijkstra;
    o.stop.max_memory_bytes = 8u << 20;
    auto g = find_guide(p, o);
    CHECK(g.status == Status::Stopped);
    CHECK(g.stats.stop_reason == search::StopReason::Memory);
    CHECK(g.stats.peak_bytes <= o.stop.max_memory_bytes + (1u << 20));   // measured every 1024 expansions
    CHECK(std::string(search::to_string(g.status, g.stats.stop_reason)) == "stopped");
    o.stop = search::StopCondition::nodes(5000);
    g = find_guide(p, o);
    CHECK(g.stats.stop_reason == search::StopReason::Stored);
    o.stop = search::StopCondition::time(0.05);
    g = find_guide(p, o);
    CHECK(g.stats.stop_reason == search::StopReason::Time);
    CHECK(std::string(search::to_string(g.status, g.stats.stop_reason)) == "timeout");
  });
  // Anytime keeps its first guide when a budget cuts its improvement short
  // (the aisle variant: A* needs some 20 s to prove its optimum).
  auto big = testing::load("generated/aisle_n24_m48.yaml");
  auto dfa24 = testing::dfa_of(*big.task("deliver"));
  with_abstraction("manipulation", big, dfa24, [&]<class A>() {
    A abs(big);
    Product<A> p(abs, dfa24, big);
    GuideOptions o;
    o.strategy = Strategy::Anytime;
    o.stop = search::StopCondition::time(2.0);
    auto g = find_guide(p, o);
    CHECK(g.status == Status::Solved);
    CHECK_FALSE(g.optimal);
    CHECK(g.stats.stop_reason == search::StopReason::Time);
  });
}

TEST_CASE("auto, the default: A*'s proven optimum on PR2-2 k <= 8, a replayable guide on every scale scene",
          "[product][scale]") {
  // Auto's guide on a scene within a budget, and A*'s (60 s) beside it.
  auto run = [](const scene::Scenario& s, const std::string& formula, double budget, auto&& check) {
    auto dfa = testing::dfa_of(formula);
    with_abstraction("manipulation", s, dfa, [&]<class A>() {
      const A abs(s);
      const Product<A> p(abs, dfa, s);
      GuideOptions o;
      o.strategy = Strategy::Auto;
      o.stop.time_limit_s = budget;
      const auto g = find_guide(p, o);
      check_replay(s, formula, g);
      GuideOptions ao;
      ao.strategy = Strategy::AStar;
      ao.stop.time_limit_s = 60;
      check(g, [&] { return find_guide(p, ao); });
      return 0;
    });
  };
  for (int k = 2; k <= 8; ++k) {
    INFO("PR2-2 k = " << k);
    auto s = testing::load("generated/pr2_2_k" + std::to_string(k) + ".yaml");
    run(s, *s.task("phi3"), 30, [](const auto& g, auto astar) {
      CHECK(g.optimal);
      CHECK(g.cost == astar().cost);
    });
  }
  // The scale family: A* cannot prove the larger ones in its quarter second;
  // auto still returns greedy's guide (or better) well within the budget,
  // and calls it optimal only when it is A*'s cost.
  for (const char* name : {"scale_n6_m12", "scale_n9_m16", "scale_n12_m24", "scale_n16_m32", "scale_n24_m48",
                           "aisle_n16_m32", "aisle_n24_m48"}) {
    INFO(name);
    auto s = testing::load(family(name));
    run(s, s.tasks().front().second, 2, [](const auto& g, auto astar) {
      if (!g.optimal) return;
      const auto a = astar();
      if (a.optimal) CHECK(g.cost == a.cost);
    });
  }
}
