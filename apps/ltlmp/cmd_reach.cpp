// ltlmp reach: reachability that says why (contracts §3, docs/reach.md):
// for every location x object x grasp of a scene, whether it has a
// pre-image, and otherwise the first cause that kills it — no IK solution,
// only outside the joint limits, self-collision, collision, the approach or
// lift line blocked, too wide for the fingers. Exit 0 with the report, 2 on
// bad input (an unknown location or object names the valid ones).
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <map>
#include <memory>

#include <ltlmp/motion/errors.hpp>
#include <ltlmp/motion/reach.hpp>
#include <ltlmp/motion/world.hpp>
#include <ltlmp/scene/load.hpp>

#include "command.hpp"

namespace ltlmp::cli {
namespace {

struct Options {
  std::string scenario, location, object, format = "text";
  std::vector<std::string> package_paths;
};

std::string names_of(const auto& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ", ") + i.name;
  return out;
}

Runner setup(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  app.add_option("scenario", opt->scenario, "scenario file with geometry (YAML, docs/geometry.md)")->required();
  app.add_option("--location", opt->location, "only this location");
  app.add_option("--object", opt->object, "only this object");
  app.add_option("--package-path", opt->package_paths,
                 "folder holding ROS packages, for package:// URIs in robot descriptions (repeatable)");
  app.add_option("--format", opt->format, "text (one line per grasp, then a summary) or json (one array)")
      ->check(CLI::IsMember({"text", "json"}));
  return [opt]() -> int {
    auto loaded = scene::load_scenario_file(opt->scenario);
    if (!loaded) throw BadInput(loaded.error);
    if (!loaded.scenario->has_geometry())
      throw BadInput(opt->scenario + ": no geometry: key (reachability needs the robot and the scene's poses)");
    std::shared_ptr<const motion::World> world;
    try {
      motion::LoadOptions lo;
      lo.compute_images = false;  // reach() computes them itself, saying why
      for (const auto& d : opt->package_paths) lo.package_paths.emplace_back(d);
      world = motion::load_world(opt->scenario, lo);
    } catch (const motion::GeometryError& e) {
      throw BadInput(e.what());
    }
    for (const auto& w : world->warnings) fmt::print(stderr, "ltlmp reach: warning: {}\n", w);
    motion::ReachOptions ro;
    if (!opt->location.empty()) {
      ro.location = world->location_index(opt->location);
      if (!ro.location)
        throw BadInput(fmt::format("--location {}: not a location of {} (locations: {})", opt->location,
                                   opt->scenario, names_of(world->locations)));
    }
    if (!opt->object.empty()) {
      ro.object = world->object_index(opt->object);
      if (!ro.object)
        throw BadInput(fmt::format("--object {}: not an object of {} (objects: {})", opt->object, opt->scenario,
                                   names_of(world->objects)));
    }
    const auto records = motion::reach(*world, ro);
    if (opt->format == "json") {
      // The keys of motion::reach_json (Python's Scenario.reach() returns the same).
      fmt::print("{}\n", motion::reach_json(*world, records, 2));
      return kExitOk;
    }
    std::map<std::string, std::size_t> causes;
    std::size_t reachable = 0;
    for (const auto& r : records) {
      const motion::World& w = world->arms.empty() ? *world : *world->arms.at(r.arm);
      fmt::print("{}\n", motion::describe(w, r));
      if (r.cause == motion::ReachCause::none) ++reachable;
      else ++causes[motion::to_string(r.cause)];
    }
    std::string why;
    for (const auto& [c, n] : causes) why += fmt::format("{}{} {}", why.empty() ? "" : ", ", c, n);
    fmt::print("{} of {} grasps reachable{}{}\n", reachable, records.size(), why.empty() ? "" : "; not: ", why);
    return kExitOk;
  };
}

const Registration reg{"reach", "for every location x object x grasp: reachable, or the first cause that kills it",
                       setup};

}  // namespace
}  // namespace ltlmp::cli
