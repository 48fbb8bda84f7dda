// The makespan cost (makespan.hpp, issue 21): the optimum of every optimal
// strategy against an independent model of clocks — the schedule semantics
// of docs/plan-format.md "Makespan" (an arm does one thing at a time, a
// grasp or place waits for the last event at its location and on its
// object, the steps that change the letter keep their order), searched
// exhaustively over the independent multi-arm model with every clock in the
// state — and each guide's own makespan by the same clocks. With one arm the
// makespan is the sum of actions.
#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <random>
#include <set>
#include <tuple>

#include <ltlmp/abstraction/multi_arm.hpp>
#include <ltlmp/product/dispatch.hpp>
#include <ltlmp/product/makespan.hpp>

#include "cosafe_eval.hpp"
#include "helpers.hpp"
#include "multi_arm_model.hpp"
#include "random_tasks.hpp"
#include "seeds.hpp"

using namespace ltlmp;
using namespace ltlmp::product;
using abstraction::MultiArm;
using namespace multi_model;

namespace {

// When everything was last busy: per arm, per location, per object, and the
// last step that changed the letter (absolute times).
struct Clocks {
  std::vector<int> arm, location, object;
  int letter = 0, makespan = 0;
  auto key() const { return std::tie(arm, location, object, letter); }
};

// The clocks after model step m -> n of weight w (1: a move, a carry or a
// handoff; 0: the rest), which changed the letter or not. Written from the
// prose of docs/plan-format.md, not from schedule.cpp.
Clocks advance(const Clocks& c, const Model& m, const Model& n, double w, bool letter_changes) {
  Clocks out = c;
  std::vector<std::size_t> acting;
  for (std::size_t k = 0; k < m.ee.size(); ++k)
    if (m.ee[k] != n.ee[k] || m.held[k] != n.held[k] || m.act[k] != n.act[k]) acting.push_back(k);
  int start = 0;
  for (auto k : acting) start = std::max(start, c.arm[k]);
  std::vector<std::size_t> locations, objects;
  for (std::size_t i = 0; i < m.pos.size(); ++i)
    if (m.pos[i] != n.pos[i]) {
      objects.push_back(i);
      if (m.pos[i] >= 0) locations.push_back(static_cast<std::size_t>(m.pos[i]));
      if (n.pos[i] >= 0) locations.push_back(static_cast<std::size_t>(n.pos[i]));
    }
  const bool ordered = !locations.empty() && letter_changes;
  if (ordered) start = std::max(start, c.letter);
  for (auto l : locations) start = std::max(start, c.location[l]);
  for (auto o : objects) start = std::max(start, c.object[o]);
  const int end = start + static_cast<int>(w);
  for (auto k : acting) out.arm[k] = end;
  for (auto l : locations) out.location[l] = end;
  for (auto o : objects) out.object[o] = end;
  if (ordered) out.letter = end;
  out.makespan = std::max(c.makespan, end);
  return out;
}

Clocks zero_clocks(const scene::Scenario& s) {
  return Clocks{std::vector<int>(s.num_arms(), 0), std::vector<int>(s.num_locations(), 0),
                std::vector<int>(s.num_objects(), 0)};
}

// Clocks as a state needs them: every future step involves an arm and
// starts no earlier than that arm's clock, so a location's, an object's or
// the letter's clock below the earliest arm clock cannot delay anything
// (raised to it). The future of a state is monotone in these: a state whose
// clocks are all no later than another's, at the same model node and DFA
// state, with no larger makespan so far, does at least as well.
std::vector<int> clamped(const Clocks& c) {
  const int base = *std::min_element(c.arm.begin(), c.arm.end());
  std::vector<int> v = c.arm;
  for (int x : c.location) v.push_back(std::max(x, base));
  for (int x : c.object) v.push_back(std::max(x, base));
  v.push_back(std::max(c.letter, base));
  return v;
}

// The least makespan to acceptance in the model x DFA, every clock in the
// state, by Dijkstra on the makespan so far with dominated states dropped
// (infinity: none; NaN: more than `cap` states kept, given up).
double model_makespan(const scene::Scenario& s, const automaton::Dfa& dfa, std::size_t cap = 200000) {
  struct Item {
    int g;
    Model m;
    automaton::State q;
    Clocks c;
  };
  auto cmp = [](const Item& a, const Item& b) { return a.g > b.g; };
  std::priority_queue<Item, std::vector<Item>, decltype(cmp)> open(cmp);
  std::map<std::pair<Model, automaton::State>, std::vector<std::vector<int>>> kept;
  std::size_t count = 0;
  const Model m0 = initial_model(s);
  const auto q0 = dfa.step(dfa.initial(), letter_of(s, dfa, m0));
  if (dfa.is_sink(q0)) return std::numeric_limits<double>::infinity();
  open.push({0, m0, q0, zero_clocks(s)});
  while (!open.empty()) {
    Item it = open.top();
    open.pop();
    // Popped in order of makespan: a kept state has no larger one.
    auto& here = kept[{it.m, it.q}];
    const std::vector<int> v = clamped(it.c);
    const bool dominated = std::any_of(here.begin(), here.end(), [&](const std::vector<int>& u) {
      for (std::size_t i = 0; i < u.size(); ++i)
        if (u[i] > v[i]) return false;
      return true;
    });
    if (dominated) continue;
    here.push_back(v);
    if (++count > cap) return std::nan("");
    if (dfa.accepting(it.q)) return it.g;
    const auto l = letter_of(s, dfa, it.m);
    for (auto& [n, w] : successors(s, it.m)) {
      const auto ln = letter_of(s, dfa, n);
      const auto q = ln == l ? it.q : dfa.step(it.q, ln);
      if (dfa.is_sink(q)) continue;
      Clocks c = advance(it.c, it.m, n, w, ln != l);
      const int g = c.makespan;
      open.push({g, n, q, std::move(c)});
    }
  }
  return std::numeric_limits<double>::infinity();
}

// A guide's steps as models.
Model model_of(const abstraction::Step& st) {
  Model m;
  for (std::size_t i = 0; i < st.objects.size(); ++i) {
    int p = static_cast<int>(st.objects[i]);
    if (st.objects[i] == abstraction::kGripper)
      for (std::size_t k = 0; k < st.arms.size(); ++k)
        if (st.arms[k].holding == i) p = -1 - static_cast<int>(k);
    m.pos.push_back(p);
  }
  for (const auto& a : st.arms) {
    m.ee.push_back(static_cast<int>(a.ee));
    m.held.push_back(a.holding ? static_cast<int>(*a.holding) : -1);
    m.act.push_back(static_cast<int>(a.action));
  }
  return m;
}

// The makespan of a guide by the model's clocks (each step as early as its
// predecessors allow).
int guide_makespan(const scene::Scenario& s, const automaton::Dfa& dfa, const std::vector<GuideStep>& steps) {
  Clocks c = zero_clocks(s);
  for (std::size_t i = 1; i < steps.size(); ++i) {
    const Model m = model_of(steps[i - 1].step), n = model_of(steps[i].step);
    double w = -1;
    for (auto& [x, wx] : successors(s, m))
      if (!(x < n) && !(n < x)) w = wx;
    REQUIRE(w >= 0);   // every step is a model edge
    c = advance(c, m, n, w, letter_of(s, dfa, m) != letter_of(s, dfa, n));
  }
  return c.makespan;
}

template <class A>
Guide<typename Product<A>::state_type> makespan_guide(const Product<A>& p, Strategy st) {
  GuideOptions o;
  o.strategy = st;
  o.cost = Cost::Makespan;
  return find_guide(p, o);
}

}  // namespace

TEST_CASE("makespan: Dijkstra = A* = Boost.Graph A* = anytime = the independent clocks on random two-arm scenes",
          "[product][multi][makespan]") {
  std::mt19937 rng(20261225);
  int solved = 0, shorter = 0, gave_up = 0;
  // 100 random scenes; 30 under the sanitizers (each search 20x slower).
  const int cases = ltlmp::test::seeds(100, 30);
  for_each_two_arm_case(rng, cases, [&](const scene::Scenario& s, const std::string& f, const automaton::Dfa& dfa) {
    const MultiArm abs(s);
    if (MultiArm::words_needed(s, dfa_state_bits(dfa) + makespan_round_bits(2)) > 1) return;
    const Product<MultiArm> p(abs, dfa, s, kMaxStateBits, makespan_round_bits(2));
    const auto all = agreeing_guides(p, Cost::Makespan,
                                   {Strategy::Dijkstra, Strategy::AStar, Strategy::BglAStar, Strategy::Anytime,
                                    Strategy::WeightedAStar, Strategy::Greedy});
    const auto &d = all[0], &a = all[1], &b = all[2], &any = all[3], &w = all[4], &gr = all[5];
    const auto sum = find_guide(p, Strategy::AStar);
    REQUIRE(d.status == sum.status);
    const double model = model_makespan(s, dfa);
    if (std::isnan(model)) ++gave_up;
    else REQUIRE(bool(d) == std::isfinite(model));
    if (!d) return;
    ++solved;
    if (!std::isnan(model)) CHECK(d.cost == model);
    CHECK(a.cost == d.cost);
    CHECK(b.cost == d.cost);
    CHECK(any.cost == d.cost);
    CHECK(d.optimal);
    CHECK(a.optimal);
    CHECK(w.cost >= d.cost);
    CHECK(gr.cost >= d.cost);
    // Every guide's cost is its own makespan by the model's clocks, and
    // satisfies the formula.
    for (const auto* g : {&d, &a, &b, &any, &w, &gr}) {
      CHECK(guide_makespan(s, dfa, g->steps) == g->cost);
      CHECK(testing::good_prefix(*ltl::parse(f).formula, testing::word_of(s, *ltl::parse(f).formula, g->steps)));
    }
    // The sum-optimal guide is no shorter, and the makespan bound starts
    // below the optimum.
    const int sum_makespan = guide_makespan(s, dfa, sum.steps);
    CHECK(sum_makespan >= d.cost);
    shorter += sum_makespan > d.cost;
    const Symmetry<MultiArm> sym(p);
    const MakespanGraph<MultiArm> mg(p, sym);
    CarryHeuristic<MultiArm> chains(p, false, false, false);
    chains.enable_object_chains();
    CHECK(MakespanBound<MultiArm, CarryHeuristic<MultiArm>>(mg, CarryHeuristic<MultiArm>(p, true, true, true),
                                                            &chains)(mg.initial()) <= d.cost);
    CHECK(chains.object_chain(p.initial()) <= d.cost);
  });
  CHECK(solved > cases / 2);
  CHECK(gave_up < 5);
  CHECK(shorter > 0);
  WARN("makespan: " << solved << " solved, " << shorter << " shorter than the sum-optimal guide's, " << gave_up
                    << " beyond the model's cap");
}

TEST_CASE("makespan with one arm is the sum of actions (manipulation and naive)", "[product][makespan]") {
  std::mt19937 rng(7);
  int solved = 0;
  for (int i = 0; i < 60; ++i) {
    const auto task = testing::random_task(rng);
    auto t = automaton::translate(task.formula);
    if (!t) continue;
    const auto& s = task.scene;
    INFO(task.yaml << task.formula);
    if (state_words(s, *t.dfa, abstraction::Manipulation::kActionBits, makespan_round_bits(1)) > 1) continue;
    {
      const abstraction::Manipulation abs(s);
      const Product<abstraction::Manipulation> p(abs, *t.dfa, s, kMaxStateBits, makespan_round_bits(1));
      const auto m = makespan_guide(p, Strategy::AStar);
      const auto d = find_guide(p, Strategy::Dijkstra);
      REQUIRE(m.status == d.status);
      if (m) {
        ++solved;
        CHECK(m.cost == d.cost);
        CHECK(m.initial_cost == m.cost);
      }
    }
    {
      const abstraction::Naive abs(s);
      const Product<abstraction::Naive> p(abs, *t.dfa, s, kMaxStateBits, makespan_round_bits(1));
      const auto m = makespan_guide(p, Strategy::Dijkstra);
      const auto d = find_guide(p, Strategy::Dijkstra);
      REQUIRE(m.status == d.status);
      if (m) CHECK(m.cost == d.cost);
    }
  }
  CHECK(solved > 30);
}

TEST_CASE("makespan: refused under changed weights and without reserved bits", "[product][makespan]") {
  const auto s = testing::load("two_arms/handoff.yaml");
  auto t = automaton::translate(*ltl::parse("F(cup@right_side)").formula);
  REQUIRE(t);
  const MultiArm abs(s);
  Product<MultiArm> p(abs, *t.dfa, s);
  GuideOptions o;
  o.cost = Cost::Makespan;
  CHECK_THROWS_WITH(find_guide(p, o), Catch::Contains("reserved"));
  Product<MultiArm> q(abs, *t.dfa, s, kMaxStateBits, makespan_round_bits(2));
  const auto g = find_guide(q, o);
  REQUIRE(g);
  q.raise_weight(q.node(g.states[0]), q.node(g.states[1]), 1.0);
  CHECK_THROWS_WITH(find_guide(q, o), Catch::Contains("initial weights"));
}
