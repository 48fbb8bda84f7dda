// Explanations of infeasible tasks (planner::explain_infeasible): on random
// task-level scenes, the conjuncts an explanation names are infeasible
// together, and dropping any one of them makes the rest feasible.
#include <catch2/catch.hpp>

#include <fmt/core.h>
#include <random>
#include <string>
#include <vector>

#include <ltlmp/planner/task_plan.hpp>
#include <ltlmp/scene/load.hpp>

namespace {

using namespace ltlmp;

// A scene of 2-3 objects on 3-5 locations (one spot each), labels a and b
// on some of them.
std::string random_scene(std::mt19937& rng, int& objects, int& locations) {
  objects = std::uniform_int_distribution<int>(2, 3)(rng);
  locations = std::uniform_int_distribution<int>(objects + 1, 5)(rng);
  std::string y = "name: random\nlocations:\n";
  for (int l = 0; l < locations; ++l)
    y += fmt::format("  - {{name: L{}, labels: [{}]}}\n", l, l % 2 == 0 ? "a" : "b");
  y += "objects:\n";
  for (int o = 0; o < objects; ++o) y += fmt::format("  - {{name: o{}, at: L{}}}\n", o, o);
  return y;
}

// One conjunct: a delivery, two objects in one place (impossible with one
// spot per location), a sequence, a fact about the initial state, or an
// ordering of two arrivals. No X: the product reads a letter only when the
// labelling over the formula's own propositions changes, so a conjunct with
// X can be infeasible alone and feasible beside others that change the
// labelling in between (explain_infeasible's minimality needs X-free
// conjuncts; docs/planner.md).
std::string random_conjunct(std::mt19937& rng, int objects, int locations) {
  auto obj = [&] { return std::uniform_int_distribution<int>(0, objects - 1)(rng); };
  auto loc = [&] { return std::uniform_int_distribution<int>(0, locations - 1)(rng); };
  // Kinds 2 and 4 are infeasible alone so often that they are drawn rarely;
  // the orderings (6) make the sets that are infeasible only together.
  std::discrete_distribution<int> kind({3, 0, 1, 2, 1, 2, 6});
  switch (kind(rng)) {
    case 6: {
      // "b gets to L first, before a is ever there": two of these with a
      // and b swapped are feasible alone and infeasible together.
      const int a = obj(), b = (a + 1) % objects, l = std::uniform_int_distribution<int>(1, 2)(rng);
      return fmt::format("(!o{}@L{}) U (o{}@L{})", a, l, b, l);
    }
    case 0:
    case 1: return fmt::format("F(o{}@L{})", obj(), loc());
    case 2: {
      const int a = obj(), b = (a + 1) % objects;
      return fmt::format("F(o{}@L{} & o{}@L{})", a, loc(), b, loc());
    }
    case 3: return fmt::format("F(o{}@a & F(o{}@b))", obj(), obj());
    case 4: return fmt::format("o{}@L{}", obj(), loc());
    default: return fmt::format("F(o{}@L{} & F(o{}@L{}))", obj(), loc(), obj(), loc());
  }
}

std::string conjunction(const std::vector<std::string>& parts) {
  std::string f;
  for (const auto& p : parts) f += (f.empty() ? "" : " & ") + ("(" + p + ")");
  return f;
}

std::string status_of(const scene::Scenario& s, const std::string& formula) {
  const auto t = planner::task_dfa(s, "random", "", formula, automaton::Semantics::CoSafe);
  planner::TaskPlanOptions o;
  o.guide.strategy = product::Strategy::Dijkstra;
  o.explain = false;
  return planner::task_plan(s, t.dfa, t.formula, o).plan.status;
}

}  // namespace

TEST_CASE("explanations of 100 random infeasible tasks are infeasible and 1-minimal", "[planner][explain]") {
  std::mt19937 rng(20261217);
  int found = 0, tries = 0, several = 0, dropped = 0;
  while (found < 100 && tries < 5000) {
    ++tries;
    int objects = 0, locations = 0;
    auto loaded = scene::load_scenario_string(random_scene(rng, objects, locations));
    REQUIRE(loaded);
    const scene::Scenario& s = *loaded.scenario;
    std::vector<std::string> parts;
    const int n = std::uniform_int_distribution<int>(2, 5)(rng);
    for (int i = 0; i < n; ++i) parts.push_back(random_conjunct(rng, objects, locations));
    const std::string formula = conjunction(parts);
    const auto t = planner::task_dfa(s, "random", "", formula, automaton::Semantics::CoSafe);
    planner::TaskPlanOptions o;
    const auto r = planner::task_plan(s, t.dfa, t.formula, o);
    if (r.plan.status != "infeasible") continue;
    ++found;
    INFO("formula " << formula);
    REQUIRE(r.plan.explanation);
    const auto& e = *r.plan.explanation;
    CHECK(e.minimal);
    REQUIRE(!e.conjuncts.empty());
    CHECK(e.conjuncts.size() <= parts.size());
    several += e.conjuncts.size() > 1 ? 1 : 0;
    dropped += e.conjuncts.size() < parts.size() ? 1 : 0;
    CHECK(!e.text.empty());
    // Infeasible on its own ...
    CHECK(status_of(s, conjunction(e.conjuncts)) == "infeasible");
    // ... and without any one of its conjuncts, feasible.
    if (e.conjuncts.size() > 1) {
      for (std::size_t i = 0; i < e.conjuncts.size(); ++i) {
        auto rest = e.conjuncts;
        rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i));
        INFO("without " << e.conjuncts[i]);
        CHECK(status_of(s, conjunction(rest)) == "solved");
      }
    }
  }
  CHECK(found == 100);
  // The minimisation had work to do: conjuncts dropped, and sets of several
  // that are infeasible only together.
  INFO(several << " explanations of several conjuncts, " << dropped << " with conjuncts dropped");
  CHECK(dropped > 20);
  CHECK(several > 5);
}

TEST_CASE("an explanation is written to the plan file and read back", "[planner][explain]") {
  planner::PlanFile p;
  p.status = "infeasible";
  p.formula = "F(a@L1) & F(b@L1)";
  p.explanation = planner::PlanExplanation{"x", {"F(a@L1)", "F(b@L1)"}, {"fact"}, false, {"cause"}};
  const auto back = planner::parse_plan(planner::to_json(p));
  REQUIRE(back);
  REQUIRE(back.plan->explanation);
  CHECK(*back.plan->explanation == *p.explanation);
}
