// Relevance (scene::reduce_irrelevant, docs/search.md "Relevance"): what is
// left out, and that leaving it out is exact — on random scenes with objects
// the task never names, the reduced search's optimal cost is the whole
// scene's and its plan is a valid plan of the whole scene.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <string>

#include <ltlmp/planner/task_plan.hpp>
#include <ltlmp/planner/validate.hpp>
#include <ltlmp/scene/load.hpp>
#include <ltlmp/scene/relevance.hpp>

using namespace ltlmp;

namespace {

scene::Scenario relevance_load(const std::string& yaml) {
  auto r = scene::load_scenario_string(yaml);
  REQUIRE(r.scenario);
  return std::move(*r.scenario);
}

scene::Scenario load_file(const std::string& name) {
  auto r = scene::load_scenario_file(std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/" + name);
  REQUIRE(r.scenario);
  return std::move(*r.scenario);
}

planner::TaskPlanResult plan(const scene::Scenario& s, const std::string& formula, bool relevance,
                             const std::string& abstraction = "manipulation",
                             automaton::Semantics sem = automaton::Semantics::CoSafe,
                             product::Strategy strategy = product::Strategy::Dijkstra, bool symmetry = false) {
  const auto t = planner::task_dfa(s, "test", "", formula, sem);
  planner::TaskPlanOptions o;
  o.abstraction = abstraction;
  o.semantics = sem;
  o.relevance = relevance;
  o.explain = false;
  o.guide.strategy = strategy;
  o.guide.symmetry = symmetry;
  o.guide.stop.max_stored = 2'000'000;
  return planner::task_plan(s, t.dfa, t.formula, o);
}

// Locations: `labelled` of them carry a or b, the rest none; default graph
// or two intermediate areas. Objects o0.. are named by the task, x0.. are
// not and stand on unlabelled spots.
std::string random_scene(std::mt19937& rng, int& named) {
  std::uniform_int_distribution<int> nl(6, 8), coin(0, 1);
  const int L = nl(rng);
  const int labelled = std::uniform_int_distribution<int>(1, 2)(rng);
  named = std::uniform_int_distribution<int>(1, 2)(rng);
  const int unnamed = std::uniform_int_distribution<int>(1, std::min(3, L - labelled - 1 - named))(rng);
  std::string y = "name: random\nlocations:\n";
  // L0 carries a and L1 b (so that both labels exist), further labelled spots either.
  for (int i = 0; i < L; ++i)
    y += "  - {name: L" + std::to_string(i) + ", labels: [" +
         (i == 0 ? "a" : i == 1 || (i < labelled + 1 && coin(rng)) ? "b" : i < labelled + 1 ? "a" : "") + "]}\n";
  y += "objects:\n";
  // Named objects anywhere free; unnamed on the unlabelled spots from the end.
  std::vector<int> spots;
  for (int i = 0; i < L - unnamed; ++i) spots.push_back(i);
  std::shuffle(spots.begin(), spots.end(), rng);
  for (int o = 0; o < named; ++o) y += "  - {name: o" + std::to_string(o) + ", at: L" + std::to_string(spots[o]) + "}\n";
  for (int x = 0; x < unnamed; ++x) y += "  - {name: x" + std::to_string(x) + ", at: L" + std::to_string(L - 1 - x) + "}\n";
  if (coin(rng)) {   // two intermediate areas: even spots on M, odd on N
    y += "location_graph:\n  intermediate: [M, N]\n  edges: [[M, N]";
    for (int i = 0; i < L; ++i) y += std::string(", [L") + std::to_string(i) + (i % 2 ? ", N]" : ", M]");
    y += "]\n";
  }
  return y;
}

std::string random_task(std::mt19937& rng, int named) {
  std::uniform_int_distribution<int> obj(0, named - 1), lab(0, 1), t(0, 7);
  auto p = [&] { return "o" + std::to_string(obj(rng)) + "@" + (lab(rng) ? "a" : "b"); };
  switch (t(rng)) {
    case 0: return "F(" + p() + ")";
    case 1: return "F(" + p() + " & F(" + p() + "))";
    case 2: return "F(" + p() + ") & F(" + p() + ")";
    case 3: return "!" + p() + " U " + p();
    case 4: return "F(" + p() + " & X(" + p() + "))";
    case 5: return "F(" + p() + " & !" + p() + ") & F(" + p() + ")";
    case 6: return "F(" + p() + " & F(!" + p() + " & F(" + p() + ")))";
    default: return "F(" + p() + ") | (F(" + p() + ") & F(" + p() + "))";
  }
}

}  // namespace

TEST_CASE("relevance leaves out the unnamed objects on unnamed spots of a large twin class", "[planner][relevance]") {
  const auto s = load_file("generated/scale_n24_m48.yaml");
  const auto t = planner::task_dfa(s, "scale", "deliver", "", automaton::Semantics::CoSafe);
  const auto r = scene::reduce_irrelevant(s, t.dfa.aps());
  REQUIRE(r);
  // x0..x3 block the regions (A1, B1, B2, C1: named spots), x4..x15 stand on S spots.
  CHECK(r->dropped.size() == 12);
  for (auto x : r->dropped) {
    CHECK(s.objects()[x].name[0] == 'x');
    CHECK(s.node_name(s.objects()[x].at)[0] == 'S');
  }
  CHECK(r->scenario.num_objects() == 12);
  CHECK(r->scenario.num_locations() == 36);
  CHECK(r->scenario.num_nodes() == s.num_nodes() - 12);
  CHECK(r->freed.size() == 12);
  for (auto l : r->freed) CHECK(r->reduced_node(l) == 0xffffffffu);
  // The freed spots are gone, their twins stay: distances are unchanged.
  for (std::uint32_t a = 0; a < r->scenario.num_nodes(); ++a)
    for (std::uint32_t b = 0; b < r->scenario.num_nodes(); ++b)
      CHECK(r->scenario.hops(a, b) == s.hops(r->node_of[a], r->node_of[b]));
  for (std::uint32_t o = 0; o < r->scenario.num_objects(); ++o) {
    CHECK(r->scenario.objects()[o].name == s.objects()[r->object_of[o]].name);
    CHECK(r->node_of[r->scenario.objects()[o].at] == s.objects()[r->object_of[o]].at);
  }
}

TEST_CASE("relevance leaves nothing out when the twins are too few or the spot is named", "[planner][relevance]") {
  // Three objects, three unlabelled twins: |T| = 3 >= 3 objects, x is left out.
  const std::string base =
      "locations:\n  - {name: A, labels: [a]}\n  - {name: S1}\n  - {name: S2}\n  - {name: S3}\n"
      "objects:\n  - {name: o, at: S1}\n  - {name: p, at: S2}\n  - {name: x, at: S3}\n";
  const auto s = relevance_load(base);
  const auto t = planner::task_dfa(s, "t", "", "F(o@a) & F(p@a)", automaton::Semantics::CoSafe);
  auto r = scene::reduce_irrelevant(s, t.dfa.aps());
  REQUIRE(r);   // |T| = 3 >= 3 objects
  CHECK(r->dropped.size() == 1);
  // One twin fewer: S3 alone cannot stand in for everything o and p might park.
  const auto s2 = relevance_load("locations:\n  - {name: A, labels: [a]}\n  - {name: S1}\n  - {name: S2}\n"
                       "objects:\n  - {name: o, at: S1}\n  - {name: p, at: A}\n  - {name: x, at: S2}\n");
  const auto t2 = planner::task_dfa(s2, "t", "", "F(o@a) & F(p@a)", automaton::Semantics::CoSafe);
  CHECK_FALSE(scene::reduce_irrelevant(s2, t2.dfa.aps()));
  // A task naming x's spot keeps x; p (unnamed) goes: its class is {A, S1,
  // S2} (A's label is not the task's), 3 >= 3.
  auto dropped = [&](const std::string& f) {
    const auto task = planner::task_dfa(s, "t", "", f, automaton::Semantics::CoSafe);
    auto red = scene::reduce_irrelevant(s, task.dfa.aps());
    std::vector<std::string> names;
    if (red)
      for (auto o : red->dropped) names.push_back(s.objects()[o].name);
    return names;
  };
  CHECK(dropped("F(o@S3)") == std::vector<std::string>{"p"});
  // A task naming x keeps x; o and p go.
  CHECK(dropped("F(x@a)") == std::vector<std::string>{"o", "p"});
  // Naming two objects: x alone has too few twins to stand in for both.
  CHECK(dropped("F(o@a) & F(p@A)") == std::vector<std::string>{"x"});
  CHECK(dropped("F(o@a) & F(p@S3)").empty());
}

TEST_CASE("the reduced search's optimum is the whole scene's on random scenes", "[planner][relevance]") {
  std::mt19937 rng(20261217);
  int reduced = 0, solved = 0;
  for (int i = 0; i < 150; ++i) {
    int named = 0;
    const std::string yaml = random_scene(rng, named);
    const auto s = relevance_load(yaml);
    const std::string f = random_task(rng, named);
    const bool naive = i % 3 == 2;
    const auto sem = i % 4 == 3 ? automaton::Semantics::Ltlf : automaton::Semantics::CoSafe;
    const std::string abs = naive ? "naive" : "manipulation";
    INFO(yaml << "task: " << f << "\nabstraction: " << abs << (sem == automaton::Semantics::Ltlf ? ", ltlf" : ""));
    const auto full = plan(s, f, false, abs, sem);
    const auto part = plan(s, f, true, abs, sem);
    REQUIRE(full.search.stop_reason == search::StopReason::None);
    CHECK(part.plan.status == full.plan.status);
    if (part.plan.stats.left_out_objects) ++reduced;
    if (!full.solved()) continue;
    ++solved;
    CHECK(part.cost == full.cost);
    CHECK(part.optimal);
    // Every object is in the plan's steps, and the plan is one of the whole scene.
    REQUIRE(!part.plan.steps.empty());
    CHECK(part.plan.steps.front().objects.size() == s.num_objects());
    planner::ValidationReport rep;
    planner::validate_task(s, part.plan, rep);
    CHECK(rep.lines() == std::vector<std::string>{});
    // A* on the reduction with symmetry agrees too.
    const auto astar = plan(s, f, true, abs, sem, product::Strategy::AStar, true);
    CHECK(astar.cost == full.cost);
  }
  INFO("reduced " << reduced << " of 150, solved " << solved);
  CHECK(reduced >= 60);
  CHECK(solved >= 60);
}

TEST_CASE("relevance is exact on the scale family and makes the states narrower", "[planner][relevance]") {
  const auto s = load_file("generated/scale_n10_m20.yaml");
  const auto full = plan(s, *s.task("deliver"), false, "manipulation", automaton::Semantics::CoSafe,
                         product::Strategy::AStar, true);
  const auto part = plan(s, *s.task("deliver"), true, "manipulation", automaton::Semantics::CoSafe,
                         product::Strategy::AStar, true);
  REQUIRE(full.solved());
  REQUIRE(part.solved());
  CHECK(part.cost == full.cost);
  CHECK(part.optimal);
  REQUIRE(part.plan.stats.left_out_objects);
  CHECK(*part.plan.stats.left_out_objects > 0);
  CHECK_FALSE(full.plan.stats.left_out_objects);
  planner::ValidationReport rep;
  planner::validate_task(s, part.plan, rep);
  CHECK(rep.valid());
}

TEST_CASE("relevance stays exact with two arms (twins must be reached by the same arms)", "[planner][relevance][multi]") {
  std::mt19937 rng(20261224);
  int reduced = 0, solved = 0, skipped = 0;
  for (int i = 0; i < 80; ++i) {
    int named = 0;
    std::string yaml = random_scene(rng, named);
    // Two arms: each reaches the intermediate areas and a random part of the
    // locations (every location some arm's), so twin classes split by reach.
    const bool graph = yaml.find("location_graph") != std::string::npos;
    std::vector<std::string> locs;
    for (int k = 0; k < 10; ++k)
      if (yaml.find("{name: L" + std::to_string(k) + ",") != std::string::npos) locs.push_back("L" + std::to_string(k));
    std::string reach[2] = {graph ? "M, N" : "I", graph ? "M, N" : "I"};
    std::uniform_int_distribution<int> who(0, 2);
    for (const auto& l : locs) {
      const int w = who(rng);   // 0: arm 0, 1: arm 1, 2: both
      if (w != 1) reach[0] += ", " + l;
      if (w != 0) reach[1] += ", " + l;
    }
    yaml += "robot:\n  arms:\n";
    for (int k = 0; k < 2; ++k)
      yaml += "    - {name: a" + std::to_string(k) + ", at: " + (graph ? (k ? "N" : "M") : "I") + ", reach: [" + reach[k] + "]}\n";
    const auto s = relevance_load(yaml);
    const std::string f = random_task(rng, named);
    INFO(yaml << "task: " << f);
    // A* (optimal); two arms without symmetry reduction make large products:
    // a whole-scene search that runs out of its 2M states is not compared.
    const auto full = plan(s, f, false, "multi", automaton::Semantics::CoSafe, product::Strategy::AStar);
    if (full.search.stop_reason != search::StopReason::None) {
      ++skipped;
      continue;
    }
    const auto part = plan(s, f, true, "multi", automaton::Semantics::CoSafe, product::Strategy::AStar);
    REQUIRE(part.search.stop_reason == search::StopReason::None);
    CHECK(part.plan.status == full.plan.status);
    if (part.plan.stats.left_out_objects) ++reduced;
    if (!full.solved()) continue;
    ++solved;
    CHECK(part.cost == full.cost);
    planner::ValidationReport rep;
    planner::validate_task(s, part.plan, rep);
    CHECK(rep.lines() == std::vector<std::string>{});
  }
  INFO("reduced " << reduced << " of 80, solved " << solved << ", too large " << skipped);
  CHECK(skipped <= 20);
  CHECK(reduced >= 20);
  CHECK(solved >= 30);
}
