// Continuous joints in validate (docs/validate.md): the turntable arm of
// tests/motion/data/turntable.yaml, with a post at angle 0. An edge of a
// continuous joint is checked the short way round (3.1 -> -3.1 is 0.08 rad,
// not 6.2 through the post), any angle is within its limits, and an edge
// longer than the step limit is still cut at the resolution and checked:
// a jump through the post is rejected.
#include "validate_support.hpp"

#include <cmath>
#include <numbers>

#include <ltlmp/motion/world.hpp>

using namespace ltlmp;
using namespace ltlmp::planner;
using namespace ltlmp::planner::test;
using abstraction::Manipulation;

namespace {

const std::string turntable = std::string(LTLMP_SOURCE_DIR) + "/tests/motion/data/turntable.yaml";

const scene::Scenario& tt() {
  static const scene::Scenario s = [] {
    auto r = scene::load_scenario_file(turntable);
    INFO(r.error);
    REQUIRE(r);
    return *r.scenario;
  }();
  return s;
}

std::shared_ptr<const motion::World> tt_world() {
  static auto w = motion::load_world(turntable);
  return w;
}

// F(box@B) holds at the start (the box is at B): one MOVE step, and motion 0
// from the home along `path`.
PlanFile plan_along(std::vector<motion::Configuration> path) {
  PlanFile p = task_plan<Manipulation>(tt(), "F(box@B)");
  REQUIRE(p.steps.size() == 1);
  for (const auto& j : tt_world()->robot.joints()) p.joints.push_back(j.name);
  p.motions.push_back({0, 0, std::nullopt, std::move(path)});
  return p;
}

ValidationReport check(const PlanFile& p) { return validate(tt(), p, tt_world().get()); }

}  // namespace

TEST_CASE("validate: a continuous joint's edge goes the short way round, across the seam", "[validate][motion][continuous]") {
  const auto w = tt_world();
  const motion::Configuration home = w->home;  // turn 4.8 - 2 pi
  REQUIRE(home[0] == Approx(4.8 - 2 * std::numbers::pi));
  // Raised (j1 = -0.5) above the box at B, turned from the home the short
  // way to 3.1 (through -pi, away from the post), then 0.08 rad across the
  // seam to -3.1.
  const motion::Configuration raised{home[0], -0.5, 0.0, 0.0}, before{3.1, -0.5, 0.0, 0.0}, after{-3.1, -0.5, 0.0, 0.0};
  auto r = check(plan_along({home, raised, before, after}));
  INFO(joined(r));
  CHECK(r.valid());
  CHECK(r.motions_checked);
  // The same angle written beyond pi is the same configuration.
  r = check(plan_along({home, raised, before, {-3.1 + 2 * std::numbers::pi, -0.5, 0.0, 0.0}}));
  INFO(joined(r));
  CHECK(r.valid());
  // Through JSON, as the CLI reads it.
  auto back = parse_plan(to_json(plan_along({home, raised, before, after})));
  REQUIRE(back);
  CHECK(check(*back.plan).valid());
}

TEST_CASE("validate: a jump past the step limit is cut and checked, not taken on trust", "[validate][motion][continuous]") {
  const auto w = tt_world();
  const motion::Configuration home = w->home;
  const motion::Configuration raised{home[0], -0.5, 0.0, 0.0};
  // From the home's -1.48 rad to 1.0 rad: both ends are free, the short way
  // (2.48 rad through 0) passes the post.
  auto r = check(plan_along({home, raised, {1.0, -0.5, 0.0, 0.0}}));
  INFO(joined(r));
  CHECK_FALSE(r.valid());
  CHECK(mentions(r, "motion 0: edge 1 -> 2 in collision"));
  CHECK(mentions(r, "obstacle:post"));
  // The long way written as waypoints (through pi) is free.
  r = check(plan_along({home, raised, {-3.0, -0.5, 0.0, 0.0}, {3.0, -0.5, 0.0, 0.0}, {1.0, -0.5, 0.0, 0.0}}));
  INFO(joined(r));
  CHECK(r.valid());
  // A bounded joint keeps its limits.
  r = check(plan_along({home, {home[0], 0.0, 2.7, 0.0}}));
  CHECK(mentions(r, "waypoint 1: joint j2 = 2.7 outside its limits [-2.6, 2.6]"));
  // A continuous one has none.
  r = check(plan_along({home, raised, {home[0] - 2 * std::numbers::pi, -0.5, 0.0, 0.0}}));
  INFO(joined(r));
  CHECK(r.valid());
}
