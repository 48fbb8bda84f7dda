// Scenario.reach: reachability that says why, the records of `ltlmp reach
// --format json` (motion::reach_json: the same keys and values) as Python
// dicts (docs/python.md "Reachability").
#include <fmt/core.h>

#include <ltlmp/motion/reach.hpp>
#include <ltlmp/motion/world.hpp>

#include "common.hpp"

namespace ltlmp::python {

py::list scenario_reach(const ScenarioHandle& h, const std::optional<std::string>& location,
                        const std::optional<std::string>& object, const std::vector<std::string>& package_path) {
  motion::LoadOptions lo;
  lo.compute_images = false;  // reach() computes them itself, saying why
  for (const auto& d : package_path) lo.package_paths.emplace_back(d);
  if (!h.scenario->has_geometry()) load_world_for(h, lo);  // raises GeometryError with the message
  std::shared_ptr<const motion::World> world;
  {
    py::gil_scoped_release release;
    world = load_world_for(h, lo);
  }
  auto names_of = [](const auto& items) {
    std::string out;
    for (const auto& i : items) out += (out.empty() ? "" : ", ") + i.name;
    return out;
  };
  motion::ReachOptions ro;
  if (location) {
    ro.location = world->location_index(*location);
    if (!ro.location)
      raise(exceptions().scenario_error, fmt::format("location='{}': not a location of {} (locations: {})", *location,
                                                     h.source(), names_of(world->locations)));
  }
  if (object) {
    ro.object = world->object_index(*object);
    if (!ro.object)
      raise(exceptions().scenario_error, fmt::format("object='{}': not an object of {} (objects: {})", *object,
                                                     h.source(), names_of(world->objects)));
  }
  std::string text;
  {
    py::gil_scoped_release release;
    text = motion::reach_json(*world, motion::reach(*world, ro));
  }
  // The CLI's JSON, parsed: the same keys and values as `ltlmp reach --format json`.
  return py::module_::import("json").attr("loads")(text);
}

}  // namespace ltlmp::python
