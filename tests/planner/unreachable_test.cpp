// A (location, object) pair without a collision-free pre-image, end to end
// on real geometry (tests/motion/data/planar_shelf.yaml: the bottle cannot be
// lifted from under the shelf at A): the planner works around it from the
// first guide, a task that needs it is infeasible, and a plan that handles
// the bottle at A does not validate.
#include "validate_support.hpp"

#include <ltlmp/motion/ompl_backend.hpp>
#include <ltlmp/planner/synergistic.hpp>

using namespace ltlmp;
using namespace ltlmp::planner;
using namespace ltlmp::planner::test;

namespace {

const std::string kShelfScene = std::string(LTLMP_SOURCE_DIR) + "/tests/motion/data/planar_shelf.yaml";

const scene::Scenario& shelf_scene() {
  static const scene::Scenario s = [] {
    auto r = scene::load_scenario_file(kShelfScene);
    INFO(r.error);
    REQUIRE(r);
    return *r.scenario;
  }();
  return s;
}
std::shared_ptr<const motion::World> shelf_world() {
  static auto w = motion::load_world(kShelfScene);
  return w;
}

SynergisticResult plan_task(const std::string& task) {
  const auto& s = shelf_scene();
  WorldGeometry geo(shelf_world());
  // The CLI's fine motion checks (docs/planner.md): OmplOptions' default
  // 0.005 lets a path graze the shelf between two checked states, which
  // validate's 0.01 rad edge check catches.
  motion::OmplOptions oo;
  oo.resolution = 0.0005;
  motion::OmplBackend backend(shelf_world(), oo);
  SynergisticOptions opt;
  opt.time_limit_s = 30;
  return plan(s, *s.task(task), geo, backend, opt);
}

// Whether a step grasps or places `object` at `location`.
bool handles(const PlanStep& st, const std::string& object, const std::string& location) {
  if (st.ee != location) return false;
  if (st.action == "PLACE") return st.holding == object;
  if (st.action == "GRASP")
    for (const auto& [o, at] : st.objects)
      if (o == object && at == location) return true;
  return false;
}

}  // namespace

TEST_CASE("unreachable pair: the natural guide uses it, the planner goes around it", "[planner][ompl]") {
  const auto& s = shelf_scene();
  // At task level the bottle goes to A, the nearer dest spot (cost 2) ...
  const PlanFile natural = task_plan<abstraction::Manipulation>(s, *s.task("bottle_dest"));
  CHECK(natural.cost == 2.0);
  CHECK(std::any_of(natural.steps.begin(), natural.steps.end(),
                    [](const PlanStep& st) { return handles(st, "bottle", "A"); }));
  // ... which has no pre-image, so the planner takes it to C (cost 3) from
  // its first guide on, and the plan validates with its motions.
  const auto r = plan_task("bottle_dest");
  REQUIRE(r.plan.status == "solved");
  CHECK(r.plan.cost == 3.0);
  CHECK(r.plan.stats.iterations == 1);
  CHECK(r.segments_failed == 0);
  CHECK(r.plan.stats.unreachable == std::vector<std::pair<std::string, std::string>>{{"A", "bottle"}});
  for (const auto& st : r.plan.steps) CHECK_FALSE(handles(st, "bottle", "A"));
  const auto report = validate(s, r.plan, shelf_world().get());
  INFO(joined(report));
  CHECK(report.motions_checked);
  CHECK(report.valid());
  // The box can be handled at A: the pair is the bottle's only.
  const auto box = plan_task("box_A");
  CHECK(box.plan.status == "solved");
  CHECK(validate(s, box.plan, shelf_world().get()).valid());
}

TEST_CASE("unreachable pair: a task that needs it is infeasible without a motion query", "[planner]") {
  const auto r = plan_task("bottle_A");
  CHECK(r.plan.status == "infeasible");
  CHECK(r.plan.stats.iterations == 1);
  CHECK(r.queries == 0);
  CHECK(r.plan.stats.unreachable.size() == 1);
}

TEST_CASE("unreachable pair: validate rejects a plan that places the bottle at A", "[planner][ompl]") {
  // The natural guide with real motions where there are images: home to a
  // grasp pre-image of the bottle at B, and from its post-image a path that
  // cannot end at a place pre-image at A, since there is none.
  const auto& s = shelf_scene();
  const auto w = shelf_world();
  PlanFile p = task_plan<abstraction::Manipulation>(s, *s.task("bottle_dest"));
  REQUIRE(p.steps.size() == 7);   // MOVE I, MOVE B, GRASP B, HOLD B, HOLD A, PLACE A, MOVE A
  REQUIRE(handles(p.steps[5], "bottle", "A"));
  for (const auto& j : w->robot.joints()) p.joints.push_back(j.name);
  const std::size_t B = *w->location_index("B"), bottle = *w->object_index("bottle");
  motion::OmplBackend backend(w);
  motion::MotionQuery move;
  move.start = w->home;
  move.goals = w->pre_images(motion::Action::grasp, B, bottle);
  move.state = w->initial;
  const auto m = backend.plan(move, motion::StopCondition::within(10.0));
  REQUIRE(m);
  p.motions.push_back({0, 1, std::nullopt, m.path});
  const auto post = w->post_images(motion::Action::grasp, B, bottle)[m.goal_index];
  p.motions.push_back({3, 4, std::string("bottle"), {post, post}});
  const auto report = validate(s, p, w.get());
  CHECK_FALSE(report.valid());
  INFO(joined(report));
  CHECK(mentions(report, "motion 1: ends at step 5's PLACE of bottle at A, which has no collision-free pre-image"));
}
