#include <catch2/catch.hpp>

#include <vector>

#include <ltlmp/abstraction/manipulation.hpp>
#include <ltlmp/abstraction/naive.hpp>
#include <ltlmp/scene/load.hpp>

using namespace ltlmp;
using namespace ltlmp::abstraction;

namespace {
// A1, B (free), C; objects can at A1, snack at C; intermediate I = node 3.
scene::Scenario bar() {
  auto r = scene::load_scenario_string(R"Y(
locations: [{name: A1, labels: [cus1]}, {name: B}, {name: C, labels: [trash]}]
objects: [{name: can, at: A1}, {name: snack, at: C}]
)Y");
  REQUIRE(r);
  return *r.scenario;
}

template <class A>
std::vector<std::pair<Step, Rule>> succ(const A& a, typename A::node_type n) {
  std::vector<std::pair<Step, Rule>> out;
  a.for_each_successor(n, [&](typename A::node_type m, Rule r) { out.push_back({a.decode(m), r}); });
  return out;
}
std::vector<std::pair<Step, Rule>> succ_naive(const Naive& a, Naive::node_type n) {
  std::vector<std::pair<Step, Rule>> out;
  a.for_each_successor(n, [&](Naive::node_type m, Rule r) {
    out.push_back({Step{Action::Move, a.ee(m), a.holding(m), {a.object_location(m, 0), a.object_location(m, 1)}, 0, {}}, r});
  });
  return out;
}
Step st(Action a, std::uint32_t ee, std::optional<std::uint32_t> h, std::vector<std::uint32_t> objs) {
  return Step{a, ee, h, std::move(objs), 0, {}};
}
constexpr std::uint32_t I = 3, A1 = 0, B = 1, C = 2, G = kGripper;
}  // namespace

TEST_CASE("initial node: MOVE at the start node, gripper empty, packed in one word", "[abstraction]") {
  auto s = bar();
  Manipulation m(s);
  CHECK(m.decode(m.initial()) == st(Action::Move, I, std::nullopt, {A1, C}));
  CHECK(m.node_bits() <= 64);
  CHECK(m.encode(m.decode(m.initial())) == m.initial());
}

TEST_CASE("rule 5 MOVE->MOVE: the end effector moves to adjacent nodes", "[abstraction]") {
  auto s = bar();
  Manipulation m(s);
  auto out = succ(m, m.initial());
  REQUIRE(out.size() == 3);   // I is not a location of interest: no GRASP
  for (std::uint32_t l = 0; l < 3; ++l) {
    CHECK(out[l].first == st(Action::Move, l, std::nullopt, {A1, C}));
    CHECK(out[l].second == Rule::MoveMove);
  }
  // from a location: back to I, or GRASP (rule 6)
  auto at_b = succ(m, m.encode(st(Action::Move, B, std::nullopt, {A1, C})));
  REQUIRE(at_b.size() == 2);
  CHECK(at_b[0].first == st(Action::Move, I, std::nullopt, {A1, C}));
  CHECK(at_b[1].first == st(Action::Grasp, B, std::nullopt, {A1, C}));
  CHECK(at_b[1].second == Rule::MoveGrasp);
}

TEST_CASE("rule 1 GRASP->HOLD, and no grasp where nothing is", "[abstraction]") {
  auto s = bar();
  Manipulation m(s);
  auto out = succ(m, m.encode(st(Action::Grasp, A1, std::nullopt, {A1, C})));
  REQUIRE(out.size() == 1);
  CHECK(out[0].first == st(Action::Hold, A1, 0u, {G, C}));
  CHECK(out[0].second == Rule::GraspHold);
  CHECK(succ(m, m.encode(st(Action::Grasp, B, std::nullopt, {A1, C}))).empty());   // forbidden
}

TEST_CASE("rules 2 and 3: HOLD->HOLD moves, HOLD->PLACE at locations of interest", "[abstraction]") {
  auto s = bar();
  Manipulation m(s);
  auto at_i = succ(m, m.encode(st(Action::Hold, I, 0u, {G, C})));
  REQUIRE(at_i.size() == 3);
  CHECK(at_i[1].first == st(Action::Hold, B, 0u, {G, C}));
  CHECK(at_i[1].second == Rule::HoldHold);
  auto at_b = succ(m, m.encode(st(Action::Hold, B, 0u, {G, C})));
  REQUIRE(at_b.size() == 2);
  CHECK(at_b[0].first == st(Action::Hold, I, 0u, {G, C}));
  CHECK(at_b[1].first == st(Action::Place, B, 0u, {G, C}));
  CHECK(at_b[1].second == Rule::HoldPlace);
}

TEST_CASE("rule 4 PLACE->MOVE, and no place on an occupied location", "[abstraction]") {
  auto s = bar();
  Manipulation m(s);
  auto out = succ(m, m.encode(st(Action::Place, B, 0u, {G, C})));
  REQUIRE(out.size() == 1);
  CHECK(out[0].first == st(Action::Move, B, std::nullopt, {B, C}));
  CHECK(out[0].second == Rule::PlaceMove);
  CHECK(succ(m, m.encode(st(Action::Place, C, 0u, {G, C}))).empty());   // snack is on C
  // placing back where it was grasped is allowed
  CHECK(succ(m, m.encode(st(Action::Place, A1, 0u, {G, C}))).size() == 1);
}

TEST_CASE("initial weights and relabelling rules (Sec. 4.2.3)", "[abstraction]") {
  CHECK(initial_weight(Rule::MoveMove) == 1);
  CHECK(initial_weight(Rule::HoldHold) == 1);
  for (Rule r : {Rule::GraspHold, Rule::HoldPlace, Rule::PlaceMove, Rule::MoveGrasp}) CHECK(initial_weight(r) == 0);
  CHECK(relabels(Rule::GraspHold));
  CHECK(relabels(Rule::PlaceMove));
  CHECK_FALSE(relabels(Rule::HoldHold));
}

TEST_CASE("carried() and carry edges", "[abstraction]") {
  auto s = bar();
  Manipulation m(s);
  auto a = m.encode(st(Action::Hold, I, 1u, {A1, G}));
  auto b = m.encode(st(Action::Hold, B, 1u, {A1, G}));
  auto c = m.carried(a, b);
  REQUIRE(c);
  CHECK(c->object == 1);
  CHECK(c->from == I);
  CHECK(c->to == B);
  CHECK_FALSE(m.carried(m.initial(), m.encode(st(Action::Move, B, std::nullopt, {A1, C}))));
  CHECK(m.carry_edges().size() == 6);   // 3 undirected edges
}

TEST_CASE("naive abstraction: moves between any locations, grasp, place", "[abstraction]") {
  auto s = bar();
  Naive n(s);
  auto out = succ_naive(n, n.initial());
  REQUIRE(out.size() == 3);   // from the start node to each location
  auto at_a = succ_naive(n, out[0].first.ee == A1 ? [&] {
    Naive::node_type x = 0;
    n.for_each_successor(n.initial(), [&](Naive::node_type m, Rule) { if (n.ee(m) == A1) x = m; });
    return x;
  }() : 0);
  REQUIRE(at_a.size() == 3);   // to B, to C, grasp can
  CHECK(at_a[2].second == Rule::NaiveGrasp);
  CHECK(at_a[2].first.objects[0] == G);
  CHECK(at_a[0].second == Rule::NaiveMove);
}

TEST_CASE("naive guides become explicit manipulation steps", "[abstraction]") {
  auto s = bar();
  Naive n(s);
  Manipulation m(s);
  // start -> A1, grasp, carry to B, place
  std::vector<Naive::node_type> path{n.initial()};
  auto pick = [&](Rule want, std::uint32_t to) {
    Naive::node_type x = 0;
    bool found = false;
    n.for_each_successor(path.back(), [&](Naive::node_type y, Rule r) {
      if (r == want && n.ee(y) == to) { x = y; found = true; }
    });
    REQUIRE(found);
    path.push_back(x);
  };
  pick(Rule::NaiveMove, A1);
  pick(Rule::NaiveGrasp, A1);
  pick(Rule::NaiveCarry, B);
  pick(Rule::NaivePlace, B);
  auto steps = n.explain(path);
  std::vector<Step> want{
      st(Action::Move, I, std::nullopt, {A1, C}),  st(Action::Move, A1, std::nullopt, {A1, C}),
      st(Action::Grasp, A1, std::nullopt, {A1, C}), st(Action::Hold, A1, 0u, {G, C}),
      st(Action::Hold, I, 0u, {G, C}),              st(Action::Hold, B, 0u, {G, C}),
      st(Action::Place, B, 0u, {G, C}),             st(Action::Move, B, std::nullopt, {B, C})};
  CHECK(steps == want);
  // consecutive explicit steps are edges of the manipulation abstraction
  for (std::size_t i = 1; i < steps.size(); ++i) {
    bool edge = false;
    m.for_each_successor(m.encode(steps[i - 1]), [&](Manipulation::node_type y, Rule) { edge |= y == m.encode(steps[i]); });
    CHECK(edge);
  }
}

TEST_CASE("too many objects for one word is refused", "[abstraction]") {
  std::string y = "locations: [";
  for (int i = 0; i < 40; ++i) y += std::string(i ? "," : "") + "{name: L" + std::to_string(i) + "}";
  y += "]\nobjects: [";
  for (int i = 0; i < 12; ++i) y += std::string(i ? "," : "") + "{name: o" + std::to_string(i) + ", at: L" + std::to_string(i) + "}";
  y += "]\n";
  auto r = scene::load_scenario_string(y);
  REQUIRE(r);
  CHECK_THROWS_AS(Manipulation(*r.scenario), std::length_error);
}
