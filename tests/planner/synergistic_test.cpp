// The synergistic layer (thesis Sec. 4.2): its loop on a scripted backend and
// a fake geometry (routing around failed segments, recalling solved ones,
// timeout, infeasible), and end to end on Baxter with OMPL.
#include <catch2/catch.hpp>

#include <atomic>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/ltl/parse.hpp>
#include <ltlmp/motion/ompl_backend.hpp>
#include <ltlmp/motion/scripted_backend.hpp>
#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/synergistic.hpp>
#include <ltlmp/scene/load.hpp>

#include "../product/cosafe_eval.hpp"
#include "image_geometry.hpp"

namespace {

using namespace ltlmp;
using motion::Configuration;

std::string scenario_path(const std::string& f) { return std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/" + f; }

scene::Scenario synergistic_load(const std::string& f) {
  auto r = scene::load_scenario_file(scenario_path(f));
  REQUIRE(r);
  return std::move(*r.scenario);
}

// Images that say what they are (image_geometry.hpp).
using FakeGeometry = test::ImageGeometry;

bool contains(const std::vector<Configuration>& v, const Configuration& q) {
  return std::find(v.begin(), v.end(), q) != v.end();
}

// The plan is a path of the manipulation action graph, every MOVE/HOLD run
// but a trailing one has a motion from the previous post-image (or the start)
// to a pre-image of the next GRASP/PLACE, and its word satisfies the formula.
void check_plan(const scene::Scenario& s, const planner::PlanFile& p, const planner::Geometry& geo,
                const std::string& formula) {
  REQUIRE(p.status == "solved");
  REQUIRE(!p.steps.empty());
  CHECK(p.steps.front().action == "MOVE");
  const std::map<std::string, std::set<std::string>> next{
      {"MOVE", {"MOVE", "GRASP"}}, {"GRASP", {"HOLD"}}, {"HOLD", {"HOLD", "PLACE"}}, {"PLACE", {"MOVE"}}};
  for (std::size_t i = 1; i < p.steps.size(); ++i) CHECK(next.at(p.steps[i - 1].action).count(p.steps[i].action) == 1);

  std::size_t expected_first = 0;
  Configuration start = geo.start();
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    const auto& a = p.steps[i].action;
    if (a != "MOVE" && a != "HOLD") continue;
    std::size_t j = i;
    while (j + 1 < p.steps.size() && (p.steps[j + 1].action == "MOVE" || p.steps[j + 1].action == "HOLD")) ++j;
    if (j + 1 == p.steps.size()) break;  // trailing run: no motion
    REQUIRE(k < p.motions.size());
    const auto& m = p.motions[k++];
    CHECK(m.first_step == i);
    CHECK(m.last_step == j);
    CHECK(m.holding == p.steps[i].holding);
    REQUIRE(m.path.size() >= 2);
    CHECK(m.path.front() == start);
    const auto& end = p.steps[j + 1];
    const std::size_t loc = *s.node_index(end.ee);
    const bool grasp = end.action == "GRASP";
    std::size_t obj = 0;
    if (grasp) {
      for (const auto& [o, at] : end.objects)
        if (at == end.ee) obj = *s.object_index(o);
    } else {
      obj = *s.object_index(*end.holding);
    }
    const auto act = grasp ? motion::Action::grasp : motion::Action::place;
    const auto& pre = geo.pre_images(act, loc, obj);
    REQUIRE(contains(pre, m.path.back()));
    const auto idx = static_cast<std::size_t>(std::find(pre.begin(), pre.end(), m.path.back()) - pre.begin());
    start = geo.post_images(act, loc, obj)[idx];
    i = j;
    (void)expected_first;
  }
  CHECK(k == p.motions.size());

  // The word: the initial letter, then one per change of the labelling.
  auto parsed = ltl::parse(formula);
  REQUIRE(parsed);
  auto t = automaton::translate(*parsed.formula);
  REQUIRE(t);
  const auto& aps = t.dfa->aps();
  const auto masks = s.letter_masks(aps);
  testing::Word word;
  for (const auto& st : p.steps) {
    std::uint64_t l = 0;
    for (const auto& [o, at] : st.objects) {
      const auto n = s.node_index(at);
      if (n && *n < s.num_locations()) l |= masks[*s.object_index(o) * s.num_locations() + *n];
    }
    std::set<std::string> letter;
    for (std::size_t b = 0; b < aps.size(); ++b)
      if (l >> b & 1u) letter.insert(aps[b]);
    if (word.empty() || word.back() != letter) word.push_back(letter);
  }
  CHECK(testing::good_prefix(*parsed.formula, word));
  CHECK(t.dfa->accepting(p.steps.back().dfa_state));
}

// (from location or -1, to location, holding or -1) of every motion
std::vector<std::tuple<int, int, int>> motion_labels(const scene::Scenario& s, const planner::PlanFile& p) {
  std::vector<std::tuple<int, int, int>> out;
  for (const auto& m : p.motions) {
    const int from = m.first_step == 0 ? -1 : int(*s.node_index(p.steps[m.first_step - 1].ee));
    const int to = int(*s.node_index(p.steps[m.last_step + 1].ee));
    const int held = m.holding ? int(*s.object_index(*m.holding)) : -1;
    out.emplace_back(from, to, held);
  }
  return out;
}

}  // namespace

TEST_CASE("split_segments: maximal MOVE/HOLD runs before a GRASP or PLACE", "[planner]") {
  using abstraction::Action;
  auto st = [](Action a) { abstraction::Step s; s.action = a; return s; };
  std::vector<abstraction::Step> steps{st(Action::Move),  st(Action::Move), st(Action::Grasp), st(Action::Hold),
                                       st(Action::Place), st(Action::Move), st(Action::Grasp), st(Action::Hold),
                                       st(Action::Hold),  st(Action::Place), st(Action::Move)};
  const auto segs = planner::split_segments(steps);
  REQUIRE(segs.size() == 4);
  CHECK(segs[0] == planner::Segment{0, 1, 2});
  CHECK(segs[1] == planner::Segment{3, 3, 4});
  CHECK(segs[2] == planner::Segment{5, 5, 6});
  CHECK(segs[3] == planner::Segment{7, 8, 9});   // the trailing MOVE (10) needs no motion
  CHECK(planner::split_segments(std::vector<abstraction::Step>{st(Action::Move)}).empty());
}

TEST_CASE("synergistic: scripted segments, all solved on the first guide", "[planner]") {
  const auto s = synergistic_load("baxter.yaml");
  FakeGeometry geo(s.num_locations(), s.num_objects());
  motion::ScriptedBackend backend = motion::ScriptedBackend::forbidding({});
  for (const char* abs : {"manipulation", "naive"}) {
    planner::SynergisticOptions opt;
    opt.abstraction = abs;
    const std::string f = *s.task("phi4");
    auto r = planner::plan(s, f, geo, backend, opt);
    INFO(abs);
    check_plan(s, r.plan, geo, f);
    CHECK(r.plan.stats.iterations == 1);
    CHECK(r.segments_failed == 0);
    CHECK(r.plan.joints == geo.joint_names());
    CHECK(r.plan.abstraction == abs);
    CHECK(r.plan.cost == 15.0);
  }
}

TEST_CASE("synergistic: a segment that always fails is routed around", "[planner]") {
  const auto s = synergistic_load("baxter.yaml");
  FakeGeometry geo(s.num_locations(), s.num_objects());
  const std::size_t L2 = *s.node_index("L2"), L4 = *s.node_index("L4"), can = *s.object_index("can");
  const motion::SegmentLabel bad{L2, L4, can};   // carry the can from L2 straight to the trash spot L4
  auto backend = motion::ScriptedBackend::forbidding({bad});
  planner::SynergisticOptions opt;
  opt.time_limit_s = 10;
  const std::string f = *s.task("trash_can");
  auto r = planner::plan(s, f, geo, backend, opt);
  check_plan(s, r.plan, geo, f);
  CHECK(r.plan.stats.iterations >= 2);
  CHECK(r.segments_failed >= 1);
  CHECK(*r.plan.cost > 3.0);   // the direct guide costs 3
  for (const auto& [from, to, held] : motion_labels(s, r.plan))
    CHECK_FALSE((from == int(L2) && to == int(L4) && held == int(can)));
  // A solved segment is never asked again.
  std::set<std::tuple<Configuration, Configuration, std::vector<int>>> solved;
  for (const auto& q : backend.log()) {
    if (q.segment == bad) {
      CHECK(q.resume_key.has_value());
      continue;
    }
    CHECK(solved.emplace(q.start, q.goals.front(), q.state.placement).second);
  }
}

TEST_CASE("synergistic: solved segments are recalled, a failed one resumed", "[planner]") {
  const auto s = synergistic_load("baxter.yaml");
  FakeGeometry geo(s.num_locations(), s.num_objects());
  const std::size_t L2 = *s.node_index("L2"), L4 = *s.node_index("L4"), can = *s.object_index("can");
  const motion::SegmentLabel carry{L2, L4, can};
  // carrying the can fails on the first try (a small time spent: the same guide stays the cheapest)
  motion::ScriptedBackend backend([&](const motion::MotionQuery& q, std::size_t attempt) {
    return motion::ScriptedOutcome{!(q.segment == carry && attempt == 0), 0.01};
  });
  const std::string f = *s.task("trash_can");
  auto r = planner::plan(s, f, geo, backend);
  check_plan(s, r.plan, geo, f);
  CHECK(r.plan.stats.iterations == 2);
  CHECK(r.segments_failed == 1);
  CHECK(r.segments_recalled == 1);   // start -> grasp the can at L2, in the second iteration
  CHECK(r.plan.cost == 3.0);
  REQUIRE(backend.log().size() == 3);
  CHECK(backend.log()[0].segment == motion::SegmentLabel{std::nullopt, L2, std::nullopt});
  CHECK(backend.log()[1].segment == carry);
  CHECK(backend.log()[2].segment == carry);
  CHECK(backend.log()[1].resume_key == backend.log()[2].resume_key);
  CHECK(r.plan.stats.motion_time_s == Approx(0.03));
}

TEST_CASE("synergistic: impossible motion everywhere times out within the limit", "[planner]") {
  const auto s = synergistic_load("baxter.yaml");
  FakeGeometry geo(s.num_locations(), s.num_objects());
  motion::ScriptedBackend backend([](const motion::MotionQuery&, std::size_t) { return motion::ScriptedOutcome{false, 0.05}; });
  planner::SynergisticOptions opt;
  opt.time_limit_s = 0.3;
  opt.query_time_s = 0.05;
  auto r = planner::plan(s, *s.task("trash_can"), geo, backend, opt);
  CHECK(r.plan.status == "timeout");
  CHECK(r.plan.stats.stopped_at == std::optional<std::string>("the time limit (0.3 s)"));
  CHECK(r.time_s < 1.0);
  CHECK(r.plan.stats.iterations >= 2);
  CHECK(r.plan.motions.empty());
  CHECK(r.plan.steps.empty());
  CHECK_FALSE(r.plan.cost.has_value());
  CHECK(r.segments_solved == 0);
}

TEST_CASE("synergistic: a task infeasible in the abstraction is infeasible at once", "[planner]") {
  const auto s = synergistic_load("baxter.yaml");
  FakeGeometry geo(s.num_locations(), s.num_objects());
  auto backend = motion::ScriptedBackend::forbidding({});
  // area A has a single spot: two objects cannot both be there
  auto r = planner::plan(s, "F(can@cus1 & snack@cus1)", geo, backend);
  CHECK(r.plan.status == "infeasible");
  CHECK(r.plan.stats.iterations == 1);
  CHECK(backend.log().empty());
  CHECK_THROWS_AS(planner::plan(s, "F(nothing@nowhere)", geo, backend), std::invalid_argument);
  planner::SynergisticOptions bad;
  bad.abstraction = "other";
  CHECK_THROWS_AS(planner::plan(s, "F(can@cus1)", geo, backend, bad), std::invalid_argument);
}

TEST_CASE("synergistic: a pair without pre-images is left out of the product from the first guide on", "[planner]") {
  // The can would go straight to the free trash spot L4; without images
  // for (L4, can) the first guide already clears L5 or L6 for it instead:
  // one iteration, no failed segment, on every strategy and both
  // abstractions, with and without the symmetry reduction.
  const auto s = synergistic_load("baxter.yaml");
  const std::size_t L4 = *s.node_index("L4"), can = *s.object_index("can");
  FakeGeometry geo(s.num_locations(), s.num_objects());
  geo.drop(L4, can);
  CHECK(planner::unreachable_pairs(geo, s.num_locations(), s.num_objects()) ==
        std::vector<std::pair<std::size_t, std::size_t>>{{L4, can}});
  const std::string f = *s.task("trash_can");
  std::optional<double> optimum;
  for (const char* abs : {"manipulation", "naive"})
    for (auto st : {product::Strategy::Dijkstra, product::Strategy::AStar, product::Strategy::WeightedAStar,
                    product::Strategy::Greedy, product::Strategy::Anytime, product::Strategy::BglDijkstra,
                    product::Strategy::BglAStar})
      for (bool symmetry : {true, false}) {
        auto backend = motion::ScriptedBackend::forbidding({});
        planner::SynergisticOptions opt;
        opt.abstraction = abs;
        opt.search = st;
        opt.symmetry = symmetry;
        auto r = planner::plan(s, f, geo, backend, opt);
        INFO(abs << " / " << product::to_string(st) << (symmetry ? "" : " / no symmetry"));
        check_plan(s, r.plan, geo, f);   // every motion ends at an image: none at (L4, can)
        CHECK(r.plan.stats.iterations == 1);
        CHECK(r.segments_failed == 0);
        CHECK(r.plan.stats.unreachable == std::vector<std::pair<std::string, std::string>>{{"L4", "can"}});
        for (const auto& step : r.plan.steps) {
          if (step.ee != "L4") continue;
          if (step.action == "PLACE") CHECK(step.holding.value_or("") != "can");
          if (step.action == "GRASP")
            for (const auto& [o, at] : step.objects) CHECK((o != "can" || at != "L4"));
        }
        for (const auto& q : backend.log())
          CHECK_FALSE((q.segment.to == L4 && q.segment.holding == can));
        REQUIRE(r.plan.cost);
        CHECK(*r.plan.cost > 3.0);   // the direct guide (to L4) costs 3
        if (st == product::Strategy::Dijkstra && std::string(abs) == "manipulation") optimum = r.plan.cost;
        if (st != product::Strategy::WeightedAStar && st != product::Strategy::Greedy) {
          REQUIRE(optimum);
          CHECK(*r.plan.cost == *optimum);
        }
      }
}

TEST_CASE("synergistic: a task that needs a pair without pre-images is infeasible at once", "[planner]") {
  const auto s = synergistic_load("baxter.yaml");
  const std::size_t L2 = *s.node_index("L2"), L4 = *s.node_index("L4"), can = *s.object_index("can");
  FakeGeometry geo(s.num_locations(), s.num_objects());
  geo.drop(L4, can);
  for (const char* abs : {"manipulation", "naive"}) {
    INFO(abs);
    planner::SynergisticOptions opt;
    opt.abstraction = abs;
    auto backend = motion::ScriptedBackend::forbidding({});
    auto r = planner::plan(s, "F(can@L4)", geo, backend, opt);
    CHECK(r.plan.status == "infeasible");
    CHECK(r.plan.stats.iterations == 1);
    CHECK(backend.log().empty());
    CHECK(r.plan.stats.unreachable.size() == 1);
    // The can cannot be grasped where it starts: it cannot be moved at all.
    FakeGeometry stuck(s.num_locations(), s.num_objects());
    stuck.drop(L2, can);
    auto b2 = motion::ScriptedBackend::forbidding({});
    auto r2 = planner::plan(s, *s.task("trash_can"), stuck, b2, opt);
    CHECK(r2.plan.status == "infeasible");
    CHECK(b2.log().empty());
  }
}

TEST_CASE("synergistic: Baxter with OMPL RRTConnect solves trash_can and phi4", "[planner][ompl]") {
  const auto s = synergistic_load("baxter.yaml");
  auto world = motion::load_world(scenario_path("baxter.yaml"));
  planner::WorldGeometry geo(world);
  for (const char* task : {"trash_can", "phi4"}) {
    motion::OmplBackend backend(world, motion::OmplOptions{});
    planner::SynergisticOptions opt;
    opt.time_limit_s = 20;
    const std::string f = *s.task(task);
    auto r = planner::plan(s, f, geo, backend, opt);
    INFO(task);
    check_plan(s, r.plan, geo, f);
    CHECK(r.plan.joints.size() == world->robot.dof());
    for (const auto& m : r.plan.motions)
      for (const auto& q : m.path) CHECK(q.size() == world->robot.dof());
    CHECK(r.plan.motions.front().path.front() == world->home);
  }
}

TEST_CASE("synergistic: a stopped run names its budget in stats.stopped_at", "[planner]") {
  const auto s = synergistic_load("baxter.yaml");
  FakeGeometry geo(s.num_locations(), s.num_objects());
  motion::ScriptedBackend backend([](const motion::MotionQuery&, std::size_t) { return motion::ScriptedOutcome{false, 0.01}; });
  planner::SynergisticOptions opt;
  opt.query_time_s = 0.01;
  SECTION("an interrupt") {
    std::atomic<bool> cancel{true};
    opt.cancel = &cancel;
    const auto r = planner::plan(s, *s.task("trash_can"), geo, backend, opt);
    CHECK(r.plan.status == "stopped");
    CHECK(r.plan.stats.stopped_at == std::optional<std::string>("an interrupt"));
  }
  SECTION("the iteration limit") {
    opt.max_iterations = 2;
    const auto r = planner::plan(s, *s.task("trash_can"), geo, backend, opt);
    CHECK(r.plan.status == "stopped");
    CHECK(r.plan.stats.iterations == 2);
    CHECK(r.plan.stats.stopped_at == std::optional<std::string>("the iteration limit (2)"));
  }
}
