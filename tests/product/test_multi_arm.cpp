// The multi-arm abstraction (issue 21): its rules one by one, its optimum
// against an independent model of the same semantics (plain structs, a
// Dijkstra of its own over them and the DFA), A* = Dijkstra = Boost.Graph's
// A* under weight changes, and guides whose words satisfy their formula by
// the independent co-safe evaluator.
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <map>
#include <queue>
#include <random>
#include <set>

#include <ltlmp/abstraction/multi_arm.hpp>
#include <ltlmp/product/dispatch.hpp>
#include <ltlmp/product/symmetry.hpp>

#include "helpers.hpp"
#include "multi_arm_model.hpp"
#include "random_tasks.hpp"

using namespace ltlmp;
using namespace ltlmp::product;
using abstraction::Action;
using abstraction::MultiArm;
using abstraction::Rule;
using namespace multi_model;

namespace {

template <class A>
std::vector<Rule> rules_of(const A& a, const typename A::node_type& n) {
  std::vector<Rule> out;
  a.for_each_successor(n, [&](const typename A::node_type&, Rule r) { out.push_back(r); });
  return out;
}

}  // namespace

TEST_CASE("robot.arms loads arms, reach and handoff nodes", "[product][multi]") {
  const auto s = testing::load("two_arms/handoff.yaml");
  REQUIRE(s.num_arms() == 2);
  CHECK(s.declares_arms());
  CHECK(s.arms()[0].name == "left");
  CHECK(s.node_name(s.arms()[1].start) == "IR");
  CHECK(s.arms()[0].reach[*s.node_index("A")]);
  CHECK_FALSE(s.arms()[0].reach[*s.node_index("B")]);
  CHECK(s.is_handoff(*s.node_index("H")));
  CHECK_FALSE(s.is_handoff(*s.node_index("IL")));
  CHECK(s.one_arm_error().find("2 arms") != std::string::npos);
  // Without robot.arms: one arm that reaches everything; no handoffs.
  const auto one = testing::load("baxter.yaml");
  CHECK(one.num_arms() == 1);
  CHECK_FALSE(one.declares_arms());
  CHECK(one.one_arm_error().empty());
  // Default handoff nodes: every node two arms reach.
  const auto pr2 = testing::load("two_arms/pr2_2_k4.yaml");
  CHECK(pr2.is_handoff(*pr2.node_index("I")));
  CHECK(pr2.is_handoff(*pr2.node_index("P1")));
  CHECK_FALSE(pr2.is_handoff(*pr2.node_index("C1A")));
}

TEST_CASE("bad robot.arms are refused with the key and the reason", "[product][multi]") {
  const std::string base = "locations: [{name: A}, {name: B}]\nobjects: [{name: o, at: A}]\n";
  auto refused = [&](const std::string& robot) {
    auto r = scene::load_scenario_string(base + robot, "s.yaml");
    REQUIRE_FALSE(r);
    return r.error;
  };
  CHECK_THAT(refused("robot: {arms: [{name: l, reach: [A, X]}]}"),
             Catch::Contains("robot.arms[0].reach[1]: unknown node 'X'"));
  CHECK_THAT(refused("robot: {arms: [{name: l, at: A, reach: [B]}]}"),
             Catch::Contains("robot.arms[0].reach: does not list 'A', where the arm starts"));
  CHECK_THAT(refused("robot: {arms: [{name: l}, {name: l}]}"), Catch::Contains("duplicate arm 'l'"));
  CHECK_THAT(refused("robot: {at: I, arms: [{name: l}]}"), Catch::Contains("not both"));
  CHECK_THAT(refused("robot: {handoff: [I]}"), Catch::Contains("robot.handoff: a handoff needs two arms"));
  CHECK_THAT(refused("robot: {arms: [{name: l, reach: [I, A]}, {name: r, reach: [I, B]}], handoff: [A]}"),
             Catch::Contains("'A' is reached by fewer than two arms"));
  CHECK_THAT(refused("robot: {arms: [{name: a}, {name: b}, {name: c}, {name: d}, {name: e}]}"),
             Catch::Contains("at most 4"));
  CHECK_THAT(refused("robot: {arms: [{name: l, size: 3}]}"), Catch::Contains("robot.arms[0].size: unknown key"));
  CHECK_THAT(refused("robot: {arms: []}"), Catch::Contains("robot.arms: expected a non-empty list"));
}

TEST_CASE("multi-arm rules: each arm on its own action graph, within its reach, and handoffs", "[product][multi]") {
  const auto s = testing::load("two_arms/handoff.yaml");
  const MultiArm a(s);
  const auto A = *s.node_index("A"), H = *s.node_index("H"), IL = *s.node_index("IL"), IR = *s.node_index("IR");
  const auto v0 = a.initial();
  CHECK(a.num_arms() == 2);
  CHECK(a.ee(v0, 0) == IL);
  CHECK(a.ee(v0, 1) == IR);
  // From IL the left arm moves to A or H; the right from IR to H (B is a
  // location it reaches too). No GRASP at an intermediate area.
  std::multiset<std::pair<unsigned, std::uint32_t>> moves;
  a.for_each_successor(v0, [&](const MultiArm::node_type& n, Rule r) {
    REQUIRE(r == Rule::MoveMove);
    const unsigned k = *a.acting_arm(v0, n);
    moves.insert({k, a.ee(n, k)});
  });
  CHECK(moves == std::multiset<std::pair<unsigned, std::uint32_t>>{
                     {0, A}, {0, H}, {1, H}, {1, *s.node_index("B")}});
  // Walk the handoff plan: left to A, grasp, carry to H; right to H; hand over.
  auto only = [&](const MultiArm::node_type& n, auto pred) {
    std::vector<MultiArm::node_type> hits;
    a.for_each_successor(n, [&](const MultiArm::node_type& m, Rule r) {
      if (pred(m, r)) hits.push_back(m);
    });
    REQUIRE(hits.size() == 1);
    return hits[0];
  };
  auto v = only(v0, [&](auto m, Rule) { return a.ee(m, 0) == A; });
  v = only(v, [&](auto, Rule r) { return r == Rule::MoveGrasp; });
  CHECK(a.action(v, 0) == Action::Grasp);
  v = only(v, [&](auto, Rule r) { return r == Rule::GraspHold; });
  CHECK(a.holding(v, 0) == 0u);
  CHECK(a.holder(v, 0) == 0u);
  CHECK(a.object_location(v, 0) == abstraction::kGripper);
  CHECK(a.object_node(v, 0) == A);
  v = only(v, [&](auto m, Rule r) { return r == Rule::HoldHold && a.ee(m, 0) == IL; });
  v = only(v, [&](auto m, Rule r) { return r == Rule::HoldHold && a.ee(m, 0) == H; });
  CHECK(a.carried(v0, v) == std::nullopt);
  // The right arm is not at H yet: no handoff.
  const auto rules = rules_of(a, v);
  CHECK(std::count(rules.begin(), rules.end(), Rule::Handoff) == 0);
  v = only(v, [&](auto m, Rule r) { return r == Rule::MoveMove && a.ee(m, 1) == H; });
  const auto before = v;
  v = only(v, [&](auto, Rule r) { return r == Rule::Handoff; });
  CHECK(a.holding(v, 0) == std::nullopt);
  CHECK(a.action(v, 0) == Action::Move);
  CHECK(a.holding(v, 1) == 0u);
  CHECK(a.action(v, 1) == Action::Hold);
  CHECK(a.holder(v, 0) == 1u);
  CHECK(abstraction::initial_weight(Rule::Handoff) == 1.0);
  CHECK_FALSE(abstraction::relabels(Rule::Handoff));
  // A handoff is no carry and no empty move.
  CHECK(a.carried(before, v) == std::nullopt);
  CHECK(a.moved(before, v) == std::nullopt);
  // The left arm never reaches B: no state the search can reach has it there.
  std::set<MultiArm::node_type> seen{v0};
  std::vector<MultiArm::node_type> stack{v0};
  while (!stack.empty()) {
    const auto n = stack.back();
    stack.pop_back();
    CHECK(s.arms()[0].reach[a.ee(n, 0)]);
    CHECK(s.arms()[1].reach[a.ee(n, 1)]);
    a.for_each_successor(n, [&](const MultiArm::node_type& m, Rule) {
      if (seen.insert(m).second) stack.push_back(m);
    });
  }
  CHECK(seen.size() > 20);
  // decode / encode are inverse.
  for (const auto& n : seen) CHECK(a.encode(a.decode(n)) == n);
}

TEST_CASE("a task no single arm can do is solved with a handoff", "[product][multi]") {
  const auto s = testing::load("two_arms/handoff.yaml");
  const std::string f = *s.task("deliver");
  const auto dfa = testing::dfa_of(f);
  with_abstraction("", s, dfa, [&]<class A>() {
    REQUIRE(abstraction::is_multi_arm_v<A>);
    const A abs(s);
    const Product<A> p(abs, dfa, s);
    for (auto strategy : {Strategy::Dijkstra, Strategy::AStar, Strategy::Auto, Strategy::BglAStar}) {
      const auto g = find_guide(p, strategy);
      INFO(to_string(strategy));
      REQUIRE(g);
      // left: move to A, grasp, carry to IL and H (3); right: move to H (1);
      // the handoff (1); right: carry to IR and B (2).
      CHECK(g.cost == 7);
      CHECK(g.initial_cost == 7);
      CHECK(g.optimal);
      bool handed = false;
      for (std::size_t i = 1; i < g.steps.size(); ++i) {
        const auto &x = g.steps[i - 1].step, &y = g.steps[i].step;
        if (x.arms[0].holding && y.arms[1].holding == x.arms[0].holding) {
          handed = true;
          CHECK(y.arm == 1);
          CHECK(s.node_name(y.ee) == "H");
        }
      }
      CHECK(handed);
      CHECK(testing::good_prefix(*ltl::parse(f).formula, testing::word_of(s, *ltl::parse(f).formula, g.steps)));
    }
  });
  // The one-arm abstractions refuse the scene, naming why.
  CHECK_THROWS_WITH(with_abstraction("manipulation", s, dfa, [&]<class A>() { return 0; }),
                    Catch::Contains("the scene has 2 arms"));
  // There and back: the cup goes right and comes back left: two handoffs.
  const auto f2 = *s.task("there_and_back");
  const auto dfa2 = testing::dfa_of(f2);
  const MultiArm abs(s);
  const Product<MultiArm> p2(abs, dfa2, s);
  const auto g2 = find_guide(p2, Strategy::AStar);
  REQUIRE(g2);
  CHECK(g2.cost == model_optimum(s, dfa2));
}

TEST_CASE("one arm that reaches everything: the multi abstraction's optimum is the manipulation one's",
          "[product][multi]") {
  std::mt19937 rng(21);
  for (int n = 0; n < 60; ++n) {
    const auto task = testing::random_task(rng);
    auto t = automaton::translate(task.formula);
    if (!t) continue;
    const std::string start = task.yaml.find("location_graph") != std::string::npos ? "M" : "I";
    const auto s1 = testing::from_yaml(task.yaml + "robot: {arms: [{name: only, at: " + start + "}]}\n");
    const auto s0 = testing::from_yaml(task.yaml + "robot: {at: " + start + "}\n");
    INFO(task.yaml << task.formula);
    const MultiArm m(s1);
    const abstraction::Manipulation a(s0);
    const Product<MultiArm> pm(m, *t.dfa, s1);
    const Product<abstraction::Manipulation> pa(a, *t.dfa, s0);
    const auto gm = find_guide(pm, Strategy::Dijkstra), ga = find_guide(pa, Strategy::Dijkstra);
    REQUIRE(gm.status == ga.status);
    if (gm) CHECK(gm.cost == ga.cost);
  }
}

TEST_CASE("two arms: Dijkstra = A* = Boost.Graph A* = the independent model, under weight changes",
          "[product][multi][admissible]") {
  std::mt19937 rng(20261224);
  int solved = 0, handoffs = 0, symmetric = 0;
  for_each_two_arm_case(rng, 120, [&](const scene::Scenario& s, const std::string& f, const automaton::Dfa& dfa) {
    const MultiArm abs(s);
    Product<MultiArm> p(abs, dfa, s);
    const double model = model_optimum(s, dfa);
    // The searches run on the symmetry quotient (GuideOptions::symmetry):
    // objects the formula does not name, twins reached by the same arms.
    if (Symmetry<MultiArm>(p).active()) ++symmetric;
    std::uniform_int_distribution<int> coin(0, 2);
    std::uniform_real_distribution<double> amount(0.1, 3.0);
    for (int round = 0; round < 3; ++round) {
      INFO("round " << round << ", changed " << p.weights().num_changed());
      const auto g = agreeing_guides(p, Cost::Sum,
                                     {Strategy::Dijkstra, Strategy::AStar, Strategy::BglAStar, Strategy::Anytime,
                                      Strategy::Greedy});
      const auto &d = g[0], &a = g[1], &b = g[2], &any = g[3];   // and greedy's status
      if (round == 0) {
        REQUIRE(bool(d) == std::isfinite(model));
        if (d) CHECK(d.cost == model);
        // The heuristics never exceed the optimum at the start.
        if (d) CHECK(CarryHeuristic<MultiArm>(p, true, true, true)(p.initial()) <= d.cost + 1e-9);
      }
      if (!d) break;
      ++solved;
      CHECK(a.cost == Approx(d.cost).margin(1e-9));
      CHECK(b.cost == Approx(d.cost).margin(1e-9));
      CHECK(any.cost == Approx(d.cost).margin(1e-9));
      CHECK(testing::good_prefix(*ltl::parse(f).formula, testing::word_of(s, *ltl::parse(f).formula, d.steps)));
      for (std::size_t i = 1; i < d.steps.size(); ++i) {
        int changed = 0;
        for (std::size_t k = 0; k < 2; ++k) changed += d.steps[i - 1].step.arms[k] != d.steps[i].step.arms[k];
        handoffs += changed == 2;
      }
      for (const auto& [x, y] : testing::reweighted_edges(rng, p, abs, d.states, 10)) {
        switch (coin(rng)) {
          case 0: p.raise_weight(x, y, amount(rng)); break;
          case 1: p.zero_weight(x, y); break;
          default: break;
        }
      }
    }
  });
  CHECK(solved > 150);
  CHECK(handoffs > 0);
  CHECK(symmetric > 20);
  WARN("two-arm cases solved " << solved << ", handoffs in guides " << handoffs << ", with symmetries " << symmetric);
}

TEST_CASE("PR2-2 with two arms: optimal guides that use both arms", "[product][multi]") {
  const auto s2 = testing::load("two_arms/pr2_2_k4.yaml");
  const auto s1 = testing::load("pr2_2_k4.yaml");
  for (const char* task : {"phi3", "deliveries"}) {
    const std::string f = *s2.task(task);
    const auto dfa = testing::dfa_of(f);
    with_abstraction("", s2, dfa, [&]<class A>() {
      const A abs(s2);
      const Product<A> p(abs, dfa, s2);
      const auto d = find_guide(p, Strategy::Dijkstra), a = find_guide(p, Strategy::AStar);
      REQUIRE(d);
      CHECK(a.cost == d.cost);
      CHECK(a.optimal);
      CHECK(testing::good_prefix(*ltl::parse(f).formula, testing::word_of(s2, *ltl::parse(f).formula, a.steps)));
      // Customers 3 and 4 are the right arm's alone: it places there, the
      // left arm never goes there.
      bool right_places = false;
      for (std::size_t i = 1; i < a.steps.size(); ++i) {
        const auto& st = a.steps[i].step;
        const std::string at = s2.node_name(st.ee);
        if (st.arm == 0) CHECK(at.rfind("C3", 0) != 0);
        if (st.arm == 1 && a.steps[i - 1].step.arms[1].action == Action::Place && (at.rfind("C3", 0) == 0 || at.rfind("C4", 0) == 0))
          right_places = true;
      }
      CHECK(right_places);
      const abstraction::Manipulation m(s1);
      const Product<abstraction::Manipulation> p1(m, dfa, s1);
      const auto g1 = find_guide(p1, Strategy::AStar);
      REQUIRE(g1);
      WARN(task << ": sum of actions with two arms " << a.cost << ", with one arm " << g1.cost);
    });
  }
}

TEST_CASE("Baxter with both arms: phi4 needs handoffs both ways, and its guide is optimal and valid",
          "[product][multi]") {
  const auto s = testing::load("two_arms/baxter.yaml");
  const std::string f = *s.task("phi4");
  const auto dfa = testing::dfa_of(f);
  const MultiArm abs(s);
  const Product<MultiArm> p(abs, dfa, s);
  const auto d = find_guide(p, Strategy::Dijkstra), a = find_guide(p, Strategy::AStar);
  REQUIRE(d);
  CHECK(a.cost == d.cost);
  CHECK(testing::good_prefix(*ltl::parse(f).formula, testing::word_of(s, *ltl::parse(f).formula, a.steps)));
  // The snack goes left -> right and the tip jar right -> left: one handoff
  // each way at least.
  int to_right = 0, to_left = 0;
  for (std::size_t i = 1; i < a.steps.size(); ++i) {
    const auto &x = a.steps[i - 1].step, &y = a.steps[i].step;
    if (x.arms[0].holding && y.arms[1].holding == x.arms[0].holding && !x.arms[1].holding) ++to_right;
    if (x.arms[1].holding && y.arms[0].holding == x.arms[1].holding && !x.arms[0].holding) ++to_left;
  }
  CHECK(to_right >= 1);
  CHECK(to_left >= 1);
  // Tidied (tidy.hpp): no arm grasps an object and puts it back where it was
  // without moving in between.
  for (unsigned k = 0; k < 2; ++k) {
    std::optional<std::uint32_t> grasped_at;
    for (std::size_t i = 1; i < a.steps.size(); ++i) {
      const auto &x = a.steps[i - 1].step.arms[k], &y = a.steps[i].step.arms[k];
      if (x.action == Action::Grasp && y.action == Action::Hold) grasped_at = y.ee;
      if (x.ee != y.ee) grasped_at.reset();
      if (x.action == Action::Place && y.action == Action::Move) CHECK(grasped_at != y.ee);
    }
  }
  CHECK(a.steps.size() < 50);   // 57 before tidying
  // One arm cannot: without the handoff node there is no guide.
  const auto none = testing::from_yaml([&] {
    std::ifstream in(std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/two_arms/baxter.yaml");
    std::ostringstream ss;
    ss << in.rdbuf();
    std::string y = ss.str();
    y.replace(y.find("handoff: [H]"), 12, "handoff: []");
    return y;
  }());
  const MultiArm abs2(none);
  const Product<MultiArm> p2(abs2, dfa, none);
  CHECK(find_guide(p2, Strategy::AStar).status == search::Status::Infeasible);
}

