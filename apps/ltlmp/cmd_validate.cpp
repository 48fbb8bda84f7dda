// ltlmp validate: checks a plan file against a scenario (contracts §3, §5;
// docs/validate.md). Exit 0 valid, 1 invalid (one problem per line), 2 bad
// input (unreadable scenario or plan, geometry errors).
#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <algorithm>
#include <memory>
#include <optional>

#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/planner/validate.hpp>

#include "command.hpp"
#include "plan_input.hpp"

// Its own namespace: unity batches (LTLMP_UNITY) put commands in one file.
namespace ltlmp::cli::cmd_validate {
namespace {

struct Options {
  std::string scenario, plan;
  double resolution = planner::ValidateOptions{}.resolution;   // the library's, 0.01 rad
  std::optional<double> min_clearance;
  std::vector<std::string> package_paths;
};

// "nearest approach 0.0132 m (robot:r_gripper_palm_link to obstacle:bar, motion 3, edge 2 -> 3 at 0.412 of
// the way); planned with padding 0.01 m"
std::string clearance_text(const planner::ValidationReport& r, const planner::PlanFile& plan, double horizon) {
  if (!r.motions_checked || r.motions == 0) return "";
  const std::string padding =
      plan.padding ? fmt::format("planned with padding {:g} m", *plan.padding) : "planned without padding";
  if (!r.clearance) return fmt::format("nearest approach over {:g} m; {}", horizon, padding);
  const auto& c = *r.clearance;
  return fmt::format("nearest approach {:.4f} m ({} to {}, motion {}, {}); {}", c.distance, c.first, c.second,
                     c.motion, c.where, padding);
}

Runner setup(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  app.add_option("scenario", opt->scenario, "scenario file (YAML, docs/scenarios.md)")->required();
  app.add_option("plan", opt->plan, "plan file (JSON, docs/plan-format.md)")->required();
  app.add_option("--package-path", opt->package_paths,
                 "folder holding ROS packages, for package:// URIs in robot descriptions (repeatable)");
  app.add_option("--resolution", opt->resolution,
                 "largest joint step (rad) when checking a path edge for collisions (default 0.01)");
  app.add_option("--min-clearance", opt->min_clearance,
                 "metres: a sample nearer than this to an obstacle or resting object is a problem (default: only "
                 "collisions are; the nearest approach is always reported)");
  return [opt]() -> int {
    if (!(opt->resolution > 0)) throw BadInput(fmt::format("--resolution {}: must be positive", opt->resolution));
    const PlanInput in = read_plan_input(opt->scenario, opt->plan, true, ", so they cannot be checked",
                                         opt->package_paths);
    const scene::Scenario& s = *in.scenario;
    const planner::PlanFile& plan = in.plan;
    const auto& world = in.world;
    if (world) print_warnings("validate", world->warnings);
    planner::ValidateOptions vo;
    vo.resolution = opt->resolution;
    if (opt->min_clearance) {
      if (!(*opt->min_clearance >= 0.0))
        throw BadInput(fmt::format("--min-clearance {}: must be a distance >= 0 (m)", *opt->min_clearance));
      vo.min_clearance = *opt->min_clearance;
      vo.clearance_horizon = std::max(vo.clearance_horizon, *opt->min_clearance);
    }
    const auto report = planner::validate(s, plan, world.get(), vo);
    const std::string clearance = clearance_text(report, plan, vo.clearance_horizon);
    if (!report.valid()) {
      for (const auto& line : report.lines()) fmt::print("{}\n", line);
      if (!clearance.empty()) fmt::print("{}\n", clearance);
      fmt::print("invalid: {} problem{}\n", report.problems.size(), report.problems.size() == 1 ? "" : "s");
      return kExitNoPlan;
    }
    fmt::print("valid: {} steps, {} motions{}\n", report.steps, report.motions,
               report.motions_checked ? "" : " (task level only: the plan has no motions)");
    if (!clearance.empty()) fmt::print("{}\n", clearance);
    return kExitOk;
  };
}

const Registration reg{"validate", "check a plan file against a scenario (steps, word, motions)", setup};

}  // namespace
}  // namespace ltlmp::cli::cmd_validate
