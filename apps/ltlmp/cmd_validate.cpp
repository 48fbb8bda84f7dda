// ltlmp validate: checks a plan file against a scenario (contracts §3, §5;
// docs/validate.md). Exit 0 valid, 1 invalid (one problem per line), 2 bad
// input (unreadable scenario or plan, geometry errors).
#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <memory>

#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/planner/validate.hpp>

#include "command.hpp"
#include "plan_input.hpp"

namespace ltlmp::cli {
namespace {

struct Options {
  std::string scenario, plan;
  double resolution = 0.01;
};

Runner setup(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  app.add_option("scenario", opt->scenario, "scenario file (YAML, docs/scenarios.md)")->required();
  app.add_option("plan", opt->plan, "plan file (JSON, docs/plan-format.md)")->required();
  app.add_option("--resolution", opt->resolution,
                 "largest joint step (rad) when checking a path edge for collisions (default 0.01)");
  return [opt]() -> int {
    if (!(opt->resolution > 0)) throw BadInput(fmt::format("--resolution {}: must be positive", opt->resolution));
    const PlanInput in = read_plan_input(opt->scenario, opt->plan, true, ", so they cannot be checked");
    const scene::Scenario& s = *in.scenario;
    const planner::PlanFile& plan = in.plan;
    const auto& world = in.world;
    planner::ValidateOptions vo;
    vo.resolution = opt->resolution;
    const auto report = planner::validate(s, plan, world.get(), vo);
    if (!report.valid()) {
      for (const auto& line : report.lines()) fmt::print("{}\n", line);
      fmt::print("invalid: {} problem{}\n", report.problems.size(), report.problems.size() == 1 ? "" : "s");
      return kExitNoPlan;
    }
    fmt::print("valid: {} steps, {} motions{}\n", report.steps, report.motions,
               report.motions_checked ? "" : " (task level only: the plan has no motions)");
    return kExitOk;
  };
}

const Registration reg{"validate", "check a plan file against a scenario (steps, word, motions)", setup};

}  // namespace
}  // namespace ltlmp::cli
