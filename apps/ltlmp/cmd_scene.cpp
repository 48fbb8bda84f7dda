// ltlmp scene init: a scenario for a robot description that `ltlmp plan`
// solves as written (contracts §3, docs/scene-init.md). Exit 0 with the file
// written, 2 on bad input (a description with no arm, a group that is not
// one, no table or locations the arm reaches: each message says which).
// ltlmp scene scan: what simulated depth cameras see of a scene's
// obstacles, written as a PLY point cloud (docs/point-clouds.md).
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <memory>
#include <sstream>

#include <ltlmp/motion/depth_camera.hpp>
#include <ltlmp/motion/errors.hpp>
#include <ltlmp/motion/point_cloud.hpp>
#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/output_file.hpp>
#include <ltlmp/sceneinit/scene_init.hpp>

#include "command.hpp"

// Its own namespace: unity batches (LTLMP_UNITY) put commands in one file.
namespace ltlmp::cli::cmd_scene {
namespace {

struct Options {
  std::string urdf, srdf, output, table, base_link, tool_link, name;
  std::vector<std::string> groups, package_paths;
  std::size_t objects = 3;
  std::uint64_t seed = 1;
  bool quiet = false;
  // scan
  std::string scene, scan_output;
  std::vector<std::string> cameras, look_ats, scan_packages, scan_obstacles;
  int width = 320, height = 240;
  double fov = 60.0, noise = 0.0, max_range = 5.0;
};

// "A,B,C": three numbers, or BadInput saying what `option` expects (`what`,
// e.g. "X,Y,Z in metres").
std::vector<double> three_numbers(const std::string& option, const std::string& text, const std::string& what) {
  std::vector<double> v;
  std::stringstream ss(text);
  for (std::string part; std::getline(ss, part, ',');) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(part, &used));
      if (used != part.size()) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      throw BadInput(fmt::format("{} {}: expected {}", option, text, what));
    }
  }
  if (v.size() != 3) throw BadInput(fmt::format("{} {}: expected three numbers {}", option, text, what));
  return v;
}

Eigen::Vector3d point(const std::string& option, const std::string& text) {
  const auto v = three_numbers(option, text, "X,Y,Z in metres");
  return {v[0], v[1], v[2]};
}

int run_scan(const Options& opt) {
  if (opt.cameras.empty()) throw BadInput("scan: give at least one --camera X,Y,Z with its --look-at X,Y,Z");
  if (opt.look_ats.size() != opt.cameras.size())
    throw BadInput(fmt::format("scan: {} --camera and {} --look-at: give one --look-at per camera", opt.cameras.size(),
                               opt.look_ats.size()));
  if (const auto why = planner::check_writable(opt.scan_output); !why.empty())
    throw BadInput("scan: -o " + opt.scan_output + ": " + why);
  motion::LoadOptions lo;
  lo.compute_images = false;
  lo.check_home = false;
  for (const auto& p : opt.scan_packages) lo.package_paths.emplace_back(p);
  std::shared_ptr<const motion::World> w;
  try {
    w = motion::load_world(opt.scene, lo);
  } catch (const motion::GeometryError& e) {
    throw BadInput(std::string("scan: ") + e.what());
  }
  std::vector<motion::Obstacle> seen_obstacles;
  for (const auto& name : opt.scan_obstacles) {
    auto it = std::find_if(w->obstacles.begin(), w->obstacles.end(), [&](const auto& o) { return o.name == name; });
    if (it == w->obstacles.end()) throw BadInput("scan: --obstacle " + name + ": " + opt.scene + " has no such obstacle");
    seen_obstacles.push_back(*it);
  }
  if (opt.scan_obstacles.empty()) seen_obstacles = w->obstacles;
  if (seen_obstacles.empty()) throw BadInput("scan: " + opt.scene + " has no obstacles to scan");
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < opt.cameras.size(); ++i) {
    motion::DepthCamera cam;
    cam.position = point("--camera", opt.cameras[i]);
    cam.look_at = point("--look-at", opt.look_ats[i]);
    cam.width = opt.width;
    cam.height = opt.height;
    cam.fov_deg = opt.fov;
    cam.noise = opt.noise;
    cam.max_range = opt.max_range;
    cam.seed = opt.seed + i;
    std::vector<Eigen::Vector3d> seen;
    try {
      seen = motion::depth_scan(seen_obstacles, cam);
    } catch (const std::invalid_argument& e) {
      throw BadInput(fmt::format("scan: camera {}: {}", i + 1, e.what()));
    }
    if (!opt.quiet) fmt::print(stderr, "ltlmp scene scan: camera {} sees {} points\n", i + 1, seen.size());
    points.insert(points.end(), seen.begin(), seen.end());
  }
  if (points.empty()) throw BadInput("scan: no camera sees any obstacle (check --camera, --look-at and --fov)");
  try {
    motion::write_ply(opt.scan_output, points);
  } catch (const motion::GeometryError& e) {
    throw BadInput(std::string("scan: ") + e.what());
  }
  if (!opt.quiet) fmt::print(stderr, "ltlmp scene scan: wrote {} points to {}\n", points.size(), opt.scan_output);
  return kExitOk;
}

Runner setup(CLI::App& app) {
  app.require_subcommand(1);
  CLI::App* init = app.add_subcommand("init", "write a scenario for a robot description that `ltlmp plan` solves as written");
  auto opt = std::make_shared<Options>();
  init->add_option("--urdf", opt->urdf, "robot description (URDF)")->required();
  init->add_option("--srdf", opt->srdf, "its MoveIt SRDF (groups, end effectors, states, disabled pairs), if it has one");
  init->add_option("--group", opt->groups,
                   "the arm: an SRDF group, or an arm found in the URDF (left, right, arm); twice for two arms");
  init->add_option("--package-path", opt->package_paths,
                   "folder holding ROS packages, for package:// URIs (repeatable; then ROS_PACKAGE_PATH)");
  init->add_option("--base-link", opt->base_link, "the chain's root, with --tool-link (no SRDF group)");
  init->add_option("--tool-link", opt->tool_link, "the chain's tip: the link the gripper hangs from");
  init->add_option("--table", opt->table, "W,D,H: the table's width, depth and top height above the floor (m)");
  init->add_option("--objects", opt->objects, "how many objects (at least 3; default 3)");
  init->add_option("--seed", opt->seed, "of the sampled arm configurations (default 1)");
  init->add_option("--name", opt->name, "the scenario's name (default: the robot's, with -table)");
  init->add_option("-o,--output", opt->output, "the scenario file to write")->required();
  init->add_flag("-q,--quiet", opt->quiet, "no notes on stderr");
  CLI::App* scan = app.add_subcommand("scan", "what simulated depth cameras see of a scene's obstacles, as a PLY point cloud");
  scan->add_option("scene", opt->scene, "scenario file with geometry")->required();
  scan->add_option("--camera", opt->cameras, "X,Y,Z: a camera's position in the world (repeatable, one per --look-at)")
      ->required();
  scan->add_option("--look-at", opt->look_ats, "X,Y,Z: where that camera looks")->required();
  scan->add_option("--width", opt->width, "pixels across (default 320)")->check(CLI::PositiveNumber);
  scan->add_option("--height", opt->height, "pixels down (default 240)")->check(CLI::PositiveNumber);
  scan->add_option("--fov", opt->fov, "horizontal field of view in degrees (default 60)");
  scan->add_option("--noise", opt->noise, "m of Gaussian noise along each ray (default 0)")->check(CLI::NonNegativeNumber);
  scan->add_option("--max-range", opt->max_range, "m: farther hits are not returned (default 5)")->check(CLI::PositiveNumber);
  scan->add_option("--seed", opt->seed, "of the noise (default 1)");
  scan->add_option("--package-path", opt->scan_packages, "folder holding ROS packages (repeatable)");
  scan->add_option("--obstacle", opt->scan_obstacles, "only this obstacle (repeatable; default: every one)");
  scan->add_option("-o,--output", opt->scan_output, "the PLY file to write")->required();
  scan->add_flag("-q,--quiet", opt->quiet, "no notes on stderr");
  return [opt, scan]() -> int {
    if (scan->parsed()) return run_scan(*opt);
    sceneinit::Options o;
    o.urdf = opt->urdf;
    if (!opt->srdf.empty()) o.srdf = opt->srdf;
    o.groups = opt->groups;
    for (const auto& p : opt->package_paths) o.package_paths.emplace_back(p);
    if (!opt->base_link.empty()) o.base_link = opt->base_link;
    if (!opt->tool_link.empty()) o.tool_link = opt->tool_link;
    if (o.base_link && !o.tool_link) throw BadInput("--base-link needs --tool-link");
    if (!opt->table.empty()) {
      const auto t = three_numbers("--table", opt->table, "W,D,H in metres (width, depth, height of its top)");
      o.table_width = t[0];
      o.table_depth = t[1];
      o.table_height = t[2];
    }
    o.objects = opt->objects;
    o.seed = opt->seed;
    o.output = opt->output;
    o.name = opt->name;
    if (!opt->quiet) o.note = [](const std::string& n) { fmt::print(stderr, "ltlmp scene init: {}\n", n); };
    if (const auto why = planner::check_writable(opt->output); !why.empty())
      throw BadInput("init: -o " + opt->output + ": " + why);
    sceneinit::Result r;
    try {
      r = sceneinit::scene_init(o);
    } catch (const motion::GeometryError& e) {
      throw BadInput(std::string("init: ") + e.what());
    }
    for (const auto& w : r.warnings) fmt::print(stderr, "ltlmp scene init: warning: {}\n", w);
    planner::write_file_whole(opt->output, r.yaml);
    if (!opt->quiet) fmt::print(stderr, "ltlmp scene init: wrote {}\n", opt->output);
    return kExitOk;
  };
}

const Registration reg{"scene",
                       "scenes for a robot: `scene init` writes one that plans as written, `scene scan` a point cloud "
                       "of one",
                       setup};

}  // namespace
}  // namespace ltlmp::cli::cmd_scene
