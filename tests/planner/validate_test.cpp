// Task-level validation: real task-planner guides pass; each tampering is
// caught with the right message.
#include "validate_support.hpp"

using namespace ltlmp;
using namespace ltlmp::planner;
using namespace ltlmp::planner::test;
using abstraction::Manipulation;
using abstraction::Naive;

namespace {
const PlanFile& phi4() {
  static const PlanFile p = task_plan<Manipulation>(scenario("baxter.yaml"), *scenario("baxter.yaml").task("phi4"));
  return p;
}
ValidationReport check_plan(const PlanFile& p, const std::string& file = "baxter.yaml") {
  auto r = validate(scenario(file), p, nullptr);
  INFO(joined(r));
  CHECK_FALSE(mentions(r, "internal error"));
  return r;
}
}  // namespace

TEST_CASE("validate: task-planner guides are valid (both abstractions)", "[validate]") {
  for (const auto& [file, task] : std::vector<std::pair<std::string, std::string>>{
           {"baxter.yaml", "phi4"}, {"pr2_1.yaml", "phi1"}, {"pr2_1.yaml", "phi2"}}) {
    const auto& s = scenario(file);
    for (const PlanFile& p : {task_plan<Manipulation>(s, *s.task(task)), task_plan<Naive>(s, *s.task(task))}) {
      const auto r = validate(s, p, nullptr);
      INFO(file << " " << task << " " << p.abstraction << "\n" << joined(r));
      CHECK(r.valid());
      CHECK(r.steps == p.steps.size());
      CHECK_FALSE(r.motions_checked);
      // Through the JSON form too.
      auto back = parse_plan(to_json(p));
      REQUIRE(back);
      CHECK(validate(s, *back.plan, nullptr).valid());
    }
  }
  CHECK(phi4().steps.size() == 36);
  CHECK(*phi4().cost == 15);
}

TEST_CASE("validate: LTLf plans are checked on the whole word", "[validate]") {
  const auto& s = scenario("baxter.yaml");
  PlanFile p = task_plan<Manipulation>(s, "F(can@trash) & G(!snack@cus1)", true);
  auto r = validate(s, p, nullptr);
  INFO(joined(r));
  CHECK(r.valid());
  // As co-safe the formula is refused.
  p.semantics = "cosafe";
  r = validate(s, p, nullptr);
  CHECK(mentions(r, "plan: formula 'F(can@trash) & G(!snack@cus1)' is not co-safe"));
}

TEST_CASE("validate: the evaluator and the DFA agree on every prefix", "[validate]") {
  for (const std::string& f : {std::string(*scenario("baxter.yaml").task("phi4")), std::string("F(can@trash)"),
                               std::string("!can@cus2 U snack@trash"), std::string("F(can@trash & X(can@trash))")}) {
    PlanFile p = phi4();
    p.formula = f;
    // Recompute the dfa_state fields for this formula (a validated field).
    auto t = automaton::translate(f);
    REQUIRE(t);
    const auto& s = scenario("baxter.yaml");
    auto q = t.dfa->initial();
    std::optional<automaton::Letter> last;
    for (auto& st : p.steps) {
      automaton::Letter l = 0;
      for (unsigned k = 0; k < t.dfa->aps().size(); ++k) {
        const auto prop = *s.proposition(t.dfa->aps()[k]).proposition;
        const auto& at = object_of(st, s.objects()[prop.object].name);
        if (at != "gripper" && s.has_label(*s.node_index(at), prop.label)) l |= automaton::Letter{1} << k;
      }
      if (!last || *last != l) q = t.dfa->step(q, l);
      last = l;
      st.dfa_state = q;
    }
    for (std::size_t n = 1; n <= p.steps.size(); ++n) {
      PlanFile cut = p;
      cut.steps.resize(n);
      cut.cost = steps_cost(cut);
      const auto r = check_plan(cut);
      INFO(f << " prefix " << n << "\n" << joined(r));
      CHECK_FALSE(mentions(r, "internal error"));
      CHECK(r.problems.size() <= 1);   // at most: the word does not satisfy the formula
    }
  }
}

TEST_CASE("validate: wrong first step", "[validate]") {
  PlanFile p = phi4();
  p.steps[0].ee = "L1";
  const auto r = check_plan(p);
  INFO(joined(r));
  CHECK(mentions(r, "step 0: not the initial node (MOVE at I, empty gripper, initial placements): end effector at L1"));
  p = phi4();
  object_of(p.steps[0], "can") = "L3";
  CHECK(mentions(check_plan(p), "step 0: not the initial node (MOVE at I, empty gripper, initial placements): can at L3 (starts at L2)"));
}

TEST_CASE("validate: teleporting object", "[validate]") {
  PlanFile p = phi4();
  object_of(p.steps[8], "tipjar") = "L3";
  const auto r = check_plan(p);
  INFO(joined(r));
  CHECK(mentions(r, "step 8: tipjar moved from L6 to L3 without being carried (rule 5, MOVE -> MOVE leaves it in place)"));
}

TEST_CASE("validate: placing onto an occupied location", "[validate]") {
  PlanFile p = phi4();
  p.steps[19].ee = "L4";   // carry the snack to L4, where the can is
  p.steps[20].ee = "L4";
  const auto r = check_plan(p);
  INFO(joined(r));
  CHECK(mentions(r, "step 20: PLACE at L4 onto an occupied location (can is there)"));
}

TEST_CASE("validate: grasping nothing", "[validate]") {
  PlanFile p = phi4();
  p.steps[9].ee = "L3";   // go to the empty L3 instead of L5
  p.steps[10].ee = "L3";
  const auto r = check_plan(p);
  INFO(joined(r));
  CHECK(mentions(r, "step 10: GRASP at L3: grasping nothing (no object is there)"));
}

TEST_CASE("validate: skipped steps", "[validate]") {
  PlanFile p = phi4();
  p.steps.erase(p.steps.begin() + 2);   // the GRASP
  auto r = check_plan(p);
  INFO(joined(r));
  CHECK(mentions(r, "step 2: no rule leads from MOVE to HOLD"));
  p = phi4();
  p.steps.erase(p.steps.begin() + 4);   // HOLD at I between L2 and L4
  p.cost = steps_cost(p);
  r = check_plan(p);
  INFO(joined(r));
  CHECK(mentions(r, "step 4: HOLD from L2 to L4: not adjacent in the location graph (rule 2, HOLD -> HOLD)"));
}

TEST_CASE("validate: wrong holding", "[validate]") {
  PlanFile p = phi4();
  p.steps[12].holding = "can";
  auto r = check_plan(p);
  INFO(joined(r));
  CHECK(mentions(r, "step 12: objects puts snack in the gripper but holding is can"));
  CHECK(mentions(r, "step 12: holding can but objects puts it at L4"));
  p = phi4();
  p.steps[1].holding = "can";
  CHECK(mentions(check_plan(p), "step 1: MOVE holding can: the gripper is empty in MOVE and GRASP nodes"));
  p = phi4();
  p.steps[4].holding.reset();
  CHECK(mentions(check_plan(p), "step 4: HOLD with an empty gripper"));
}

TEST_CASE("validate: wrong cost", "[validate]") {
  PlanFile p = phi4();
  p.cost = 14;
  auto r = check_plan(p);
  INFO(joined(r));
  CHECK(r.problems.size() == 1);
  CHECK(mentions(r, "plan: cost 14 but the steps cost 15 under the initial weights"));
  p.cost.reset();
  CHECK(mentions(check_plan(p), "plan: cost is null"));
}

TEST_CASE("validate: a word that does not satisfy the formula", "[validate]") {
  PlanFile p = phi4();
  p.steps.resize(22);   // stops after placing the snack at L3
  p.cost = steps_cost(p);
  const auto r = check_plan(p);
  INFO(joined(r));
  REQUIRE(r.problems.size() == 1);
  CHECK(r.problems[0].text().rfind("plan: the plan's word does not satisfy", 0) == 0);
  CHECK(mentions(r, "co-safe, strong finite-trace reading"));
}

TEST_CASE("validate: unknown names", "[validate]") {
  PlanFile p = phi4();
  p.steps[5].objects[0].first = "bottle";
  auto r = check_plan(p);
  INFO(joined(r));
  CHECK(mentions(r, "step 5: unknown object 'bottle' (objects: can, snack, tipjar)"));
  CHECK(mentions(r, "step 5: object can missing from objects"));
  p = phi4();
  p.steps[5].ee = "L9";
  CHECK(mentions(check_plan(p), "step 5: unknown end-effector node 'L9'"));
  p = phi4();
  object_of(p.steps[5], "snack") = "I";
  CHECK(mentions(check_plan(p), "step 5: object snack at I, which is not a location of interest"));
  p = phi4();
  p.steps[5].objects.push_back({"can", "L1"});
  CHECK(mentions(check_plan(p), "step 5: object can listed twice"));
  p = phi4();
  p.steps[5].action = "JUMP";
  CHECK(mentions(check_plan(p), "step 5: unknown action 'JUMP'"));
  p = phi4();
  p.formula = "F(cup@trash)";
  CHECK(mentions(check_plan(p), "plan: formula 'F(cup@trash)': "));
  p.formula = "F(can@";
  CHECK(mentions(check_plan(p), "plan: formula 'F(can@': column"));
}

TEST_CASE("validate: wrong dfa_state is an error", "[validate]") {
  PlanFile p = phi4();
  p.steps[7].dfa_state = 0;
  const auto r = check_plan(p);
  INFO(joined(r));
  REQUIRE(r.problems.size() == 1);
  CHECK(r.problems[0].text() == "step 7: dfa_state 0 but the DFA of the formula is in state 1 after this step");
}

TEST_CASE("validate: status, semantics, abstraction, empty plans", "[validate]") {
  PlanFile p = phi4();
  p.status = "timeout";
  p.semantics = "ltl";
  p.abstraction = "packed";
  auto r = check_plan(p);
  CHECK(mentions(r, "plan: status is 'timeout', not 'solved'"));
  CHECK(mentions(r, "plan: unknown semantics 'ltl'"));
  CHECK(mentions(r, "plan: unknown abstraction 'packed'"));
  p = phi4();
  p.steps.clear();
  CHECK(mentions(check_plan(p), "plan: no steps"));
  // An interrupted anytime search writes its best guide with status
  // "stopped": a plan like any other; without a cost it is no plan.
  p = phi4();
  p.status = "stopped";
  CHECK(check_plan(p).valid());
  p.cost.reset();
  CHECK(mentions(check_plan(p), "plan: status is 'stopped', not 'solved'"));
}
