#pragma once
// `--html FILE` of plan and task-plan, and `ltlmp view`: the plan viewer's
// page (docs/viewer.md), or a clear refusal when ltlmp was built without it.
#include <string>

#include <ltlmp/motion/reach_map.hpp>
#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::cli {

struct HtmlOptions {
  std::string title;
  bool schematic = false;
  double speed = 1.0;
};

// Writes the page to `file`; BadInput for a plan that does not belong to the
// scenario, an unwritable file, or a build without the viewer. Returns the
// page's size in bytes.
std::size_t write_html(const std::string& file, const scene::Scenario& scenario, const planner::PlanFile& plan,
                       const motion::World* world, const HtmlOptions& options = {});

// `ltlmp reach --html FILE`: the reachability map page (docs/viewer.md,
// "The reachability map"); BadInput as above. Returns the page's size.
std::size_t write_map_html(const std::string& file, const scene::Scenario& scenario, const motion::World& world,
                           const motion::ReachMap& map);

}  // namespace ltlmp::cli
