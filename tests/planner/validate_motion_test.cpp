// Motion-level validation: a small Baxter plan whose segments are planned
// with OmplBackend from the World's pre-/post-images; tampered copies are
// caught (collision with the contact, endpoints, limits, joint counts).
#include "validate_support.hpp"

#include <random>

#include <ltlmp/motion/collision.hpp>
#include <ltlmp/motion/ompl_backend.hpp>

using namespace ltlmp;
using namespace ltlmp::planner;
using namespace ltlmp::planner::test;
using abstraction::Manipulation;

namespace {

std::shared_ptr<const motion::World> baxter_world() {
  static auto w = motion::load_world(data("baxter.yaml"));
  return w;
}

// Guide for F(can@trash): MOVE I, MOVE L2, GRASP L2, HOLD L2, HOLD I, HOLD L4,
// PLACE L4, MOVE L4; motions for steps 0..1 (home -> grasp pre-image of the
// can at L2) and 3..5 (its paired post-image -> a place pre-image at L4).
const PlanFile& motion_plan() {
  static const PlanFile plan = [] {
    const auto& s = scenario("baxter.yaml");
    const auto w = baxter_world();
    PlanFile p = task_plan<Manipulation>(s, "F(can@trash)");
    REQUIRE(p.steps.size() == 8);
    REQUIRE(p.steps[2].action == "GRASP");
    REQUIRE(p.steps[6].action == "PLACE");
    for (const auto& j : w->robot.joints()) p.joints.push_back(j.name);
    const std::size_t can = *w->object_index("can"), l2 = *w->location_index(p.steps[2].ee),
                      l4 = *w->location_index(p.steps[6].ee);
    motion::OmplBackend backend(w);
    motion::MotionQuery move;
    move.start = w->home;
    move.goals = w->pre_images(motion::Action::grasp, l2, can);
    move.state = w->initial;
    move.segment = {std::nullopt, l2, std::nullopt};
    const auto m = backend.plan(move, motion::StopCondition::within(10.0));
    INFO(m.message);
    REQUIRE(m);
    p.motions.push_back({0, 1, std::nullopt, m.path});
    motion::MotionQuery hold;
    hold.start = w->post_images(motion::Action::grasp, l2, can)[m.goal_index];
    hold.goals = w->pre_images(motion::Action::place, l4, can);
    hold.state = w->initial;
    hold.state.placement[can] = motion::WorldState::nowhere;
    hold.state.held = can;
    hold.segment = {l2, l4, can};
    const auto h = backend.plan(hold, motion::StopCondition::within(10.0));
    INFO(h.message);
    REQUIRE(h);
    p.motions.push_back({3, 5, std::string("can"), h.path});
    return p;
  }();
  return plan;
}

ValidationReport check_motion_plan(const PlanFile& p) { return validate(scenario("baxter.yaml"), p, baxter_world().get()); }

// A configuration within limits where the robot touches the table (seeded search).
motion::Configuration into_table() {
  const auto w = baxter_world();
  motion::CollisionScene scene(*w);
  scene.set_state(w->initial);
  std::mt19937_64 rng(7);
  for (int k = 0; k < 200000; ++k) {
    motion::Configuration q;
    for (const auto& j : w->robot.joints()) q.push_back(std::uniform_real_distribution<double>(j.lower, j.upper)(rng));
    const auto c = scene.first_contact(q);
    if (c && c->second == "obstacle:table" && c->first.rfind("robot:", 0) == 0) return q;
  }
  FAIL("no configuration touching the table found");
  throw;
}

}  // namespace

TEST_CASE("validate motions: a planned Baxter plan is valid", "[validate][motion]") {
  const PlanFile& p = motion_plan();
  auto r = check_motion_plan(p);
  INFO(joined(r));
  CHECK(r.valid());
  CHECK(r.motions_checked);
  CHECK(r.motions == 2);
  // Through JSON (the CLI's route) too.
  auto back = parse_plan(to_json(p));
  REQUIRE(back);
  CHECK(check_motion_plan(*back.plan).valid());
  // Without a world only the task level is checked.
  r = validate(scenario("baxter.yaml"), p, nullptr);
  CHECK(r.valid());
  CHECK_FALSE(r.motions_checked);
}

TEST_CASE("validate motions: a waypoint in the table is reported with the contact", "[validate][motion]") {
  PlanFile p = motion_plan();
  auto& path = p.motions[0].path;
  path.insert(path.begin() + 1, into_table());
  const auto r = check_motion_plan(p);
  INFO(joined(r));
  CHECK(mentions(r, "motion 0: waypoint 1 in collision (robot:"));
  CHECK(mentions(r, "with obstacle:table)"));
}

TEST_CASE("validate motions: an edge through an obstacle is reported", "[validate][motion]") {
  // A collision-free waypoint whose straight edge from the start collides
  // (seeded search): path start -> q -> start -> rest of the path.
  const auto w = baxter_world();
  PlanFile p = motion_plan();
  auto& path = p.motions[0].path;
  const auto a = path.front();
  motion::CollisionScene scene(*w);
  scene.set_state(w->initial);
  std::mt19937_64 rng(11);
  std::optional<motion::Configuration> found;
  for (int k = 0; k < 10000 && !found; ++k) {
    motion::Configuration q;
    for (const auto& j : w->robot.joints()) q.push_back(std::uniform_real_distribution<double>(j.lower, j.upper)(rng));
    if (scene.in_collision(q)) continue;
    double d = 0;
    for (std::size_t j = 0; j < q.size(); ++j) d = std::max(d, std::abs(q[j] - a[j]));
    const int n = static_cast<int>(std::ceil(d / 0.01));
    for (int t = 1; t < n && !found; ++t) {
      motion::Configuration m(q.size());
      for (std::size_t j = 0; j < q.size(); ++j) m[j] = a[j] + (q[j] - a[j]) * t / n;
      if (scene.in_collision(m)) found = q;
    }
  }
  REQUIRE(found);
  path.insert(path.begin() + 1, {*found, a});
  const auto r = check_motion_plan(p);
  INFO(joined(r));
  CHECK(mentions(r, "motion 0: edge 0 -> 1 in collision at "));
  CHECK(r.problems.size() == 1);
  // A coarser resolution may miss it; the option is honoured.
  ValidateOptions coarse;
  coarse.resolution = 100.0;
  CHECK(validate(scenario("baxter.yaml"), p, w.get(), coarse).valid());
}

TEST_CASE("validate motions: wrong endpoints and pairing", "[validate][motion]") {
  PlanFile p = motion_plan();
  p.motions[0].path.back()[0] += 0.01;
  auto r = check_motion_plan(p);
  INFO(joined(r));
  CHECK(mentions(r, "motion 0: does not end at a pre-image of step 2's GRASP (can at L2)"));
  p = motion_plan();
  p.motions[0].path.front()[1] += 0.01;
  CHECK(mentions(check_motion_plan(p), "motion 0: does not start at the robot's home configuration"));
  p = motion_plan();
  p.motions[1].path.front()[2] += 0.01;
  CHECK(mentions(check_motion_plan(p), "motion 1: does not start at a post-image of step 2's GRASP (can at L2)"));
  p = motion_plan();
  p.motions[1].path.back()[3] -= 0.01;
  CHECK(mentions(check_motion_plan(p), "motion 1: does not end at a pre-image of step 6's PLACE (can at L4)"));
}

TEST_CASE("validate motions: out-of-limit and non-finite joints", "[validate][motion]") {
  const auto w = baxter_world();
  PlanFile p = motion_plan();
  auto& q = p.motions[0].path.front();
  const auto& j0 = w->robot.joints()[0];
  q[0] = j0.upper + 0.5;
  auto r = check_motion_plan(p);
  INFO(joined(r));
  CHECK(mentions(r, "motion 0: waypoint 0: joint " + j0.name + " = "));
  CHECK(mentions(r, "outside its limits"));
  p = motion_plan();
  p.motions[1].path.back()[2] = std::numeric_limits<double>::quiet_NaN();
  CHECK(mentions(check_motion_plan(p), "motion 1: waypoint " + std::to_string(p.motions[1].path.size() - 1) + ": joint " +
                               w->robot.joints()[2].name + " is not finite"));
}

TEST_CASE("validate motions: wrong joint count", "[validate][motion]") {
  const auto w = baxter_world();
  PlanFile p = motion_plan();
  p.joints.pop_back();
  auto r = check_motion_plan(p);
  INFO(joined(r));
  CHECK(mentions(r, "plan: joints ["));
  CHECK(mentions(r, "are not the robot's"));
  p = motion_plan();
  p.motions[1].path[0].pop_back();
  CHECK(mentions(check_motion_plan(p), "motion 1: waypoint 0 has " + std::to_string(w->robot.dof() - 1) +
                               " joint values, the robot has " + std::to_string(w->robot.dof()) + " joints"));
}

TEST_CASE("validate motions: coverage and holding", "[validate][motion]") {
  PlanFile p = motion_plan();
  p.motions[1].first_step = 4;
  auto r = check_motion_plan(p);
  INFO(joined(r));
  CHECK(mentions(r, "motion 1: covers steps 4..5, but segment 1 is steps 3..5"));
  p = motion_plan();
  p.motions.pop_back();
  CHECK(mentions(check_motion_plan(p), "plan: 1 motions, but the steps have 2 MOVE/HOLD segments ending at a GRASP or PLACE"));
  p = motion_plan();
  p.motions[1].holding.reset();
  CHECK(mentions(check_motion_plan(p), "motion 1: holding nothing but steps 3..5 hold can"));
  p = motion_plan();
  p.motions[0].path.clear();
  CHECK(mentions(check_motion_plan(p), "motion 0: empty path"));
}

TEST_CASE("validate motions: pre-image i pairs with post-image i", "[validate][motion]") {
  const auto w = baxter_world();
  PlanFile p = motion_plan();
  const std::size_t can = *w->object_index("can"), l2 = *w->location_index(p.steps[2].ee);
  const auto& pre = w->pre_images(motion::Action::grasp, l2, can);
  const auto& post = w->post_images(motion::Action::grasp, l2, can);
  REQUIRE(pre.size() == post.size());
  if (post.size() < 2) {
    WARN("one grasp image only; pairing not exercised");
    return;
  }
  std::size_t i = 0;
  while (i < pre.size() && pre[i] != p.motions[0].path.back()) ++i;
  REQUIRE(i < pre.size());
  const std::size_t j = (i + 1) % post.size();
  p.motions[1].path.front() = post[j];
  const auto r = check_motion_plan(p);
  INFO(joined(r));
  CHECK(mentions(r, "motion 1: starts at GRASP post-image " + std::to_string(j) + " but motion 0 ended at pre-image " +
                        std::to_string(i) + " (pre-image i pairs with post-image i)"));
}
