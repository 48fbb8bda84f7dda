#pragma once
// What `validate` and `view` both read from their arguments: a scenario, a
// plan file, and — when the plan has motions and the caller wants them — the
// scenario's World. Bad input throws cli::BadInput with one line.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::cli {

struct PlanInput {
  std::optional<scene::Scenario> scenario;
  planner::PlanFile plan;
  std::shared_ptr<const motion::World> world;  // null: no motions, or not wanted
  [[nodiscard]] bool has_motions() const { return !plan.motions.empty() || !plan.joints.empty(); }
};

// Loads both files; with `want_world`, a plan with motions also loads the
// World, and a scenario without `geometry:` is refused with a message that
// ends in `without_geometry` (what the user can do about it).
// `package_paths`: the --package-path folders (robot description packages).
PlanInput read_plan_input(const std::string& scenario_path, const std::string& plan_path, bool want_world,
                          const std::string& without_geometry,
                          const std::vector<std::string>& package_paths = {});

}  // namespace ltlmp::cli
