// ltlmp scene init: a scenario for a robot description that `ltlmp plan`
// solves as written (contracts §3, docs/scene-init.md). Exit 0 with the file
// written, 2 on bad input (a description with no arm, a group that is not
// one, no table or locations the arm reaches: each message says which).
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <memory>
#include <sstream>

#include <ltlmp/motion/errors.hpp>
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
};

std::vector<double> table_numbers(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  for (std::string part; std::getline(ss, part, ',');) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(part, &used));
      if (used != part.size()) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      throw BadInput(fmt::format("--table {}: expected W,D,H in metres (width, depth, height of its top)", text));
    }
  }
  if (v.size() != 3) throw BadInput(fmt::format("--table {}: expected three numbers W,D,H", text));
  return v;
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
  return [opt]() -> int {
    sceneinit::Options o;
    o.urdf = opt->urdf;
    if (!opt->srdf.empty()) o.srdf = opt->srdf;
    o.groups = opt->groups;
    for (const auto& p : opt->package_paths) o.package_paths.emplace_back(p);
    if (!opt->base_link.empty()) o.base_link = opt->base_link;
    if (!opt->tool_link.empty()) o.tool_link = opt->tool_link;
    if (o.base_link && !o.tool_link) throw BadInput("--base-link needs --tool-link");
    if (!opt->table.empty()) {
      const auto t = table_numbers(opt->table);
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

const Registration reg{"scene", "scenes for a robot: `scene init` writes one that plans as written", setup};

}  // namespace
}  // namespace ltlmp::cli::cmd_scene
