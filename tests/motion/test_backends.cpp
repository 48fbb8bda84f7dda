#include <catch2/catch.hpp>
#include <cmath>

#include "ltlmp/motion/collision.hpp"
#include "ltlmp/motion/ompl_backend.hpp"
#include "ltlmp/motion/scripted_backend.hpp"
#include "support.hpp"

using namespace ltlmp::motion;

namespace {

// Every path segment is collision-free, checked densely (1 cm / 0.01 rad).
void check_path(const World& w, const MotionQuery& q, const MotionResult& r) {
  REQUIRE(r.path.size() >= 2);
  CHECK(r.path.front() == q.start);
  REQUIRE(r.goal_index < q.goals.size());
  CHECK(r.path.back() == q.goals[r.goal_index]);
  // Exact shapes: the planner's padding guarantees clearance at its own
  // motion-check samples; between them only collision freedom is promised.
  CollisionScene scene(w, 0.0);
  scene.set_state(q.state);
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i) {
    const auto& a = r.path[i];
    const auto& b = r.path[i + 1];
    double d = 0;
    for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
    const int steps = 1 + static_cast<int>(d / 0.01);
    Configuration c(a.size());
    for (int s = 0; s <= steps; ++s) {
      const double t = static_cast<double>(s) / steps;
      for (std::size_t k = 0; k < a.size(); ++k) c[k] = a[k] + t * (b[k] - a[k]);
      REQUIRE(scene.valid(c));
    }
  }
}

MotionQuery to_grasp(const World& w, const std::string& location, const std::string& object) {
  MotionQuery q;
  q.start = w.home;
  q.state = w.initial;
  const auto l = *w.location_index(location), o = *w.object_index(object);
  q.goals = w.pre_images(Action::grasp, l, o);
  q.segment.to = l;
  return q;
}

OmplOptions with_planner(const std::string& name, std::uint32_t seed = 42) {
  OmplOptions o;
  o.planner = name;
  o.seed = seed;
  return o;
}

StopCondition cancel_now() {
  StopCondition s = StopCondition::within(10.0);
  s.cancel = [] { return true; };
  return s;
}

}  // namespace

TEST_CASE("Baxter feasible segments are solved by RRTConnect", "[motion][ompl]") {
  const auto w = ltlmp::motion::test::baxter();
  OmplBackend backend(w, with_planner("RRTConnect"));
  // MOVE from the start to the can at L3, then HOLD it over to L2.
  auto q = to_grasp(*w, "L3", "can");
  const auto r = backend.plan(q, StopCondition::within(5.0));
  INFO(r.message);
  REQUIRE(r);
  check_path(*w, q, r);
  CHECK(r.time_s < 5.5);

  const std::size_t can = *w->object_index("can"), l3 = *w->location_index("L3"), l2 = *w->location_index("L2");
  const MotionQuery hold = ltlmp::motion::test::carry(*w, l3, l2, can, r.goal_index);
  const auto h = backend.plan(hold, StopCondition::within(5.0));
  INFO(h.message);
  REQUIRE(h);
  check_path(*w, hold, h);
}

TEST_CASE("PR2 feasible segment along the bar is solved", "[motion][ompl]") {
  const auto w = ltlmp::motion::test::pr2();
  OmplBackend backend(w, with_planner("RRTConnect"));
  auto q = to_grasp(*w, "P1", "drink1");  // the base must slide ~2 m
  const auto r = backend.plan(q, StopCondition::within(10.0));
  INFO(r.message);
  REQUIRE(r);
  check_path(*w, q, r);
}

TEST_CASE("A goal enclosed by obstacles fails within its time limit and resumes", "[motion][ompl]") {
  const auto w = ltlmp::motion::test::planar();
  OmplBackend backend(w, with_planner("RRTConnect"));
  MotionQuery q;
  q.start = w->home;              // j1 = -90°: outside the pocket
  q.goals = {{0.0, 0.0, 0.0}};   // inside the pocket between the posts
  q.state = w->initial;
  q.resume_key = 7;
  const double limit = 0.3;
  const auto r = backend.plan(q, StopCondition::within(limit));
  CHECK(r.status == MotionStatus::timeout);
  CHECK(!r);
  CHECK(r.time_s >= limit * 0.9);
  CHECK(r.time_s < limit + 0.2);
  CHECK(!r.resumed);
  CHECK(backend.kept() == 1);
  // The same key continues the same exploration.
  const auto again = backend.plan(q, StopCondition::within(limit));
  CHECK(again.status == MotionStatus::timeout);
  CHECK(again.resumed);
  CHECK(again.total_time_s >= r.time_s + again.time_s - 1e-3);
  backend.forget(7);
  CHECK(backend.kept() == 0);
  // Cancelled at once by the stop condition.
  q.resume_key.reset();
  const auto cancelled = backend.plan(q, cancel_now());
  CHECK(cancelled.status == MotionStatus::timeout);
  CHECK(cancelled.time_s < 1.0);
}

TEST_CASE("Planners by name and bad queries are reported not crashed on", "[motion][ompl]") {
  const auto w = ltlmp::motion::test::planar();
  MotionQuery q;
  q.start = w->home;
  q.goals = {{-2.2, 0.5, 0.5}, {-1.0, -0.5, 0.3}};
  q.state = w->initial;
  for (const char* name : {"KPIECE1", "BiTRRT", "PRM", "RRTConnect", "LBKPIECE1", "RRT"}) {
    OmplBackend b(w, with_planner(name));
    CHECK(b.name() == std::string("ompl:") + name);
    const auto r = b.plan(q, StopCondition::within(2.0));
    INFO(name << ": " << r.message);
    CHECK(r);
    if (r) check_path(*w, q, r);
  }
  CHECK(OmplBackend::planner_names().size() >= 10);
  try {
    OmplBackend bad(w, with_planner("NoSuchPlanner"));
    FAIL("accepted an unknown planner");
  } catch (const std::invalid_argument& e) {
    CHECK_THAT(e.what(), Catch::Contains("NoSuchPlanner") && Catch::Contains("RRTConnect"));
  }
  OmplBackend b(w);
  ltlmp::motion::test::check_bad_queries(b, q);
  auto bad = q;
  bad.goals.clear();
  CHECK(b.plan(bad, StopCondition::within(1.0)).status == MotionStatus::invalid_query);
  bad = q;
  bad.goals = {{std::nan(""), 0.0, 0.0}};
  CHECK(b.plan(bad, StopCondition::within(1.0)).status == MotionStatus::invalid_query);
  CHECK(b.plan(q, StopCondition::within(-1.0)).status == MotionStatus::invalid_query);
  CollisionScene scene(*w);
  CHECK_THROWS_AS(scene.in_collision(Configuration{0.0}), std::invalid_argument);
  bad = q;
  bad.state.placement = {3};
  CHECK(b.plan(bad, StopCondition::within(1.0)).status == MotionStatus::invalid_query);
}

TEST_CASE("Same seed and key give the same path", "[motion][ompl]") {
  const auto w = ltlmp::motion::test::baxter();
  auto q = to_grasp(*w, "L5", "tipjar");
  q.resume_key = 99;
  OmplBackend a(w, with_planner("RRTConnect", 5));
  OmplBackend b(w, with_planner("RRTConnect", 5));
  const auto ra = a.plan(q, StopCondition::within(5.0));
  const auto rb = b.plan(q, StopCondition::within(5.0));
  REQUIRE(ra);
  REQUIRE(rb);
  CHECK(ra.path == rb.path);
}

TEST_CASE("Scripted backend segments fail or succeed as scripted", "[motion][scripted]") {
  const SegmentLabel blocked{0, 1, std::nullopt};
  auto backend = ScriptedBackend::forbidding({blocked}, 0.002);
  MotionQuery q;
  q.segment = blocked;
  auto r = backend.plan(q, StopCondition::within(0.5));
  CHECK(r.status == MotionStatus::timeout);
  CHECK(r.time_s == Approx(0.5));
  q.segment = {0, 2, 1};
  q.start = {1.0};
  q.goals = {{2.0}};
  r = backend.plan(q, StopCondition::within(0.5));
  CHECK(r);
  CHECK(r.time_s == Approx(0.002));
  CHECK(r.path == std::vector<Configuration>{{1.0}, {2.0}});
  CHECK(backend.log().size() == 2);
  // Succeeds on the third attempt of a segment: attempts are counted per label.
  ScriptedBackend third([](const MotionQuery&, std::size_t attempt) { return ScriptedOutcome{attempt >= 2, 0.1}; });
  MotionQuery s;
  s.segment = {std::nullopt, 3, std::nullopt};
  CHECK(!third.plan(s, StopCondition::within(1.0)));
  CHECK(!third.plan(s, StopCondition::within(1.0)));
  const auto ok = third.plan(s, StopCondition::within(1.0));
  CHECK(ok);
  CHECK(ok.resumed);
  CHECK(third.name() == "scripted");
}
