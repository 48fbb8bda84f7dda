// ltlmp reach: reachability that says why (contracts §3, docs/reach.md):
// for every location x object x grasp of a scene, whether it has a
// pre-image, and otherwise the first cause that kills it — no IK solution,
// only outside the joint limits, self-collision, collision, the approach or
// lift line blocked, too wide for the fingers. Exit 0 with the report, 2 on
// bad input (an unknown location or object names the valid ones).
#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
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

// One record as JSON (Python's Scenario.reach() returns the same keys).
nlohmann::json reach_json(const motion::World& world, const motion::ReachRecord& r) {
  const motion::World& w = world.arms.empty() ? world : *world.arms.at(r.arm);
  const motion::Grasp& g = w.objects.at(r.object).grasps.at(r.grasp);
  nlohmann::json j{{"location", w.locations.at(r.location).name},
                   {"object", w.objects.at(r.object).name},
                   {"grasp", g.name},
                   {"kind", motion::to_string(g.kind)},
                   {"reachable", r.cause == motion::ReachCause::none},
                   {"cause", r.cause == motion::ReachCause::none ? nlohmann::json(nullptr)
                                                                 : nlohmann::json(motion::to_string(r.cause))},
                   {"images", r.images},
                   {"candidates", r.candidates},
                   {"yaw", r.yaw},
                   {"approach", {r.approach.x(), r.approach.y(), r.approach.z()}},
                   {"text", motion::describe(w, r)}};
  if (!w.arm_name.empty()) j["arm"] = w.arm_name;
  using C = motion::ReachCause;
  switch (r.cause) {
    case C::too_wide:
      j["width"] = r.width;
      j["opening"] = r.opening;
      break;
    case C::ik:
      if (std::isfinite(r.position_error)) {
        j["position_error"] = r.position_error;
        j["orientation_error"] = r.orientation_error;
      }
      break;
    case C::joint_limits: {
      auto& ls = j["limits"] = nlohmann::json::array();
      for (const auto& l : r.limits)
        ls.push_back({{"joint", l.joint}, {"value", l.value}, {"lower", l.lower}, {"upper", l.upper}});
      break;
    }
    case C::self_collision:
    case C::collision: j["contact"] = {r.first, r.second}; break;
    case C::approach_line:
    case C::lift_line:
      j["fraction"] = r.fraction;
      j["how"] = r.how;
      if (!r.first.empty()) j["contact"] = {r.first, r.second};
      break;
    case C::none: break;
  }
  return j;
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
      nlohmann::json out = nlohmann::json::array();
      for (const auto& r : records) out.push_back(reach_json(*world, r));
      fmt::print("{}\n", out.dump(2));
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
