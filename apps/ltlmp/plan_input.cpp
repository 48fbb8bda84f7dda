#include "plan_input.hpp"

#include <fmt/core.h>

#include <ltlmp/motion/errors.hpp>
#include <ltlmp/scene/load.hpp>

#include "command.hpp"

namespace ltlmp::cli {

PlanInput read_plan_input(const std::string& scenario_path, const std::string& plan_path, bool want_world,
                          const std::string& without_geometry, const std::vector<std::string>& package_paths) {
  PlanInput in;
  auto loaded = scene::load_scenario_file(scenario_path);
  if (!loaded) throw BadInput(loaded.error);
  in.scenario = std::move(loaded.scenario);
  auto read = planner::read_plan_file(plan_path);
  if (!read) throw BadInput(read.error);
  in.plan = std::move(*read.plan);
  if (!want_world || !in.has_motions()) return in;
  if (!in.scenario->has_geometry())
    throw BadInput(fmt::format("{}: the plan has motions but the scenario has no geometry: key{}", scenario_path,
                               without_geometry));
  try {
    // The pre-images depend on the padding: load them as the planner did.
    motion::LoadOptions lo;
    lo.padding = in.plan.padding.value_or(0.0);
    lo.collision = motion::parse_mesh_check(in.plan.collision.value_or("convex")).value_or(motion::MeshCheck::convex);
    for (const auto& d : package_paths) lo.package_paths.emplace_back(d);
    in.world = motion::load_world(scenario_path, lo);
  } catch (const motion::GeometryError& e) {
    throw BadInput(e.what());
  }
  return in;
}

}  // namespace ltlmp::cli
