// Clutter that only geometry reveals (data/scenarios/blocker.yaml,
// shelf.yaml, cabinet.yaml; docs/scenarios.md "Clutter"): the behaviour each scene is
// built for, over many seeds, with every plan checked by `ltlmp validate`.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <ltlmp/motion/collision.hpp>
#include <ltlmp/motion/ompl_backend.hpp>
#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/plan_file.hpp>

#include "plan_steps.hpp"
#include "run_cli.hpp"

#include "seeds.hpp"

namespace {
using ltlmp::test::first_grasp;
int seeds(int n) { return ltlmp::test::seeds(n, 3); }
std::string clutter_data(const std::string& f) { return std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/" + f; }
std::string tmp(const std::string& f) {
  auto dir = std::filesystem::path(LTLMP_BINARY_DIR) / "clutter_test";
  std::filesystem::create_directories(dir);
  return (dir / f).string();
}

ltlmp::planner::PlanFile plan_and_validate(const std::string& scene, const std::string& task, int seed,
                                           const std::string& extra = "") {
  const std::string json = tmp(task + "_" + std::to_string(seed) + ".json");
  auto r = ltlmp::test::run_ltlmp("plan " + clutter_data(scene) + " --task " + task + " --seed " + std::to_string(seed) +
                                  " -q --json " + json + extra);
  INFO(r.out);
  REQUIRE(r.rc == 0);
  auto v = ltlmp::test::run_ltlmp("validate " + clutter_data(scene) + " " + json);
  INFO(v.out);
  CHECK(v.rc == 0);
  auto p = ltlmp::planner::read_plan_file(json);
  REQUIRE(p);
  return *p.plan;
}

}  // namespace

TEST_CASE("blocker: the first guide fails at T and the plan moves the bottle away first (50 seeds)",
          "[planner][clutter]") {
  // At task level nothing is in the way: the optimal guide carries the snack
  // straight to T (cost 3) and never touches the bottle.
  auto t = ltlmp::test::run_ltlmp("task-plan " + clutter_data("blocker.yaml") + " --task serve");
  INFO(t.out);
  REQUIRE(t.rc == 0);
  CHECK(t.out.find("cost 3 under the initial weights") != std::string::npos);
  CHECK(t.out.find("bottle") == std::string::npos);

  for (int seed = 1; seed <= seeds(50); ++seed) {
    INFO("seed " << seed);
    const auto p = plan_and_validate("blocker.yaml", "serve", seed);
    CHECK(p.stats.iterations > 1);
    // Relevance left the bottle out of the first guide search; the probe of
    // the failed carry to T found it in the way (docs/planner.md).
    CHECK(p.stats.readded_objects == std::vector<std::string>{"bottle"});
    const std::size_t bottle = first_grasp(p, "bottle"), snack = first_grasp(p, "snack");
    REQUIRE(bottle < p.steps.size());
    CHECK(bottle < snack);
    // By the time the snack is grasped, the bottle no longer stands on F.
    REQUIRE(snack < p.steps.size());
    for (const auto& [o, at] : p.steps[snack].objects)
      if (o == "bottle") CHECK(at != "F");
  }
}

TEST_CASE("shelf: both levels are served and the motions are not straight lines (50 seeds)", "[planner][clutter]") {
  const auto world = ltlmp::motion::load_world(clutter_data("shelf.yaml"));
  ltlmp::motion::CollisionScene scene(*world);
  std::size_t bent = 0, total = 0;
  for (int seed = 1; seed <= seeds(50); ++seed) {
    INFO("seed " << seed);
    const auto p = plan_and_validate("shelf.yaml", "stock", seed);
    const std::size_t bent_before = bent;
    // A segment needs planning when the straight joint-space line from its
    // start to its end collides (checked at 0.01 rad, in the world of the
    // segment's first step).
    for (const auto& m : p.motions) {
      ++total;
      ltlmp::motion::WorldState state;
      const auto& st = p.steps[m.first_step];
      for (const auto& obj : world->objects) {
        int at = ltlmp::motion::WorldState::nowhere;
        for (const auto& [o, loc] : st.objects)
          if (o == obj.name && loc != "gripper") at = static_cast<int>(*world->location_index(loc));
        state.placement.push_back(at);
      }
      if (st.holding) state.held = *world->object_index(*st.holding);
      scene.set_state(state);
      const auto& a = m.path.front();
      const auto& b = m.path.back();
      double d = 0;
      for (std::size_t j = 0; j < a.size(); ++j) d = std::max(d, std::abs(a[j] - b[j]));
      const auto n = static_cast<std::size_t>(std::ceil(d / 0.01)) + 1;
      bool hits = false;
      std::vector<double> q(a.size());
      for (std::size_t k = 0; k <= n && !hits; ++k) {
        const double s = static_cast<double>(k) / static_cast<double>(n);
        for (std::size_t j = 0; j < a.size(); ++j) q[j] = a[j] + s * (b[j] - a[j]);
        hits = scene.in_collision(q);
      }
      if (hits) {
        ++bent;
        CHECK(m.path.size() > 2);
      }
    }
    CHECK(bent > bent_before);  // no plan gets by on straight lines
  }
  // A plan has four segments or, when queries time out and the loop
  // re-plans (KPIECE1, a slow machine), more; nearly none is a straight
  // line (200 of 200 in release, 206 of 232 under ASan when this was written).
  CHECK(total >= 4 * static_cast<std::size_t>(seeds(50)));
  CHECK(bent * 4 >= total * 3);
}

TEST_CASE("cabinet: MOVE segments reach W but no HOLD segment takes the ball through the doorway",
          "[planner][clutter]") {
  // The ball (a sphere 0.10 m across) is wider than the doorway (0.095 m) is
  // high in every orientation and the cabinet is otherwise closed, so no
  // path exists for the held ball; the empty gripper's goals at W are in
  // front of the doorway and are reached.
  const auto world = ltlmp::motion::load_world(clutter_data("cabinet.yaml"));
  const std::size_t ball = *world->object_index("ball"), w = *world->location_index("W"),
                    b = *world->location_index("B");
  CHECK(world->object_width(ball) > 0.095);
  CHECK(world->fingers->max_opening >= world->object_width(ball));
  REQUIRE(!world->pre_images(ltlmp::motion::Action::grasp, w, ball).empty());
  REQUIRE(!world->pre_images(ltlmp::motion::Action::place, w, ball).empty());
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    INFO("seed " << seed);
    ltlmp::motion::OmplOptions oo;
    oo.seed = seed;
    oo.resolution = 0.0005;
    ltlmp::motion::OmplBackend backend(world, oo);
    ltlmp::motion::MotionQuery move;  // empty gripper to W, the ball resting there
    move.start = world->home;
    move.state.placement.assign(world->objects.size(), ltlmp::motion::WorldState::nowhere);
    move.state.placement[ball] = static_cast<int>(w);
    move.goals = world->pre_images(ltlmp::motion::Action::grasp, w, ball);
    const auto m = backend.plan(move, ltlmp::motion::StopCondition::within(5.0));
    CHECK(m.status == ltlmp::motion::MotionStatus::solved);
    ltlmp::motion::MotionQuery hold;  // the ball from B into the cabinet
    hold.start = world->post_images(ltlmp::motion::Action::grasp, b, ball).front();
    hold.state.placement.assign(world->objects.size(), ltlmp::motion::WorldState::nowhere);
    hold.state.held = ball;
    hold.goals = world->pre_images(ltlmp::motion::Action::place, w, ball);
    const auto h = backend.plan(hold, ltlmp::motion::StopCondition::within(0.5));
    CHECK(h.status == ltlmp::motion::MotionStatus::timeout);  // valid goals, no path
  }
}

TEST_CASE("cabinet: the first guide stows the ball in the cabinet and the plan puts it on V (10 seeds)",
          "[planner][clutter]") {
  // At task level W is the cheaper destination (cost 3; V needs the cup
  // moved first: cost 7).
  auto t = ltlmp::test::run_ltlmp("task-plan " + clutter_data("cabinet.yaml") + " --task stow");
  INFO(t.out);
  REQUIRE(t.rc == 0);
  CHECK(t.out.find("cost 3 under the initial weights") != std::string::npos);
  CHECK(t.out.find("place ball at W") != std::string::npos);
  for (int seed = 1; seed <= seeds(10); ++seed) {
    INFO("seed " << seed);
    const auto p = plan_and_validate("cabinet.yaml", "stow", seed, " --query-time 0.3");
    CHECK(p.stats.iterations > 1);
    for (const auto& st : p.steps)
      for (const auto& [o, at] : st.objects)
        if (o == "ball") CHECK(at != "W");
    REQUIRE(!p.steps.empty());
    for (const auto& [o, at] : p.steps.back().objects) {
      if (o == "ball") CHECK(at == "V");
      if (o == "cup") CHECK(at != "V");
    }
  }
}

TEST_CASE("cabinet: carrying the ball into the cabinet has no motions and the planner runs out of time",
          "[planner][clutter]") {
  auto r = ltlmp::test::run_ltlmp("plan " + clutter_data("cabinet.yaml") + " --task ball_in --time-limit 2 --query-time 0.5");
  INFO(r.out);
  CHECK(r.rc == 1);
  CHECK(r.out.find("plan cabinet: timeout") != std::string::npos);
}

TEST_CASE("blocker_fixed: an unmovable blocker makes the task infeasible in a few iterations, and says why (10 seeds)",
          "[planner][clutter][infeasible]") {
  for (int seed = 1; seed <= seeds(10); ++seed) {
    INFO("seed " << seed);
    const std::string json = tmp("fixed_" + std::to_string(seed) + ".json");
    auto r = ltlmp::test::run_ltlmp("plan " + clutter_data("blocker_fixed.yaml") + " --task serve --seed " +
                                    std::to_string(seed) + " --json " + json);
    INFO(r.out);
    CHECK(r.rc == 1);
    // Led by the root cause: the bottle cannot be moved.
    CHECK(r.out.find("infeasible: bottle cannot be moved from F, so no guide remains") != std::string::npos);
    CHECK(r.out.find("  root cause: bottle cannot be moved from F: no grasp of it there has a pre-image") !=
          std::string::npos);
    // The dead PLACE is found without a query: counted apart from the
    // failed queries, so the summary adds up (one solved, one probe).
    CHECK(r.out.find("segment queries 2 (1 solved, 0 failed, 1 relevance probes), 1 dead without a query") !=
          std::string::npos);
    auto p = ltlmp::planner::read_plan_file(json);
    REQUIRE(p);
    CHECK(p.plan->status == "infeasible");
    // Removed, not re-weighted: no waiting for the 60 s time limit.
    CHECK(p.plan->stats.iterations <= 3);
    CHECK(p.plan->stats.task_time_s + p.plan->stats.motion_time_s < 5.0);
    REQUIRE(p.plan->explanation);
    REQUIRE(p.plan->explanation->facts.size() == 1);
    const std::string& fact = p.plan->explanation->facts.front();
    CHECK(fact.find("PLACE of snack at T is impossible while bottle rests at F") != std::string::npos);
    CHECK(fact.find("wherever") == std::string::npos);  // one arrangement: nothing folded
    CHECK(p.plan->explanation->causes ==
          std::vector<std::string>{"bottle cannot be moved from F: no grasp of it there has a pre-image "
                                   "(stats.unreachable)"});
    // The bottle itself cannot be grasped anywhere: recorded as unreachable.
    CHECK(std::count_if(p.plan->stats.unreachable.begin(), p.plan->stats.unreachable.end(),
                        [](const auto& u) { return u.second == "bottle"; }) == 4);
  }
  // With a feasible conjunct beside it, the explanation names the one that
  // has no guide once the geometry's fact is known.
  const std::string json = tmp("fixed_two.json");
  auto r = ltlmp::test::run_ltlmp("plan " + clutter_data("blocker_fixed.yaml") + " --formula 'F(snack@P) & F(snack@serve)' --json " +
                                  json);
  INFO(r.out);
  CHECK(r.rc == 1);
  auto p = ltlmp::planner::read_plan_file(json);
  REQUIRE(p);
  REQUIRE(p.plan->explanation);
  CHECK(p.plan->explanation->conjuncts == std::vector<std::string>{"F snack@serve"});
  CHECK(p.plan->explanation->minimal);
  CHECK(r.out.find("F snack@serve alone has no guide") != std::string::npos);
  // Elsewhere the same scene plans as usual.
  for (int seed = 1; seed <= 3; ++seed) plan_and_validate("blocker_fixed.yaml", "serve_P", seed);
}

TEST_CASE("blocker_crowd: one fact per arrangement of objects that do not matter is folded into one, led by the "
          "root cause",
          "[planner][clutter][infeasible]") {
  // The cup and the can can be anywhere: the search meets the dead PLACE at
  // T once per arrangement of them (12), which once made 12 near-identical
  // facts with the bottle, the reason, last.
  const std::string scene = std::string(LTLMP_SOURCE_DIR) + "/tests/planner/data/blocker_crowd.yaml";
  const std::string json = tmp("crowd.json");
  auto r = ltlmp::test::run_ltlmp("plan " + scene + " --task serve --json " + json);
  INFO(r.out);
  CHECK(r.rc == 1);
  CHECK(r.out.find("infeasible: bottle cannot be moved from F, so no guide remains once the ") != std::string::npos);
  auto p = ltlmp::planner::read_plan_file(json);
  REQUIRE(p);
  REQUIRE(p.plan->explanation);
  const auto& e = *p.plan->explanation;
  REQUIRE(e.facts.size() == 1);
  CHECK(e.facts[0].rfind("PLACE of snack at T is impossible while bottle rests at F, snack is held, wherever cup "
                         "and can rest (",
                         0) == 0);
  CHECK(e.facts[0].find(" arrangements): every pre-image's approach or lift line is blocked") != std::string::npos);
  REQUIRE(e.causes.size() == 1);
  CHECK(e.causes[0].rfind("bottle cannot be moved from F", 0) == 0);
  // The CLI's lines: the root cause first, then the one fact.
  const auto cause_at = r.out.find("  root cause: bottle cannot be moved from F");
  const auto fact_at = r.out.find("  because PLACE of snack at T");
  CHECK(cause_at != std::string::npos);
  CHECK(fact_at != std::string::npos);
  CHECK(cause_at < fact_at);
  CHECK(r.out.find("  because ", fact_at + 1) == std::string::npos);
}
