#include "html_output.hpp"

#include <fmt/core.h>

#include "command.hpp"
#include "output.hpp"

#if LTLMP_HAVE_VIEWER
#include <ltlmp/viewer/map_page.hpp>
#include <ltlmp/viewer/page.hpp>
#endif

namespace ltlmp::cli {

std::size_t write_html(const std::string& file, const scene::Scenario& scenario, const planner::PlanFile& plan,
                       const motion::World* world, const HtmlOptions& options) {
#if LTLMP_HAVE_VIEWER
  viewer::PageOptions po;
  po.title = options.title;
  po.schematic = options.schematic;
  po.joint_speed = options.speed;
  std::string page;
  try {
    page = viewer::page_html(scenario, plan, world, po);
  } catch (const viewer::PlanMismatch& e) {
    throw BadInput(e.what());
  }
  write_output(file, page);
  return page.size();
#else
  (void)scenario, (void)plan, (void)world, (void)options;
  throw BadInput(fmt::format("cannot write '{}': this ltlmp was built without the plan viewer "
                             "(-DLTLMP_BUILD_VIEWER=OFF; docs/viewer.md)",
                             file));
#endif
}

std::size_t write_map_html(const std::string& file, const scene::Scenario& scenario, const motion::World& world,
                           const motion::ReachMap& map) {
#if LTLMP_HAVE_VIEWER
  std::string page;
  try {
    page = viewer::reach_map_html(scenario, world, map);
  } catch (const viewer::PlanMismatch& e) {
    throw BadInput(e.what());
  }
  write_output(file, page);
  return page.size();
#else
  (void)scenario, (void)world, (void)map;
  throw BadInput(fmt::format("cannot write '{}': this ltlmp was built without the plan viewer "
                             "(-DLTLMP_BUILD_VIEWER=OFF; docs/viewer.md)",
                             file));
#endif
}

}  // namespace ltlmp::cli
