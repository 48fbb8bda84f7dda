// Validation of multi-arm plans (docs/validate.md, "Several arms"): the task
// planner's two-arm guides pass, and each tampering is caught by name.
#include "validate_support.hpp"

#include <random>

#include <ltlmp/planner/task_plan.hpp>

using namespace ltlmp;
using namespace ltlmp::planner;
using namespace ltlmp::planner::test;

namespace {
TaskPlanResult plan_task(const std::string& file, const std::string& task, product::Cost cost) {
  const auto& s = scenario(file);
  const std::string f = *s.task(task);
  auto t = automaton::translate(*ltl::parse(f).formula);
  REQUIRE(t);
  TaskPlanOptions o;
  o.guide.strategy = product::Strategy::AStar;
  o.guide.cost = cost;
  auto r = planner::task_plan(s, *t.dfa, f, o);
  REQUIRE(r.plan.status == "solved");
  return r;
}
PlanFile two_arm_plan(const std::string& file, const std::string& task) {
  auto r = plan_task(file, task, product::Cost::Sum);
  REQUIRE(r.plan.abstraction == "multi");
  return r.plan;
}
ValidationReport check(const PlanFile& p, const std::string& file = "two_arms/handoff.yaml") {
  auto r = validate(scenario(file), p, nullptr);
  INFO(joined(r));
  CHECK_FALSE(mentions(r, "internal error"));
  return r;
}
std::size_t handoff_step(const PlanFile& p) {
  for (std::size_t i = 1; i < p.steps.size(); ++i)
    if (p.steps[i].arm == "right" && p.steps[i].action == "HOLD" && p.steps[i - 1].arms[1].action == "MOVE") return i;
  FAIL("no handoff");
  return 0;
}
}  // namespace

TEST_CASE("validate: two-arm guides are valid, through JSON too", "[validate][multi]") {
  for (const auto& [file, task] : std::vector<std::pair<std::string, std::string>>{
           {"two_arms/handoff.yaml", "deliver"}, {"two_arms/handoff.yaml", "there_and_back"},
           {"two_arms/pr2_2_k4.yaml", "phi3"}, {"two_arms/pr2_2_k4.yaml", "deliveries"}}) {
    const PlanFile p = two_arm_plan(file, task);
    const auto r = check(p, file);
    INFO(file << " " << task << "\n" << joined(r));
    CHECK(r.valid());
    auto back = parse_plan(to_json(p));
    REQUIRE(back);
    CHECK(check(*back.plan, file).valid());
  }
}

TEST_CASE("validate: makespan-optimal guides are valid, their makespan checked", "[validate][multi][makespan]") {
  for (const auto& [file, task] : std::vector<std::pair<std::string, std::string>>{
           {"two_arms/pr2_2_k4.yaml", "phi3"}, {"two_arms/baxter.yaml", "phi4"}, {"pr2_2_k4.yaml", "phi3"}}) {
    const auto r = plan_task(file, task, product::Cost::Makespan);
    REQUIRE(r.plan.stats.makespan);
    CHECK(*r.plan.stats.makespan == r.cost);
    CHECK(r.plan.stats.minimised == "makespan");
    INFO(file << " " << task);
    CHECK(check(r.plan, file).valid());
    PlanFile p = r.plan;
    p.stats.makespan = *p.stats.makespan + 1;
    CHECK(mentions(check(p, file), "stats.makespan"));
  }
}

TEST_CASE("validate: two-arm tampering is caught with the arm's name", "[validate][multi]") {
  const PlanFile good = two_arm_plan("two_arms/handoff.yaml", "deliver");
  const std::size_t h = handoff_step(good);
  {  // the left arm goes where it does not reach
    PlanFile p = good;
    p.steps[1].arms[0].ee = "B";
    if (p.steps[1].arm == "left") p.steps[1].ee = "B";
    CHECK(mentions(check(p), "left at B, which the arm does not reach"));
  }
  {  // the receiver leaves H while it takes the cup
    PlanFile p = two_arm_plan("two_arms/handoff.yaml", "deliver");
    auto r = validate(scenario("two_arms/handoff.yaml"), p, nullptr);
    REQUIRE(r.valid());
    // Both arms act at once, and it is no handoff: the receiver jumps.
    p.steps[h].arms[1].ee = "IR";
    p.steps[h].ee = "IR";
    CHECK(mentions(check(p), "handoff from left to right: the end effectors stay where they are"));
  }
  {  // both arms act at once outside a handoff
    PlanFile p = good;
    p.steps[1].arms[1].ee = "H";
    CHECK(mentions(check(p), "2 arms act at once (left, right) and it is no handoff"));
  }
  {  // a makespan the steps do not take
    PlanFile p = good;
    REQUIRE(p.stats.makespan);
    p.stats.makespan = *p.stats.makespan - 1;
    CHECK(mentions(check(p), "stats.makespan 5 but the steps take 6 with the arms acting at once"));
  }
  {  // the wrong arm named
    PlanFile p = good;
    p.steps[1].arm = "right";
    CHECK(mentions(check(p), "are not those of arm right"));
    p.steps[1].arm = "middle";
    CHECK(mentions(check(p), "arm 'middle' is not one of the scenario's (left, right)"));
  }
  {  // the cup in a gripper no arm has, or held by nobody
    PlanFile p = good;
    p.steps[h].arms[1].holding.reset();
    p.steps[h].holding.reset();
    const auto r = check(p);
    CHECK(mentions(r, "right: HOLD with an empty gripper"));
  }
  {  // the wrong cost: the handoff is worth 1
    PlanFile p = good;
    p.cost = 6;
    CHECK(mentions(check(p), "cost 6 but the steps cost 7"));
  }
  {  // a one-arm plan on a two-arm scene
    PlanFile p = good;
    p.abstraction = "manipulation";
    CHECK(mentions(check(p), "the scene has 2 arms"));
  }
  {  // arms listed in another order
    PlanFile p = good;
    for (auto& st : p.steps) std::swap(st.arms[0], st.arms[1]);
    CHECK(mentions(check(p), "arms[0] is 'right'; the scenario's arm 0 is 'left'"));
  }
}
