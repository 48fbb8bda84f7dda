#include <catch2/catch.hpp>

#include <tuple>
#include <vector>

#include <ltlmp/planner/plan_file.hpp>

using namespace ltlmp::planner;

namespace {
PlanFile sample() {
  PlanFile p;
  p.formula = "F(can@trash)";
  p.cost = 3;
  p.steps = {{"MOVE", "I", std::nullopt, {{"can", "A1"}, {"snack", "P"}}, 0, "", {}},
             {"MOVE", "A1", std::nullopt, {{"can", "A1"}, {"snack", "P"}}, 0, "", {}},
             {"GRASP", "A1", std::nullopt, {{"can", "A1"}, {"snack", "P"}}, 0, "", {}},
             {"HOLD", "A1", "can", {{"can", "gripper"}, {"snack", "P"}}, 0, "", {}}};
  p.stats.dfa_states = 2;
  p.stats.iterations = 1;
  p.joints = {"j1", "j2"};
  p.motions = {{0, 1, std::nullopt, {{0.0, 0.5}, {0.25, 0.75}}}};
  return p;
}
}  // namespace

TEST_CASE("plan files round-trip through JSON", "[plan_file]") {
  const PlanFile p = sample();
  const std::string text = to_json(p);
  CHECK(text.find("\"status\": \"solved\"") != std::string::npos);
  auto back = parse_plan(text);
  INFO(back.error);
  REQUIRE(back);
  CHECK(*back.plan == p);
  // A task-level plan has no joints/motions keys.
  PlanFile t = p;
  t.joints.clear();
  t.motions.clear();
  CHECK(to_json(t).find("motions") == std::string::npos);
  CHECK(*parse_plan(to_json(t)).plan == t);
  // stats.unreachable: written only when there are pairs, read back in order.
  CHECK(text.find("unreachable") == std::string::npos);
  PlanFile u = p;
  u.stats.unreachable = {{"C2", "tipjar"}, {"A1", "snack"}};
  const std::string with = to_json(u);
  CHECK(with.find("\"unreachable\"") != std::string::npos);
  CHECK(with.find("\"location\": \"C2\"") != std::string::npos);
  auto ub = parse_plan(with);
  INFO(ub.error);
  REQUIRE(ub);
  CHECK(ub.plan->stats.unreachable == u.stats.unreachable);
}

TEST_CASE("malformed plan files are refused naming the key", "[plan_file]") {
  const std::pair<const char*, const char*> bad[] = {
      {"{", "not valid JSON"},
      {"[]", "top level"},
      {R"({"formula": "F a"})", "status: missing"},
      {R"({"status": "done"})", "'done'"},
      {R"({"status": "solved", "formula": "F a", "semantics": "cosafe", "abstraction": "m", "cost": 1,
          "steps": [{"action": "JUMP", "ee": "I", "holding": null, "objects": {}, "dfa_state": 0}]})",
       "steps[0].action"},
      {R"({"status": "solved", "formula": "F a", "semantics": "cosafe", "abstraction": "m", "cost": 1,
          "steps": [{"action": "MOVE", "ee": "I", "holding": null, "objects": {"can": 3}, "dfa_state": 0}]})",
       "steps[0].objects.can"},
      {R"({"status": "solved", "formula": "F a", "semantics": "cosafe", "abstraction": "m", "cost": 1,
          "steps": [], "motions": [{"first_step": 0, "last_step": 1, "holding": null, "path": [[0, "x"]]}]})",
       "motions[0].path[0]"},
      {R"({"status": "solved", "formula": "F a", "semantics": "cosafe", "abstraction": "m", "cost": "1", "steps": []})",
       "cost"},
      {R"({"status": "solved", "formula": "F a", "semantics": "cosafe", "abstraction": "m", "cost": 1, "steps": [],
          "stats": {"unreachable": {"location": "C2"}}})",
       "stats.unreachable: expected an array"},
      {R"({"status": "solved", "formula": "F a", "semantics": "cosafe", "abstraction": "m", "cost": 1, "steps": [],
          "stats": {"unreachable": [{"location": "C2"}]}})",
       "stats.unreachable[0].object: missing"},
  };
  for (const auto& [text, needle] : bad) {
    auto r = parse_plan(text, "plan.json");
    INFO(text << "\n=> " << r.error);
    CHECK_FALSE(r);
    CHECK(r.error.rfind("plan.json: ", 0) == 0);
    CHECK(r.error.find(needle) != std::string::npos);
  }
  CHECK(read_plan_file("/no/such/plan.json").error.find("cannot read") != std::string::npos);
}

TEST_CASE("plan files with several arms round-trip, a bad arm entry names its key", "[plan_file][multi]") {
  PlanFile p = sample();
  p.abstraction = "multi";
  p.motions.clear();
  p.joints.clear();
  for (auto& s : p.steps) {
    s.arm = "left";
    s.arms = {{"left", s.action, s.ee, s.holding}, {"right", "MOVE", "IR", std::nullopt}};
  }
  const std::string text = to_json(p);
  CHECK(text.find("\"arms\"") != std::string::npos);
  auto back = parse_plan(text);
  INFO(back.error);
  REQUIRE(back);
  CHECK(*back.plan == p);
  // One arm: no arm keys are written.
  CHECK(to_json(sample()).find("\"arms\"") == std::string::npos);
  std::string bad = text;
  // The first arm entry at IR: its action (keys are written in order:
  // action, ee, holding, name) becomes FLY.
  const auto ir = bad.find("\"IR\"");
  REQUIRE(ir != std::string::npos);
  bad.replace(bad.rfind("\"MOVE\"", ir), 6, "\"FLY\"");
  auto r = parse_plan(bad, "plan.json");
  REQUIRE_FALSE(r);
  CHECK(r.error.find("steps[0].arms[1].action: 'FLY' is not one of MOVE") != std::string::npos);
  // The schedule's times and the makespan round-trip; bad ones name the key.
  PlanFile t = p;
  for (std::size_t i = 0; i < t.steps.size(); ++i) {
    t.steps[i].start = static_cast<double>(i);
    t.steps[i].end = static_cast<double>(i) + (i == 1 ? 1.0 : 0.0);
  }
  t.stats.makespan = 4;
  t.stats.minimised = "makespan";
  auto tb = parse_plan(to_json(t));
  INFO(tb.error);
  REQUIRE(tb);
  CHECK(*tb.plan == t);
  for (const auto& [from, to, message] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"\"start\": 1.0", "\"start\": -1.0", "steps[1].start: expected a time >= 0"},
           {"\"end\": 2.0", "\"end\": 0.5", "steps[1].end: before start"},
           {"\"minimised\": \"makespan\"", "\"minimised\": \"speed\"", "stats.minimised: expected \"sum\" or \"makespan\""}}) {
    std::string text2 = to_json(t);
    const auto at = text2.find(from);
    INFO(from << "\n" << text2);
    REQUIRE(at != std::string::npos);
    text2.replace(at, from.size(), to);
    auto bad2 = parse_plan(text2);
    REQUIRE_FALSE(bad2);
    CHECK(bad2.error.find(message) != std::string::npos);
  }
}

TEST_CASE("plan files with several arms' motions round-trip, bad arm fields name their key", "[plan_file][multi]") {
  PlanFile p = sample();
  p.abstraction = "multi";
  for (auto& s : p.steps) {
    s.arm = "left";
    s.arms = {{"left", s.action, s.ee, s.holding}, {"right", "MOVE", "IR", std::nullopt}};
  }
  p.joints = {"l1", "l2", "r1"};
  p.arm_joints = {{"left", {"l1", "l2"}}, {"right", {"r1"}}};
  p.motions = {{0, 0, std::nullopt, {{0.0, 1.0}, {0.5, 1.5}}, "left"},
               {0, 1, std::nullopt, {{2.0}, {2.5}}, "right", true}};
  const std::string text = to_json(p);
  CHECK(text.find("\"arm_joints\"") != std::string::npos);
  CHECK(text.find("\"with_previous\": true") != std::string::npos);
  auto back = parse_plan(text);
  INFO(back.error);
  REQUIRE(back);
  CHECK(*back.plan == p);
  auto refused = [&](const std::string& from, const std::string& to, const std::string& message) {
    std::string bad = text;
    const auto at = bad.find(from);
    REQUIRE(at != std::string::npos);
    bad.replace(at, from.size(), to);
    auto r = parse_plan(bad, "plan.json");
    INFO(bad);
    REQUIRE_FALSE(r);
    CHECK_THAT(r.error, Catch::Contains(message));
  };
  refused("\"with_previous\": true", "\"with_previous\": 1", "motions[1].with_previous: expected true or false");
  refused("\"arm\": \"right\",\n      \"first_step\"", "\"arm\": \"\",\n      \"first_step\"",
          "motions[1].arm: expected an arm's name");
  refused("\"arm\": \"left\",\n      \"joints\"", "\"arm\": 3,\n      \"joints\"", "arm_joints[0].arm");
  refused("\"arm\": \"right\",\n      \"joints\"", "\"arm\": \"left\",\n      \"joints\"", "arm_joints[1].arm: 'left' appears twice");
}
