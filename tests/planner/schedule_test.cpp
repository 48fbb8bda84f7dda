// The schedule of a guide (planner::schedule, docs/plan-format.md
// "Makespan"): with one arm the makespan is the cost; with two, steps of
// different arms overlap where nothing orders them.
#include <catch2/catch.hpp>

#include <string>

#include <ltlmp/abstraction/manipulation.hpp>
#include <ltlmp/abstraction/multi_arm.hpp>
#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/planner/schedule.hpp>
#include <ltlmp/planner/task_plan.hpp>
#include <ltlmp/product/guide.hpp>
#include <ltlmp/scene/load.hpp>

using namespace ltlmp;

namespace {
scene::Scenario schedule_load(const std::string& name) {
  auto r = scene::load_scenario_file(std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/" + name);
  INFO(r.error);
  REQUIRE(r);
  return std::move(*r.scenario);
}
template <class A>
product::Guide<typename A::node_type> guide(const scene::Scenario& s, const std::string& task) {
  auto t = automaton::translate(*s.task(task));
  REQUIRE(t);
  static std::vector<std::unique_ptr<A>> keep;   // the product keeps pointers
  static std::vector<std::unique_ptr<automaton::Dfa>> dfas;
  keep.push_back(std::make_unique<A>(s));
  dfas.push_back(std::make_unique<automaton::Dfa>(std::move(*t.dfa)));
  const product::Product<A> p(*keep.back(), *dfas.back(), s);
  auto g = product::find_guide(p, product::Strategy::AStar);
  REQUIRE(g);
  return g;
}
}  // namespace

TEST_CASE("schedule: one arm's makespan is its cost", "[planner][multi]") {
  const auto s = schedule_load("baxter.yaml");
  const auto g = guide<abstraction::Manipulation>(s, "phi4");
  const auto sch = planner::schedule(g.steps);
  CHECK(sch.makespan == g.initial_cost);
  for (std::size_t i = 1; i < g.steps.size(); ++i) CHECK(sch.start[i] == sch.end[i - 1]);
}

TEST_CASE("schedule: two arms overlap where nothing orders their steps", "[planner][multi]") {
  // The handoff scene: left fetches the cup (1 + 2) while right comes to H
  // (1, at the same time), the handoff (1), right carries it to B (2): 6 of
  // the 7 actions' time.
  {
    const auto s = schedule_load("two_arms/handoff.yaml");
    const auto g = guide<abstraction::MultiArm>(s, "deliver");
    const auto sch = planner::schedule(g.steps);
    CHECK(g.initial_cost == 7);
    CHECK(sch.makespan == 6);
    for (std::size_t i = 1; i < g.steps.size(); ++i) CHECK(sch.end[i] >= sch.start[i]);
  }
  // Independent deliveries on both sides (drink1 to customer 2 on the left,
  // the snack to customer 4 on the right) overlap.
  {
    const auto s = schedule_load("two_arms/pr2_2_k4.yaml");
    const auto g = guide<abstraction::MultiArm>(s, "deliveries");
    const auto sch = planner::schedule(g.steps);
    INFO("sum " << g.initial_cost << ", makespan " << sch.makespan);
    CHECK(sch.makespan < g.initial_cost);
    // With the formula's letter only the two deliveries are ordered: each
    // arm's fetch and carry (1 + 2) run side by side.
    auto t = automaton::translate(*s.task("deliveries"));
    const auto masks = s.letter_masks(t.dfa->aps());
    const auto by_letter = planner::schedule(g.steps, [&](const abstraction::Step& x) {
      std::uint64_t l = 0;
      for (std::size_t o = 0; o < x.objects.size(); ++o)
        if (x.objects[o] < s.num_locations()) l |= masks[o * s.num_locations() + x.objects[o]];
      return l;
    });
    CHECK(by_letter.makespan == 3);
    CHECK(by_letter.makespan <= sch.makespan);
  }
  // task-plan writes it for several arms only.
  {
    const auto s = schedule_load("two_arms/handoff.yaml");
    auto t = automaton::translate(*s.task("deliver"));
    planner::TaskPlanOptions o;
    o.guide.strategy = product::Strategy::AStar;
    const auto r = planner::task_plan(s, *t.dfa, *s.task("deliver"), o);
    REQUIRE(r.plan.stats.makespan);
    CHECK(*r.plan.stats.makespan == 6);
    const auto one = schedule_load("baxter.yaml");
    auto t1 = automaton::translate(*one.task("phi4"));
    CHECK_FALSE(planner::task_plan(one, *t1.dfa, *one.task("phi4"), o).plan.stats.makespan);
  }
}
