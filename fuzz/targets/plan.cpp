// Plan files (docs/plan-format.md, contracts §5) as `validate` and `view`
// read them: parsed, then validated — steps, word and motions — against the
// scenario whose objects the plan's first step names (PR2-1 with its
// geometry, blocker_fixed, whose plans are infeasible ones with an
// explanation, or the two-arm Baxter: several arms' motions, handoffs and
// two arms at once). Oracle: a parsed plan written back and parsed again is the
// same plan. validate must answer every parsed plan with a report, never
// throw.
#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/planner/validate.hpp>
#include <ltlmp/scene/load.hpp>

#include <memory>
#include <vector>

#include "common.hpp"

using namespace ltlmp;

namespace {
struct Scene {
  scene::Scenario scenario;
  std::shared_ptr<const motion::World> world;
};

const std::vector<Scene>& scenes() {
  static const auto s = [] {
    std::vector<Scene> v;
    for (const char* name : {"pr2_1.yaml", "blocker_fixed.yaml", "two_arms/baxter_handoff.yaml"}) {
      const auto file = fuzz::source_dir() / "data" / "scenarios" / name;
      auto loaded = scene::load_scenario_file(file);
      if (!loaded) fuzz::wrong(loaded.error);
      v.push_back({std::move(*loaded.scenario), motion::load_world(file)});
    }
    return v;
  }();
  return s;
}

bool names_objects_of(const planner::PlanFile& plan, const scene::Scenario& s) {
  if (plan.steps.empty()) return false;
  for (const auto& [object, at] : plan.steps.front().objects)
    if (!s.object_index(object)) return false;
  return true;
}
}  // namespace

// Loading the worlds (their IK pre-images) takes seconds: before the first
// input, so that libFuzzer's one-second timeout measures validation alone.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)scenes();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& known = scenes();
  const auto read = planner::parse_plan(fuzz::text(data, size), "<fuzz>");
  if (!read) return 0;
  const planner::PlanFile& plan = *read.plan;
  const auto again = planner::parse_plan(planner::to_json(plan), "<written>");
  if (!again) fuzz::wrong("a parsed plan written back does not parse: " + again.error);
  if (!(*again.plan == plan)) fuzz::wrong("a parsed plan written back and parsed again differs");
  const Scene& s = names_objects_of(plan, known[1].scenario) ? known[1] : known[0];
  // Every check runs, on fewer samples per edge than the CLI's 0.01 rad: a
  // corpus plan's path checked at 0.01 rad (distance queries included) took
  // 0.3-0.5 s under ASan, near the one-second hang limit on a loaded machine.
  planner::ValidateOptions vo;
  vo.resolution = 0.1;
  const auto report = planner::validate(s.scenario, plan, s.world.get(), vo);
  (void)report.lines();
  return 0;
}
