// Relevance in the synergistic loop (docs/planner.md, "Relevance"): guide
// searches leave out the objects the task cannot need moved, a failed segment
// is probed without them, and those its motion touches are taken back in.
// blocker.yaml at task level with a geometry whose images say what they are
// and a scripted backend in which the bottle on F blocks every carry to T.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include <ltlmp/motion/scripted_backend.hpp>
#include <ltlmp/planner/steps.hpp>
#include <ltlmp/planner/synergistic.hpp>
#include <ltlmp/scene/load.hpp>
#include <ltlmp/scene/relevance.hpp>

#include "image_geometry.hpp"
#include "plan_steps.hpp"

namespace {

using namespace ltlmp;
using motion::Configuration;
using test::first_grasp;

scene::Scenario load(const std::string& f) {
  auto r = scene::load_scenario_file(std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/" + f);
  REQUIRE(r);
  return std::move(*r.scenario);
}

// One image per pair (image_geometry.hpp); `blocker` is touched by every
// path that ends at a pre-image of location `at`, when `sees` is set.
class Images final : public test::ImageGeometry {
 public:
  Images(std::size_t locations, std::size_t objects, std::size_t blocker, std::size_t at, bool sees)
      : ImageGeometry(locations, objects, 1), blocker_(blocker), at_(at), sees_(sees) {}
  std::vector<std::size_t> objects_touched(const std::vector<Configuration>& path, const motion::WorldState& state,
                                           const std::vector<std::size_t>& candidates) const override {
    ++asked;
    if (!sees_ || path.empty() || path.back()[1] != double(at_)) return {};
    if (state.placement.at(blocker_) == motion::WorldState::nowhere) return {};
    if (std::find(candidates.begin(), candidates.end(), blocker_) == candidates.end()) return {};
    return {blocker_};
  }
  mutable int asked = 0;

 private:
  std::size_t blocker_, at_;
  bool sees_;
};

struct Blocker {
  scene::Scenario s = load("blocker.yaml");
  std::size_t T = *s.node_index("T"), F = *s.node_index("F"), bottle = *s.object_index("bottle");
  // Every motion ending at T fails while the bottle stands on F.
  motion::ScriptedBackend backend{[this](const motion::MotionQuery& q, std::size_t) {
    const bool blocked = q.segment.to == T && q.state.placement.at(bottle) == static_cast<int>(F);
    return motion::ScriptedOutcome{!blocked, blocked ? 0.05 : 0.001};
  }};
};

}  // namespace

TEST_CASE("relevance loop: a left-out object a probe motion touches is taken back, and the plan moves it",
          "[planner][relevance]") {
  Blocker b;
  // At task level the bottle is left out: no atom names it or F.
  const std::string f = *b.s.task("serve");
  auto red = scene::reduce_irrelevant(b.s, std::vector<std::string>{"snack@serve"});
  REQUIRE(red);
  REQUIRE(red->dropped == std::vector<std::uint32_t>{static_cast<std::uint32_t>(b.bottle)});

  Images geo(b.s.num_locations(), b.s.num_objects(), b.bottle, b.T, true);
  planner::SynergisticOptions opt;
  opt.time_limit_s = 10;
  auto r = planner::plan(b.s, f, geo, b.backend, opt);
  REQUIRE(r.plan.status == "solved");
  CHECK(r.plan.stats.readded_objects == std::vector<std::string>{"bottle"});
  CHECK_FALSE(r.plan.stats.left_out_objects.has_value());  // nothing left out at the end
  // The loop after the re-add is the whole scene's: at most the one
  // iteration of the find more than with relevance off.
  Blocker off;
  Images geo_off(b.s.num_locations(), b.s.num_objects(), b.bottle, b.T, true);
  opt.relevance = false;
  const auto whole = planner::plan(off.s, f, geo_off, off.backend, opt);
  REQUIRE(whole.plan.status == "solved");
  CHECK(r.plan.stats.iterations <= whole.plan.stats.iterations + 1);
  CHECK(r.plan.cost == whole.plan.cost);
  opt.relevance = true;
  // The bottle is grasped and moved off F before the snack is placed at T.
  const auto bottle_grasp = first_grasp(r.plan, "bottle"), snack_grasp = first_grasp(r.plan, "snack");
  REQUIRE(bottle_grasp < r.plan.steps.size());
  CHECK(bottle_grasp < snack_grasp);
  // Exactly one probe: a query with the bottle taken away, after the failed one.
  std::size_t probes = 0;
  for (std::size_t i = 0; i < b.backend.log().size(); ++i) {
    const auto& q = b.backend.log()[i];
    if (q.state.placement.at(b.bottle) != motion::WorldState::nowhere) continue;
    if (q.state.held == b.bottle) continue;  // carrying the bottle itself
    ++probes;
    CHECK(q.segment.to == b.T);
    CHECK_FALSE(q.resume_key.has_value());  // nothing of it kept
    REQUIRE(i > 0);
    CHECK(b.backend.log()[i - 1].segment == q.segment);  // the failed query it probes
  }
  CHECK(probes == 1);
  CHECK(geo.asked == 1);
}

TEST_CASE("relevance loop: off, or on a scene with nothing to leave out, nothing is probed", "[planner][relevance]") {
  Blocker b;
  Images geo(b.s.num_locations(), b.s.num_objects(), b.bottle, b.T, true);
  planner::SynergisticOptions opt;
  opt.time_limit_s = 10;
  opt.relevance = false;
  auto r = planner::plan(b.s, *b.s.task("serve"), geo, b.backend, opt);
  REQUIRE(r.plan.status == "solved");
  CHECK(r.plan.stats.readded_objects.empty());
  CHECK_FALSE(r.plan.stats.left_out_objects.has_value());
  CHECK(geo.asked == 0);
  CHECK(first_grasp(r.plan, "bottle") < first_grasp(r.plan, "snack"));
  for (const auto& q : b.backend.log())
    if (q.state.held != b.bottle) CHECK(q.state.placement.at(b.bottle) != motion::WorldState::nowhere);
}

TEST_CASE("relevance loop: a geometry that sees nothing in the way gets the whole scene after half the time limit",
          "[planner][relevance]") {
  Blocker b;
  Images geo(b.s.num_locations(), b.s.num_objects(), b.bottle, b.T, false);
  planner::SynergisticOptions opt;
  opt.time_limit_s = 4;
  opt.query_time_s = 0.05;
  std::vector<std::string> progress;
  opt.progress = [&](std::string_view line) { progress.emplace_back(line); };
  auto r = planner::plan(b.s, *b.s.task("serve"), geo, b.backend, opt);
  REQUIRE(r.plan.status == "solved");
  CHECK(r.plan.stats.readded_objects.empty());
  CHECK(first_grasp(r.plan, "bottle") < first_grasp(r.plan, "snack"));
  CHECK(std::any_of(progress.begin(), progress.end(),
                    [](const std::string& l) { return l.find("half the time limit") != std::string::npos; }));
}

TEST_CASE("relevance loop: a task infeasible with the objects left out is decided on the whole scene",
          "[planner][relevance]") {
  Blocker b;
  Images geo(b.s.num_locations(), b.s.num_objects(), b.bottle, b.T, true);
  auto backend = motion::ScriptedBackend::forbidding({});
  planner::SynergisticOptions opt;
  opt.time_limit_s = 10;
  // The snack at T in the first letter: it starts on S. No guide in the
  // reduced scene, and none in the whole, in one iteration.
  auto r = planner::plan(b.s, "snack@serve", geo, backend, opt);
  CHECK(r.plan.status == "infeasible");
  CHECK(r.plan.stats.iterations == 1);
  CHECK(backend.log().empty());
}

TEST_CASE("lower is lift's inverse on the reduced scene's steps", "[planner][relevance]") {
  const auto s = load("blocker.yaml");
  auto red = scene::reduce_irrelevant(s, std::vector<std::string>{"snack@serve"});
  REQUIRE(red);
  const auto& rs = red->scenario;
  abstraction::Step st;
  st.action = abstraction::Action::Hold;
  st.ee = static_cast<std::uint32_t>(*rs.node_index("T"));
  st.objects = {abstraction::kGripper};
  st.holding = 0;
  const auto whole = planner::lift(*red, s, st);
  CHECK(whole.objects.size() == s.num_objects());
  CHECK(whole.objects[*s.object_index("bottle")] == *s.node_index("F"));
  const auto back = planner::lower(*red, s, whole);
  REQUIRE(back);
  CHECK(*back == st);
  // The bottle away from F, or the end effector on F: no step of the reduction.
  auto moved = whole;
  moved.objects[*s.object_index("bottle")] = static_cast<std::uint32_t>(*s.node_index("P"));
  CHECK_FALSE(planner::lower(*red, s, moved));
  auto on_f = whole;
  on_f.ee = static_cast<std::uint32_t>(*s.node_index("F"));
  CHECK_FALSE(planner::lower(*red, s, on_f));
}
