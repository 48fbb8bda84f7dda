// Continuous joints (docs/motion.md "Robot model"): unbounded, compared and
// interpolated the short way round (Joint::difference, RobotModel::
// interpolate), never clamped by IK, planned by OMPL as SO2 components so
// that a path may cross the ±pi seam; a vendor home of 4.8 rad loads as
// 4.8 - 2 pi. The turntable arm (tests/motion/data/turntable.*) has a post
// at angle 0 that its stretched-out arm cannot pass.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "ltlmp/motion/collision.hpp"
#include "ltlmp/motion/errors.hpp"
#include "ltlmp/motion/ik.hpp"
#include "ltlmp/motion/ompl_backend.hpp"
#include "ltlmp/motion/world.hpp"
#include "support.hpp"

using namespace ltlmp::motion;
constexpr double pi = std::numbers::pi;

namespace {

std::shared_ptr<const World> turntable() {
  static auto w = load_world(test::source("tests/motion/data/turntable.yaml"));
  return w;
}

// How far the turntable turns along a path (the short way between waypoints).
double turned(const RobotModel& robot, const std::vector<Configuration>& path) {
  double t = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) t += std::abs(robot.joints()[0].difference(path[i - 1][0], path[i][0]));
  return t;
}

// Every configuration along the path, edges cut at 0.005 rad the short way,
// is free in that world state (exact shapes).
bool free_along(const World& w, const WorldState& state, const std::vector<Configuration>& path) {
  CollisionScene scene(w, 0.0);
  scene.set_state(state);
  Configuration q(w.robot.dof());
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const auto n = static_cast<std::size_t>(std::ceil(w.robot.max_difference(path[i], path[i + 1]) / 0.005)) + 1;
    for (std::size_t k = 0; k <= n; ++k) {
      w.robot.interpolate(path[i], path[i + 1], static_cast<double>(k) / static_cast<double>(n), q);
      if (scene.in_collision(q)) return false;
    }
  }
  return true;
}

}  // namespace

TEST_CASE("continuous joints: angles wrap, differences and interpolation go the short way", "[motion][continuous]") {
  CHECK(wrap_angle(0.0) == 0.0);
  CHECK(wrap_angle(4.8) == Approx(4.8 - 2 * pi));
  CHECK(wrap_angle(-7.0) == Approx(-7.0 + 2 * pi));
  CHECK(wrap_angle(pi) == Approx(-pi));
  CHECK(wrap_angle(-pi) == Approx(-pi));
  for (double a = -20.0; a < 20.0; a += 0.37) {
    const double w = wrap_angle(a);
    CHECK(w >= -pi);
    CHECK(w < pi);
    CHECK(std::remainder(w - a, 2 * pi) == Approx(0.0).margin(1e-9));
  }
  Joint c;
  c.type = Joint::Type::continuous;
  c.lower = -pi;
  c.upper = pi;
  Joint r;
  r.lower = -2.9;
  r.upper = 2.9;
  CHECK(c.wraps());
  CHECK_FALSE(r.wraps());
  CHECK(c.difference(3.1, -3.1) == Approx(2 * pi - 6.2));  // 0.083 rad across the seam
  CHECK(r.difference(3.1, -3.1) == Approx(-6.2));
  CHECK(c.difference(0.0, 4.8) == Approx(4.8 - 2 * pi));
  CHECK(std::abs(c.difference(0.0, pi)) == Approx(pi));
  CHECK(c.interpolate(3.1, -3.1, 0.5) == Approx(-pi).margin(1e-12));
  CHECK(c.interpolate(3.1, -3.1, 0.0) == 3.1);
  CHECK(c.interpolate(3.1, -3.1, 1.0) == -3.1);
  CHECK(r.interpolate(3.1, -3.1, 0.5) == Approx(0.0).margin(1e-12));
  CHECK(c.within_limits(4.8));
  CHECK(c.within_limits(-100.0));
  CHECK_FALSE(c.within_limits(std::nan("")));
  CHECK_FALSE(r.within_limits(3.2));
  CHECK(r.within_limits(2.9 + 1e-10));
  CHECK(c.clamp(4.8) == Approx(4.8 - 2 * pi));  // wrapped, not clamped
  CHECK(r.clamp(3.2) == 2.9);
}

TEST_CASE("continuous joints: the turntable's SRDF home of 4.8 rad loads as 4.8 - 2 pi", "[motion][continuous]") {
  const auto w = turntable();
  REQUIRE(w->robot.dof() == 4);
  CHECK(w->robot.joints()[0].name == "turn");
  CHECK(w->robot.joints()[0].wraps());
  CHECK_FALSE(w->robot.joints()[1].wraps());
  REQUIRE(w->home.size() == 4);
  CHECK(w->home[0] == Approx(4.8 - 2 * pi));
  CHECK(w->warnings.empty());
  CHECK(w->unreachable.empty());
  // Every image's turn is an angle in [-pi, pi).
  for (const auto& per_object : w->images)
    for (const auto& im : per_object) {
      CHECK_FALSE(im.grasp_pre.empty());
      for (const auto& q : im.grasp_pre) {
        CHECK(q[0] >= -pi);
        CHECK(q[0] < pi);
      }
    }
  // The robot's own helpers agree with the joints'.
  const Configuration a{3.1, 0.1, 0.0, 0.0}, b{-3.1, -0.1, 0.0, 0.0};
  Configuration d(4), m(4);
  w->robot.difference(a, b, d);
  CHECK(d[0] == Approx(2 * pi - 6.2));
  CHECK(d[1] == Approx(-0.2));
  CHECK(w->robot.max_difference(a, b) == Approx(0.2));
  CHECK(w->robot.distance(a, b) == Approx(std::hypot(2 * pi - 6.2, 0.2)));
  w->robot.interpolate(a, b, 0.5, m);
  CHECK(std::abs(m[0]) == Approx(pi));
  CHECK(m[1] == Approx(0.0).margin(1e-12));
  CHECK(w->robot.within_limits(Configuration{9.0, 0.0, 0.0, 0.0}));
  CHECK_FALSE(w->robot.within_limits(Configuration{0.0, 0.0, 2.7, 0.0}));
  // A state putting j2 beyond its limits is refused, naming it.
  const std::string dir = test::source("tests/motion/data").string();
  const auto bad = test::write_temp(
      "turntable_out_of_reach.yaml",
      "name: t\nlocations:\n  - {name: A}\nobjects:\n  - {name: box, at: A}\ngeometry:\n  robot:\n    urdf: " + dir +
          "/turntable.urdf\n    srdf: " + dir + "/turntable.srdf\n    group: arm\n    state: out_of_reach\n"
          "  locations:\n    A: {xyz: [0.0, 0.75, -0.025]}\n  objects:\n    box: {box: [0.04, 0.04, 0.04]}\n");
  LoadOptions lo;
  lo.compute_images = false;
  try {
    (void)load_world(bad, lo);
    FAIL("loaded a state outside the limits");
  } catch (const GeometryError& e) {
    CHECK_THAT(e.what(), Catch::Contains("geometry.robot.state: group_state 'out_of_reach' puts joint 'j2' at 2.7, "
                                         "outside its limits [-2.6, 2.6]"));
  }
}

TEST_CASE("continuous joints: IK wraps the turn instead of clamping it at pi", "[motion][continuous][ik]") {
  const auto w = turntable();
  const RobotModel& robot = w->robot;
  // A pose at turn 3.1 (just short of pi), from a seed at -3.1: the short
  // way is 0.08 rad across the seam.
  const Configuration want{3.1, 0.3, -0.6, 0.3};
  const Eigen::Isometry3d target = robot.tool_pose(want);
  IkOptions o;
  o.restarts = 0;
  const auto q = ik_descend(robot, target, Configuration{-3.1, 0.3, -0.6, 0.3}, o);
  REQUIRE(q);
  CHECK(std::abs(robot.joints()[0].difference((*q)[0], 3.1)) < 1e-3);
  CHECK((*q)[0] >= -pi);
  CHECK((*q)[0] < pi);
  CHECK((robot.tool_pose(*q).translation() - target.translation()).norm() < 1e-3);
  // Kept solutions are told apart the short way: 2 pi apart is one solution.
  o.max_solutions = 4;
  o.restarts = 30;
  const auto all = solve_ik(robot, target, o, want);
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = i + 1; j < all.size(); ++j) CHECK(robot.max_difference(all[i], all[j]) > o.min_separation);
}

TEST_CASE("continuous joints: OMPL plans across the seam, the short way round the post", "[motion][continuous][ompl]") {
  const auto w = turntable();
  MotionQuery q;
  q.start = {-3.0, 0.0, 0.0, 0.0};
  q.goals = {{3.0, 0.0, 0.0, 0.0}};
  q.state = w->initial;
  q.state.placement.assign(w->objects.size(), WorldState::nowhere);  // nothing resting in the way
  // The long way (6 rad through 0) meets the post: the old bounded joint
  // could only go that way.
  {
    CollisionScene scene(*w);
    scene.set_state(q.state);
    CHECK(scene.in_collision(Configuration{0.0, 0.0, 0.0, 0.0}));
    CHECK_FALSE(scene.in_collision(q.start));
    CHECK_FALSE(scene.in_collision(q.goals[0]));
  }
  for (const std::string planner : {"RRTConnect", "KPIECE1", "PRM"}) {
    for (const auto reuse : {MotionReuse::fresh, MotionReuse::roadmap}) {
      INFO(planner << " " << to_string(reuse));
      OmplOptions oo;
      oo.planner = planner;
      oo.reuse = reuse;
      OmplBackend backend(w, oo);
      const MotionResult r = backend.plan(q, StopCondition::within(5.0));
      INFO(r.message);
      REQUIRE(r);
      REQUIRE(r.path.size() >= 2);
      CHECK(r.path.front() == q.start);
      CHECK(r.path.back() == q.goals[0]);
      CHECK(turned(w->robot, r.path) < 1.0);  // 0.28 rad the short way
      for (const auto& c : r.path) {
        CHECK(c[0] >= -pi);
        CHECK(c[0] <= pi);
      }
      CHECK(free_along(*w, q.state, r.path));
    }
  }
  // Goals given beyond pi are the same angles.
  MotionQuery far = q;
  far.start = {-3.0 + 2 * pi, 0.0, 0.0, 0.0};
  far.goals = {{3.0 - 4 * pi, 0.0, 0.0, 0.0}};
  OmplBackend backend(w);
  const MotionResult r = backend.plan(far, StopCondition::within(5.0));
  REQUIRE(r);
  CHECK(turned(w->robot, r.path) < 1.0);
  CHECK(r.path.front()[0] == Approx(-3.0));
  CHECK(r.path.back()[0] == Approx(3.0));
}
