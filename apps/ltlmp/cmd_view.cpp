// ltlmp view: a plan file as one self-contained HTML page (docs/viewer.md):
// a 3D replay when the plan has motions, a 2D schematic of the location
// graph for task-level plans. Exit 0 written, 2 bad input (unreadable files,
// a plan that does not belong to the scenario).
#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <memory>

#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/plan_file.hpp>

#include "command.hpp"
#include "plan_input.hpp"
#include "html_output.hpp"
#include "output.hpp"

// Its own namespace: unity batches (LTLMP_UNITY) put commands in one file.
namespace ltlmp::cli::cmd_view {
namespace {

struct Options {
  std::string scenario, plan, output, title;
  bool schematic = false, quiet = false;
  double speed = 1.0;
  std::vector<std::string> package_paths;
};

Runner setup(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  app.add_option("scenario", opt->scenario, "scenario file (YAML, docs/scenarios.md)")->required();
  app.add_option("plan", opt->plan, "plan file (JSON, docs/plan-format.md) from task-plan or plan")->required();
  app.add_option("-o,--output", opt->output, "HTML file to write")->required();
  app.add_option("--package-path", opt->package_paths,
                 "folder holding ROS packages, for package:// URIs in robot descriptions (repeatable)");
  app.add_option("--title", opt->title, "page title (default: scenario and formula)");
  app.add_flag("--schematic", opt->schematic, "draw the 2D schematic even for a plan with motions");
  app.add_option("--speed", opt->speed, "joint speed of the replay at 1x, rad/s (default 1)");
  app.add_flag("-q,--quiet", opt->quiet, "print nothing on stdout");
  return [opt]() -> int {
    if (!(opt->speed > 0)) throw BadInput(fmt::format("--speed {}: must be positive", opt->speed));
    check_outputs({{"-o", opt->output}});
    const PlanInput in = read_plan_input(opt->scenario, opt->plan, !opt->schematic,
                                         " to show them in (--schematic draws the task level only)",
                                         opt->package_paths);
    const scene::Scenario& s = *in.scenario;
    const planner::PlanFile& plan = in.plan;
    const auto& world = in.world;
    if (world) print_warnings("view", world->warnings);
    HtmlOptions ho;
    ho.title = opt->title;
    ho.schematic = opt->schematic;
    ho.speed = opt->speed;
    const std::size_t bytes = write_html(opt->output, s, plan, world.get(), ho);
    if (!opt->quiet)
      fmt::print("view: wrote {} ({} replay, {} steps, {} motions, {:.1f} KiB)\n", opt->output,
                 world ? "3D" : "schematic", plan.steps.size(), plan.motions.size(), static_cast<double>(bytes) / 1024);
    return kExitOk;
  };
}

const Registration reg{"view", "write a plan as a self-contained HTML replay (3D, or a schematic for task-level plans)",
                       setup};

}  // namespace
}  // namespace ltlmp::cli::cmd_view
