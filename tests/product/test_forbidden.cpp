// GRASP/PLACE pairs left out of the product (Product::forbid_grasp_place: the
// motion layer found no collision-free pre-image there). Every strategy, with
// and without the symmetry reduction, must find exactly what a search of the
// product filtered independently (by how object positions change) finds, and
// no guide may grasp or place an object where it is forbidden.
#include <random>
#include <set>
#include <utility>

#include <ltlmp/product/reduced.hpp>
#include <ltlmp/product/symmetry.hpp>

#include "helpers.hpp"

using namespace ltlmp;
using namespace ltlmp::product;
using search::Status;

namespace {

using Pairs = std::set<std::pair<std::uint32_t, std::uint32_t>>;   // (location, object)

// The reference: the unrestricted product minus every edge that moves an
// object between `forbidden` location and the gripper, found from the two
// nodes' object positions only (not from the rule, as Product does).
template <class A>
class Filtered {
 public:
  using state_type = typename Product<A>::state_type;
  Filtered(const Product<A>& p, const Pairs& forbidden) : p_(&p), forbidden_(&forbidden) {}
  state_type initial() const { return p_->initial(); }
  bool is_goal(const state_type& s) const { return p_->is_goal(s); }
  template <class F>
  void for_each_successor(const state_type& s, F&& f) const {
    const auto& abs = p_->abstraction();
    const auto v = p_->node(s);
    p_->for_each_successor(s, [&](const state_type& t, double c) {
      const auto w = p_->node(t);
      for (std::uint32_t i = 0; i < abs.num_objects(); ++i) {
        const auto a = abs.object_location(v, i), b = abs.object_location(w, i);
        if (a == b || (a != abstraction::kGripper && b != abstraction::kGripper)) continue;
        if (forbidden_->count({a == abstraction::kGripper ? b : a, i})) return;
      }
      f(t, c);
    });
  }

 private:
  const Product<A>* p_;
  const Pairs* forbidden_;
};

// No explicit step grasps or places an object at a forbidden pair.
void check_avoids(const std::vector<GuideStep>& steps, const Pairs& forbidden) {
  for (const auto& g : steps) {
    const auto& st = g.step;
    if (st.action == abstraction::Action::Grasp) {
      for (std::uint32_t i = 0; i < st.objects.size(); ++i)
        if (st.objects[i] == st.ee) CHECK(forbidden.count({st.ee, i}) == 0);
    } else if (st.action == abstraction::Action::Place) {
      REQUIRE(st.holding);
      CHECK(forbidden.count({st.ee, *st.holding}) == 0);
    }
  }
}

constexpr Strategy kAll[] = {Strategy::Dijkstra, Strategy::AStar,       Strategy::WeightedAStar, Strategy::Greedy,
                             Strategy::Anytime,  Strategy::BglDijkstra, Strategy::BglAStar};
bool is_optimal(Strategy s) { return s != Strategy::WeightedAStar && s != Strategy::Greedy; }

struct Tally {
  int solved = 0, infeasible = 0, dearer = 0;   // dearer: forbidding raised the optimum
};

// Two rounds: as loaded, then with the weights of the first guide changed
// (the synergistic layer's changes cut the symmetry group further).
template <class A>
void compare(std::mt19937& rng, const scene::Scenario& s, const automaton::Dfa& dfa, const std::string& f,
             const Pairs& forbidden, Tally& tally) {
  A abs(s);
  Product<A> p(abs, dfa, s), open(abs, dfa, s);
  for (const auto& [l, o] : forbidden) p.forbid_grasp_place(l, o);
  CHECK(p.any_forbidden() == !forbidden.empty());
  std::uniform_real_distribution<double> amount(0.5, 3.0);
  for (int round = 0; round < 2; ++round) {
    const Filtered<A> ref_graph(p, forbidden);
    const auto ref = search::best_first(ref_graph, search::ZeroHeuristic{}, search::Dijkstra{});
    GuideOptions plain;
    plain.symmetry = false;
    const auto unrestricted = find_guide(open, plain);
    INFO(f << " / " << abs.name() << " / round " << round << " / " << forbidden.size() << " forbidden");
    for (Strategy st : kAll)
      for (bool symmetry : {false, true}) {
        GuideOptions o;
        o.strategy = st;
        o.symmetry = symmetry;
        const auto g = find_guide(p, o);
        INFO(to_string(st) << (symmetry ? " with symmetry" : ""));
        REQUIRE((g.status == Status::Solved) == bool(ref));
        if (!g) {
          CHECK(g.status == Status::Infeasible);
          continue;
        }
        check_avoids(g.steps, forbidden);
        CHECK(dfa.accepting(g.steps.back().dfa_state));
        if (is_optimal(st)) CHECK(g.cost == Approx(ref.cost).margin(1e-9));
        else CHECK(g.cost >= ref.cost - 1e-9);
        if (st == Strategy::WeightedAStar) CHECK(g.cost <= 2.0 * ref.cost + 1e-9);
      }
    if (!ref) {
      ++tally.infeasible;
      return;
    }
    ++tally.solved;
    if (unrestricted && ref.cost > unrestricted.cost + 1e-9) ++tally.dearer;
    for (std::size_t i = 1; i < ref.path.size(); ++i) {
      const auto a = p.node(ref.path[i - 1]), b = p.node(ref.path[i]);
      const double x = amount(rng);   // the same change on both keeps them comparable
      p.raise_weight(a, b, x);
      open.raise_weight(a, b, x);
    }
  }
}

// Scenes with unlabelled spots and objects the task never names (so that the
// symmetry reduction has something to do), and a random set of forbidden
// pairs.
std::string symmetric_scene(std::mt19937& rng) {
  std::uniform_int_distribution<int> nl(4, 6), extra(0, 2);
  const int L = nl(rng), O = std::min(L - 1, 2 + extra(rng));
  std::string y = "locations:\n";
  for (int i = 0; i < L; ++i) y += "  - {name: L" + std::to_string(i) + (i < 2 ? ", labels: [a]}\n" : "}\n");
  std::vector<int> at(static_cast<std::size_t>(L));
  for (int i = 0; i < L; ++i) at[static_cast<std::size_t>(i)] = i;
  std::shuffle(at.begin(), at.end(), rng);
  y += "objects:\n";
  for (int o = 0; o < O; ++o)
    y += "  - {name: o" + std::to_string(o) + ", at: L" + std::to_string(at[static_cast<std::size_t>(o)]) + "}\n";
  return y;
}

Pairs random_pairs(std::mt19937& rng, const scene::Scenario& s, double p) {
  std::bernoulli_distribution pick(p);
  Pairs out;
  for (std::uint32_t l = 0; l < s.num_locations(); ++l)
    for (std::uint32_t o = 0; o < s.num_objects(); ++o)
      if (pick(rng)) out.insert({l, o});
  return out;
}

}  // namespace

TEST_CASE("forbidden GRASP/PLACE: every strategy, with and without symmetry, plans on the filtered product",
          "[product][forbidden]") {
  std::mt19937 rng(8);
  Tally tally;
  const char* tasks[] = {"F(o0@a & F(o1@a))", "F(o0@a) & F(o1@a)", "!o1@a U (o0@a & F(o1@a))", "F(o0@a & o1@a)"};
  for (int trial = 0; trial < 40; ++trial) {
    const std::string y = symmetric_scene(rng);
    auto s = testing::from_yaml(y);
    const std::string f = tasks[std::uniform_int_distribution<int>(0, 3)(rng)];
    auto dfa = testing::dfa_of(f);
    const Pairs forbidden = random_pairs(rng, s, 0.2);
    INFO(y);
    compare<abstraction::Manipulation>(rng, s, dfa, f, forbidden, tally);
    compare<abstraction::Naive>(rng, s, dfa, f, forbidden, tally);
    // The on-the-fly automaton (its own heuristic, A* reopening).
    auto lazy = automaton::translate(f, automaton::Semantics::CoSafe, automaton::Tier::Lazy);
    REQUIRE(lazy);
    compare<abstraction::Manipulation>(rng, s, *lazy.dfa, f, forbidden, tally);
  }
  // The test can fail: forbidding must have changed optima and ruled tasks out.
  CHECK(tally.solved > 60);
  CHECK(tally.dearer > 10);
  CHECK(tally.infeasible > 3);
}

TEST_CASE("forbidden GRASP/PLACE cut the symmetry group", "[product][forbidden]") {
  auto s = testing::load("generated/pr2_2_k3.yaml");
  auto dfa = testing::dfa_of(*s.task("phi3"));
  abstraction::Manipulation abs(s);
  Product<abstraction::Manipulation> p(abs, dfa, s);
  // phi3 names only the snack: drink1, drink2 and the tip jar are
  // interchangeable, P1 P2 and each customer's two spots are twins.
  REQUIRE(Symmetry<abstraction::Manipulation>(p).interchangeable_objects() == std::vector<std::uint32_t>{1, 2, 3});
  REQUIRE(Symmetry<abstraction::Manipulation>(p).location_classes().size() == 4);
  // drink2 (2) cannot be handled at C2A (4): it is no longer interchangeable,
  // and C2A no longer C2B's twin.
  p.forbid_grasp_place(4, 2);
  CHECK(p.grasp_place_forbidden(4, 2));
  CHECK(!p.grasp_place_forbidden(5, 2));
  Symmetry<abstraction::Manipulation> cut(p);
  CHECK(cut.interchangeable_objects() == std::vector<std::uint32_t>{1, 3});
  CHECK(cut.location_classes().size() == 3);
  for (const auto& cls : cut.location_classes())
    for (auto l : cls) CHECK((l != 4 && l != 5));
  // The same forbidden object at both spots: they are twins again.
  p.forbid_grasp_place(5, 2);
  CHECK(Symmetry<abstraction::Manipulation>(p).location_classes().size() == 4);
  CHECK_THROWS_AS(p.forbid_grasp_place(8, 0), std::invalid_argument);
  CHECK_THROWS_AS(p.forbid_grasp_place(0, 4), std::invalid_argument);
}

TEST_CASE("an object that cannot be grasped where it starts cannot be moved", "[product][forbidden]") {
  auto s = testing::from_yaml(R"Y(
locations: [{name: A, labels: [goal]}, {name: B, labels: [goal]}, {name: C}]
objects: [{name: x, at: C}, {name: y, at: A}]
)Y");
  for (const char* f : {"F(x@goal)", "F(y@C)"}) {
    auto dfa = testing::dfa_of(f);
    auto run = [&](auto abs) {
      using A = decltype(abs);
      Product<A> p(abs, dfa, s);
      REQUIRE(find_guide(p, Strategy::Dijkstra));
      p.forbid_grasp_place(2, 0);   // x at C
      p.forbid_grasp_place(0, 1);   // y at A
      for (Strategy st : kAll) {
        INFO(f << " / " << abs.name() << " / " << to_string(st));
        CHECK(find_guide(p, st, 2.0).status == Status::Infeasible);
      }
    };
    run(abstraction::Manipulation(s));
    run(abstraction::Naive(s));
  }
}
