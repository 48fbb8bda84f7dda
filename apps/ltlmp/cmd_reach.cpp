// ltlmp reach: reachability that says why (contracts §3, docs/reach.md):
// for every location x object x grasp of a scene, whether it has a
// pre-image, and otherwise the first cause that kills it — no IK solution,
// only outside the joint limits, self-collision, collision, the approach or
// lift line blocked, too wide for the fingers. Exit 0 with the report, 2 on
// bad input (an unknown location or object names the valid ones).
//
// --html MAP.html also writes the reachability map of the scene's supporting
// surfaces (motion/reach_map.hpp, docs/viewer.md "The reachability map"):
// the records above are printed as without it, then the page is written.
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <cstdio>
#include <map>
#include <memory>

#include <ltlmp/motion/errors.hpp>
#include <ltlmp/motion/reach.hpp>
#include <ltlmp/motion/reach_map.hpp>
#include <ltlmp/motion/world.hpp>
#include <ltlmp/scene/load.hpp>

#include "command.hpp"
#include "html_output.hpp"
#include "output.hpp"

// Its own namespace: unity batches (LTLMP_UNITY) put commands in one file.
namespace ltlmp::cli::cmd_reach {
namespace {

struct Options {
  std::string scenario, location, object, format = "text";
  std::vector<std::string> package_paths;
  std::string html, map_object;
  double map_spacing = 0.05;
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
  app.add_option("--html", opt->html,
                 "also write the reachability map of the supporting surfaces as a viewer page (docs/viewer.md)");
  app.add_option("--map-spacing", opt->map_spacing,
                 "m between the map's grid points (default 0.05; coarser where a surface would have over 400)");
  app.add_option("--map-object", opt->map_object, "the map's probe object (default: the scene's first)");
  return [opt]() -> int {
    if (!(opt->map_spacing >= 0.005) || !std::isfinite(opt->map_spacing))
      throw BadInput(fmt::format("--map-spacing {}: must be at least 0.005 m", opt->map_spacing));
    if (!opt->html.empty() && !LTLMP_HAVE_VIEWER)
      throw BadInput(fmt::format("cannot write '{}': this ltlmp was built without the plan viewer "
                                 "(-DLTLMP_BUILD_VIEWER=OFF; docs/viewer.md)",
                                 opt->html));
    check_outputs({{"--html", opt->html}});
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
    motion::ReachMapOptions mo;
    mo.spacing = opt->map_spacing;
    if (!opt->map_object.empty()) {
      mo.object = world->object_index(opt->map_object);
      if (!mo.object)
        throw BadInput(fmt::format("--map-object {}: not an object of {} (objects: {})", opt->map_object,
                                   opt->scenario, names_of(world->objects)));
    }
    if (!opt->html.empty() && world->objects.empty())
      throw BadInput(opt->scenario + ": no objects: the reachability map needs one to probe with");
    // The map page after the records: on stdout in text, on stderr with
    // --format json (stdout stays one JSON array).
    auto write_map = [&](std::FILE* to) {
      if (opt->html.empty()) return;
      const auto map = motion::reach_map(*world, mo);
      const std::size_t bytes = write_map_html(opt->html, *loaded.scenario, *world, map);
      std::map<std::string, std::size_t> classes;
      for (const auto& p : map.points) ++classes[motion::map_class(p)];
      std::string skipped;
      for (const auto& sf : map.skipped)
        skipped += fmt::format("; left out {}: the robot stands on it, none of {} probed points reachable", sf.name,
                               sf.probed);
      fmt::print(to, "reach map: wrote {} ({} points on {} surface{} for {}: {} both, {} top only, {} side only, {} neither{}; "
                 "{:.1f} s, {:.1f} KiB)\n",
                 opt->html, map.points.size(), map.surfaces.size(), map.surfaces.size() == 1 ? "" : "s",
                 world->objects[map.object].name, classes["both"], classes["top"], classes["side"], classes["neither"],
                 skipped, map.seconds, static_cast<double>(bytes) / 1024);
    };
    const auto records = motion::reach(*world, ro);
    if (opt->format == "json") {
      // The keys of motion::reach_json (Python's Scenario.reach() returns the same).
      fmt::print("{}\n", motion::reach_json(*world, records, 2));
      std::fflush(stdout);
      write_map(stderr);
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
    write_map(stdout);
    return kExitOk;
  };
}

const Registration reg{"reach", "for every location x object x grasp: reachable, or the first cause that kills it",
                       setup};

}  // namespace
}  // namespace ltlmp::cli::cmd_reach
