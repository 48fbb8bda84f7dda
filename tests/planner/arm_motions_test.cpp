// Motions for two arms (docs/planner.md "Several arms"): the two-arm Baxter
// hands a bottle from the table's left end, which only its left arm
// reaches, to the right end, which only its right arm reaches. Planned with
// OMPL over 20 seeds, each plan checked by the independent replay of
// validate_arm_motions and against the formula; tampered copies are caught.
#include <algorithm>

#include "seeds.hpp"
#include "validate_support.hpp"

#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/ltl/parse.hpp>
#include <ltlmp/motion/ompl_backend.hpp>
#include <ltlmp/planner/synergistic.hpp>

#include "../product/cosafe_eval.hpp"

using namespace ltlmp;
using namespace ltlmp::planner;
using namespace ltlmp::planner::test;

namespace {

std::shared_ptr<const motion::World> baxter_two() {
  static auto w = motion::load_world(data("two_arms/baxter_handoff.yaml"));
  return w;
}

std::string task_formula(const scene::Scenario& s, const std::string& task) {
  for (const auto& [name, f] : s.tasks())
    if (name == task) return f;
  FAIL("no task " << task);
  return {};
}

// `ltlmp plan` on a two-arm scene's task, OMPL with this seed.
PlanFile plan_in(const scene::Scenario& s, const std::shared_ptr<const motion::World>& w, const std::string& task,
                 std::uint32_t seed, bool arms_at_once = true, double time_limit = 30) {
  motion::OmplOptions oo;
  oo.seed = seed;
  motion::OmplBackend backend(w, oo);
  WorldGeometry geo(w);
  SynergisticOptions so;
  so.abstraction = "multi";
  // Under the sanitizers motion checks (at the CLI's resolution) are 20-30x
  // slower: queries that solve in the release build would time out.
  const auto budget = ltlmp::test::solving_budget(so.query_time_s, time_limit);
  so.query_time_s = budget.query_time_s;
  so.time_limit_s = budget.time_limit_s;
  so.arms_at_once = arms_at_once;
  return plan(s, task_formula(s, task), geo, backend, so).plan;
}

// The Baxter handoff scene's.
PlanFile plan_task(const std::string& task, std::uint32_t seed, bool arms_at_once = true) {
  return plan_in(scenario("two_arms/baxter_handoff.yaml"), baxter_two(), task, seed, arms_at_once);
}

PlanFile plan_handoff(const std::string& task, std::uint32_t seed) { return plan_task(task, seed); }

bool handed_over(const PlanFile& p) {
  for (std::size_t i = 1; i < p.steps.size(); ++i)
    for (std::size_t k = 0; k < p.steps[i].arms.size(); ++k)
      if (p.steps[i - 1].arms[k].action == "HOLD" && p.steps[i].arms[k].action == "MOVE" &&
          p.steps[i - 1].arms[k].holding && !p.steps[i].arms[k].holding)
        return true;
  return false;
}

const PlanFile& deliver_plan() {
  static const PlanFile p = plan_handoff("deliver", 42);
  return p;
}

}  // namespace

TEST_CASE("two arms: the handoff task is planned with motions and valid over 20 seeds", "[arms][motion]") {
  const auto& s = scenario("two_arms/baxter_handoff.yaml");
  const auto w = baxter_two();
  for (const std::string task : {"deliver", "there_and_back"})
    for (std::uint32_t seed = 1; seed <= 20; ++seed) {
      INFO(task << ", seed " << seed);
      const PlanFile p = plan_handoff(task, seed);
      REQUIRE(p.status == "solved");
      CHECK(handed_over(p));
      // One motion per GRASP or PLACE, two per handoff, each naming its arm.
      for (const auto& m : p.motions) CHECK((m.arm == "left" || m.arm == "right"));
      REQUIRE(p.arm_joints.size() == 2);
      CHECK(p.arm_joints[0].first == "left");
      const ValidationReport r = validate(s, p, w.get());
      INFO(joined(r));
      CHECK(r.valid());
      CHECK(r.motions_checked);
      // The word satisfies the formula (an evaluator independent of the DFA).
      std::vector<std::set<std::string>> word;
      for (const auto& st : p.steps) {
        std::set<std::string> letters;
        for (const auto& [o, l] : st.objects)
          if (l != "gripper") {
            const auto& loc = s.locations()[*s.node_index(l)];
            letters.insert(o + "@" + loc.name);
            for (const auto& lab : loc.labels) letters.insert(o + "@" + lab);
          }
        word.push_back(letters);
      }
      auto f = ltl::parse(task_formula(s, task));
      REQUIRE(f);
      CHECK(testing::good_prefix(*f.formula, word));
    }
}

TEST_CASE("two arms: the receiver's motion ends at the image paired with the giver's", "[arms][motion]") {
  const auto w = baxter_two();
  const PlanFile& p = deliver_plan();
  REQUIRE(p.status == "solved");
  // left: to A, (grasp) to H; right: to H; right: to B.
  REQUIRE(p.motions.size() == 4);
  CHECK(p.motions[1].arm == "left");
  CHECK(p.motions[2].arm == "right");
  CHECK(p.motions[1].last_step == p.motions[2].last_step);   // both before the handoff step
  const auto* h = w->handoff(0, 0, 0, 1);
  REQUIRE(h != nullptr);
  std::size_t i = 0;
  while (i < h->giver.size() && h->giver[i] != p.motions[1].path.back()) ++i;
  REQUIRE(i < h->giver.size());
  CHECK(p.motions[2].path.back() == h->receiver[i]);
  // After the handoff the right arm starts where the receiver's controller left it.
  CHECK(p.motions[3].path.front() == h->receiver_post[i]);
}

TEST_CASE("two arms: validate catches tampered motions", "[arms][motion][validate]") {
  const auto& s = scenario("two_arms/baxter_handoff.yaml");
  const auto w = baxter_two();
  const PlanFile& good = deliver_plan();
  REQUIRE(good.motions.size() == 4);
  REQUIRE(validate(s, good, w.get()).valid());
  SECTION("the right arm through the bottle the left one holds") {
    PlanFile p = good;
    // Baxter's arms mirror each other: the left arm's handoff configuration
    // mirrored puts the right gripper at the left one's height, on the bottle.
    const auto& q = p.motions[1].path.back();
    const motion::Configuration mirrored{-q[0], q[1], -q[2], q[3], -q[4], q[5], -q[6]};
    auto& path = p.motions[2].path;
    path.insert(path.end() - 1, mirrored);
    const auto r = validate(s, p, w.get());
    CHECK_FALSE(r.valid());
    CHECK(mentions(r, "arm:left:"));
  }
  SECTION("motions of the wrong arm, or out of order") {
    PlanFile p = good;
    std::swap(p.motions[1], p.motions[2]);
    const auto r = validate(s, p, w.get());
    CHECK(mentions(r, "but the motion before step"));
  }
  SECTION("a motion missing") {
    PlanFile p = good;
    p.motions.pop_back();
    CHECK(mentions(validate(s, p, w.get()), "3 motions, but the steps have 4"));
  }
  SECTION("the receiver ending off its paired image") {
    PlanFile p = good;
    p.motions[2].path.back()[0] += 0.01;
    CHECK(mentions(validate(s, p, w.get()), "paired with the giver's"));
  }
  SECTION("a motion starting away from where the arm is") {
    PlanFile p = good;
    p.motions[3].path.front()[1] += 0.01;
    CHECK(mentions(validate(s, p, w.get()), "does not start where arm right's controller"));
  }
  SECTION("joints of one arm only") {
    PlanFile p = good;
    p.joints.resize(7);
    CHECK(mentions(validate(s, p, w.get()), "are not every arm's joints in order"));
  }
  SECTION("a plan of several arms against a one-arm world") {
    const auto one = motion::load_world(data("baxter_real.yaml"));
    CHECK(mentions(validate(s, good, one.get()), "the geometry's robot has one arm"));
  }
}

TEST_CASE("two arms: a geometry that does not match the scene is refused", "[arms][motion]") {
  const auto& s = scenario("two_arms/baxter_handoff.yaml");
  const auto one = motion::load_world(data("baxter_real.yaml"));
  WorldGeometry geo(one);
  motion::OmplBackend backend(one);
  SynergisticOptions so;
  so.abstraction = "multi";
  CHECK_THROWS_WITH(plan(s, "F(bottle@right_end)", geo, backend, so),
                    Catch::Contains("the scene has 2 arms (robot.arms) but the geometry 1"));
}

namespace {
PlanFile plan_at_once(std::uint32_t seed, bool at_once) { return plan_task("at_once", seed, at_once); }

// The time to run the motions: per motion (or pair run at once, the slower
// arm) the sum over edges of the largest joint change.
double run_time(const PlanFile& p) {
  double total = 0;
  for (std::size_t k = 0; k < p.motions.size(); ++k) {
    auto length = [&](const PlanMotion& m, std::size_t w) {
      double d = 0;
      for (std::size_t j = 0; j < m.path[w].size(); ++j) d = std::max(d, std::abs(m.path[w + 1][j] - m.path[w][j]));
      return d;
    };
    const bool pair = k + 1 < p.motions.size() && p.motions[k + 1].with_previous;
    for (std::size_t w = 0; w + 1 < p.motions[k].path.size(); ++w)
      total += pair ? std::max(length(p.motions[k], w), length(p.motions[k + 1], w)) : length(p.motions[k], w);
    if (pair) ++k;
  }
  return total;
}
}  // namespace

TEST_CASE("two arms at once: independent deliveries move both arms together, valid over 20 seeds", "[arms][motion]") {
  const auto& s = scenario("two_arms/baxter_handoff.yaml");
  const auto w = baxter_two();
  std::size_t paired = 0;
  double together = 0, alone = 0;
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    INFO("seed " << seed);
    const PlanFile p = plan_at_once(seed, true);
    REQUIRE(p.status == "solved");
    const auto r = validate(s, p, w.get());
    INFO(joined(r));
    CHECK(r.valid());
    // No parked grasp: both objects end where they were placed, no arm
    // holding one (tidy_parked_grasps).
    REQUIRE(!p.steps.empty());
    for (const auto& a : p.steps.back().arms) CHECK_FALSE(a.holding);
    for (std::size_t k = 1; k < p.motions.size(); ++k)
      if (p.motions[k].with_previous) {
        ++paired;
        CHECK(p.motions[k].arm != p.motions[k - 1].arm);
        CHECK(p.motions[k].path.size() == p.motions[k - 1].path.size());
      }
    const PlanFile q = plan_at_once(seed, false);
    REQUIRE(q.status == "solved");
    CHECK(validate(s, q, w.get()).valid());
    for (const auto& m : q.motions) CHECK_FALSE(m.with_previous);
    together += run_time(p);
    alone += run_time(q);
  }
  CHECK(paired >= 20);          // at least one pair per plan
  CHECK(together < alone);      // running both arms at once takes less time
}

TEST_CASE("two arms at once: validate checks the pair in lockstep", "[arms][motion][validate]") {
  const auto& s = scenario("two_arms/baxter_handoff.yaml");
  const auto w = baxter_two();
  const PlanFile good = plan_at_once(42, true);
  REQUIRE(good.status == "solved");
  REQUIRE(validate(s, good, w.get()).valid());
  std::size_t k = 1;
  while (k < good.motions.size() && !good.motions[k].with_previous) ++k;
  REQUIRE(k < good.motions.size());
  SECTION("paths of different lengths") {
    PlanFile p = good;
    // The first configuration twice (built whole: GCC 12's -Warray-bounds
    // misreads a self-insert's reallocation once inlined in a unity batch).
    auto& path = p.motions[k].path;
    std::vector<std::vector<double>> longer(path.size() + 1);
    std::copy(path.begin(), path.end(), longer.begin() + 1);
    longer.front() = path.front();
    path = std::move(longer);
    CHECK(mentions(validate(s, p, w.get()), "their paths differ in length"));
  }
  SECTION("the first motion cannot run with a previous one") {
    PlanFile p = good;
    p.motions[0].with_previous = true;
    CHECK(mentions(validate(s, p, w.get()), "runs with the previous motion, but it is the first"));
  }
  SECTION("with a handoff's motion") {
    const PlanFile h = plan_handoff("deliver", 42);
    PlanFile p = h;
    p.motions[2].with_previous = true;   // the receiver's, after the giver's
    CHECK(mentions(validate(s, p, w.get()), "no handoff"));
  }
}

TEST_CASE("two arms on the real PR2: PR2-2 k = 4 phi3 with motions, the snack crossing from arm to arm", "[arms][motion]") {
  const auto& s = scenario("two_arms/pr2_2_k4.yaml");
  static const auto w = motion::load_world(data("two_arms/pr2_2_k4.yaml"));
  REQUIRE(w->arms.size() == 2);
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    INFO("seed " << seed);
    const PlanFile p = plan_in(s, w, "phi3", seed, true, 60);
    REQUIRE(p.status == "solved");
    const auto r = validate(s, p, w.get());
    INFO(joined(r));
    CHECK(r.valid());
    // Both arms serve their customers: each has motions.
    CHECK(std::any_of(p.motions.begin(), p.motions.end(), [](const PlanMotion& m) { return m.arm == "left"; }));
    CHECK(std::any_of(p.motions.begin(), p.motions.end(), [](const PlanMotion& m) { return m.arm == "right"; }));
  }
}
