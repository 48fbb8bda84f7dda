#include "helpers.hpp"

using namespace ltlmp;
using namespace ltlmp::product;
using abstraction::Action;
using abstraction::kGripper;
using search::Status;

namespace {

template <class A>
void check_guide(const scene::Scenario& s, const std::string& formula, Strategy strat) {
  A abs(s);
  auto dfa = testing::dfa_of(formula);
  Product<A> p(abs, dfa, s);
  auto g = find_guide(p, strat, 2.0);
  INFO(formula << " / " << abs.name() << " / " << to_string(strat));
  REQUIRE(g.status == Status::Solved);
  // consecutive steps are manipulation-abstraction edges
  abstraction::Manipulation m(s);
  for (std::size_t i = 1; i < g.steps.size(); ++i) {
    bool edge = false;
    m.for_each_successor(m.encode(g.steps[i - 1].step), [&](std::uint64_t y, abstraction::Rule) {
      edge |= y == m.encode(g.steps[i].step);
    });
    REQUIRE(edge);
  }
  CHECK(g.steps.front().step == m.decode(m.initial()));
  CHECK(dfa.accepting(g.steps.back().dfa_state));
  auto f = *ltl::parse(formula).formula;
  CHECK(testing::good_prefix(f, testing::word_of(s, f, g.steps)));
}

}  // namespace

TEST_CASE("guides satisfy their formula (replayed through an independent evaluator)", "[product]") {
  auto baxter = testing::load("baxter.yaml");
  auto pr2 = testing::load("pr2_1.yaml");
  const std::vector<std::pair<const scene::Scenario*, std::string>> cases{
      {&baxter, *baxter.task("phi4")},
      {&baxter, "F(can@trash)"},
      {&baxter, "!snack@cus1 U tipjar@cus2"},
      {&baxter, "F(can@cus1 & X(snack@L4))"},
      {&pr2, *pr2.task("phi1")},
      {&pr2, *pr2.task("phi3")},
      {&pr2, "F(drink1@cus2 & drink2@prep & F(snack@cus1))"},
  };
  for (const auto& [s, f] : cases)
    for (Strategy st : {Strategy::Dijkstra, Strategy::AStar, Strategy::WeightedAStar, Strategy::Greedy, Strategy::Anytime}) {
      check_guide<abstraction::Manipulation>(*s, f, st);
      check_guide<abstraction::Naive>(*s, f, st);
    }
}

TEST_CASE("PR2-1 phi1: an object leaves customer 1 before drink1 is served", "[product]") {
  auto s = testing::load("pr2_1.yaml");
  abstraction::Manipulation abs(s);
  auto dfa = testing::dfa_of(*s.task("phi1"));
  Product<abstraction::Manipulation> p(abs, dfa, s);
  auto g = find_guide(p, Strategy::Dijkstra);
  REQUIRE(g);
  const auto drink1 = *s.object_index("drink1");
  auto cus1 = [&](std::uint32_t loc) { return loc != kGripper && s.has_label(loc, "cus1"); };
  std::size_t cleared = g.steps.size(), served = g.steps.size();
  for (std::size_t i = 0; i < g.steps.size(); ++i) {
    const auto& objs = g.steps[i].step.objects;
    int others_on_cus1 = 0;
    for (std::uint32_t o = 0; o < objs.size(); ++o) others_on_cus1 += (o != drink1 && cus1(objs[o]));
    if (others_on_cus1 < 2 && cleared == g.steps.size()) cleared = i;
    if (cus1(objs[drink1]) && served == g.steps.size()) served = i;
  }
  CHECK(cleared < served);
  CHECK(served == g.steps.size() - 1);
  // I->A1 (1), grasp the blocker, carry it A1->I->elsewhere (2), place, move
  // on to drink1 (2), grasp, carry it to A1 (2), place
  CHECK(g.cost == 7);
  CHECK(g.initial_cost == 7);
}

TEST_CASE("the letter is read only when the labelling changes", "[product]") {
  // Over the DFA's propositions ({can@L2}) the labelling changes only when the
  // can leaves L2, so the word's second letter never has can@L2 ...
  auto s = testing::load("baxter.yaml");
  abstraction::Manipulation abs(s);
  auto stays = testing::dfa_of("X(can@L2)");
  Product<abstraction::Manipulation> p(abs, stays, s);
  CHECK(find_guide(p, Strategy::Dijkstra).status == Status::Infeasible);
  // ... and X(!can@L2) is met by lifting the can: I->L2, GRASP, HOLD.
  auto leaves = testing::dfa_of("X(!can@L2)");
  Product<abstraction::Manipulation> q(abs, leaves, s);
  auto g = find_guide(q, Strategy::Dijkstra);
  REQUIRE(g);
  CHECK(g.cost == 1);
  REQUIRE(g.steps.size() == 4);
  CHECK(g.steps.back().step.action == Action::Hold);
  CHECK(g.steps[2].dfa_state == g.steps[0].dfa_state);   // moving and GRASP read nothing
}

TEST_CASE("infeasible tasks are detected by exhausting the product", "[product]") {
  // two objects required at a label with a single location
  auto s = testing::from_yaml(R"Y(
locations: [{name: A, labels: [goal]}, {name: B}, {name: C}]
objects: [{name: x, at: B}, {name: y, at: C}]
)Y");
  for (Strategy st : {Strategy::Dijkstra, Strategy::AStar, Strategy::Greedy}) {
    abstraction::Manipulation abs(s);
    auto dfa = testing::dfa_of("F(x@goal & y@goal)");
    Product<abstraction::Manipulation> p(abs, dfa, s);
    auto g = find_guide(p, st);
    CHECK(g.status == Status::Infeasible);
    abstraction::Naive nv(s);
    Product<abstraction::Naive> pn(nv, dfa, s);
    CHECK(find_guide(pn, st).status == Status::Infeasible);
  }
  // a safety violation that cannot be avoided: the sink is pruned
  abstraction::Manipulation abs(s);
  auto dfa = testing::dfa_of("x@A");
  Product<abstraction::Manipulation> p(abs, dfa, s);
  CHECK(find_guide(p, Strategy::Dijkstra).status == Status::Infeasible);
  CHECK(search::explore_all(p).stored == 1);   // the initial node is in the sink: nothing follows
}

TEST_CASE("weights: raise and zero change the chosen guide", "[product]") {
  auto s = testing::load("baxter.yaml");
  abstraction::Manipulation abs(s);
  auto dfa = testing::dfa_of("F(can@trash)");
  Product<abstraction::Manipulation> p(abs, dfa, s);
  auto g = find_guide(p, Strategy::Dijkstra);
  REQUIRE(g);
  CHECK(g.cost == 3);   // I->L2, grasp, L2->I->L4, place
  // make the first move expensive
  const auto v0 = p.node(g.states[0]), v1 = p.node(g.states[1]);
  p.raise_weight(v0, v1, 10);
  CHECK(p.weights().get(v0, v1, abstraction::Rule::MoveMove) == 11);
  auto g2 = find_guide(p, Strategy::AStar);
  REQUIRE(g2);
  // Going round is no escape (the same transition again) unless the
  // placement differs: move the snack away first (I->L5, carry 2, back 2).
  CHECK(g2.cost == 7);
  CHECK(find_guide(p, Strategy::Dijkstra).cost == 7);
  // solved segments become free
  for (std::size_t i = 1; i < g.states.size(); ++i) p.zero_weight(p.node(g.states[i - 1]), p.node(g.states[i]));
  CHECK(find_guide(p, Strategy::Dijkstra).cost == 0);
  CHECK(find_guide(p, Strategy::AStar).cost == 0);
  CHECK_THROWS(p.raise_weight(v0, v0, 1.0));
}
