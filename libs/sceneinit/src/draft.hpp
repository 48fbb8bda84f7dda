#pragma once
// Internal: the scenario scene init builds, step by step, as data; written
// as YAML (write.cpp) and loaded back as a motion::World at every step
// (load_draft), so that what is measured is what `ltlmp plan` will load.
#include <Eigen/Geometry>
#include <filesystem>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <ltlmp/motion/effector.hpp>
#include <ltlmp/motion/world.hpp>
#include <ltlmp/sceneinit/scene_init.hpp>

namespace ltlmp::sceneinit::detail {

// One arm's geometry.robot keys.
struct ArmKeys {
  std::string name;   // two arms: robot.arms[].name
  std::string group;  // an SRDF group, or empty (base_link/tool_link below)
  std::string base_link, tool_link;
  Eigen::Isometry3d tool_offset = Eigen::Isometry3d::Identity();
  std::vector<std::vector<std::string>> fingers;  // empty: no fingers model
  std::vector<std::string> gripper_links;
  std::string state;                    // SRDF group_state for the home, or empty
  std::vector<double> home;             // explicit home (chosen after the table), or empty
  std::map<std::string, double> fixed;  // joints frozen (trunk joints, the other arm tucked)
  std::optional<Eigen::Vector2d> approach_from;  // side grasps point away from here (the shoulder)
  std::vector<std::pair<std::string, std::string>> disable;  // link pairs never checked (found as the Setup Assistant does)
  motion::ArmFound found;
};

struct Box {
  std::string name, comment;
  Eigen::Vector3d size = Eigen::Vector3d::Zero(), xyz = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  std::optional<double> padding;
};

struct Spot {
  std::string name, comment;
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  std::vector<std::string> labels;
};

struct Thing {
  std::string name, at;
  bool cylinder = true;
  double width = 0.05, depth = 0.05, height = 0.1;  // cylinder: width = diameter
  std::optional<double> grasp_height;  // side grasps this high above its bottom (the effector clear of the table)
};

struct Draft {
  std::string name;
  std::vector<std::string> header;  // comment lines at the top
  std::filesystem::path urdf;
  std::optional<std::filesystem::path> srdf;
  std::vector<std::pair<std::string, std::filesystem::path>> packages;  // package:// NAME -> folder
  std::vector<ArmKeys> arms;
  std::map<std::string, double> shared_fixed;  // frozen joints of the robot (both arms)
  bool surface = false;  // grasps hold what the tool's front face touches
  std::optional<double> top_depth;  // grasps from above hold this far below an object's top
  double top_step_deg = 30.0;       // between grasps from above of a round object
  // A probe's quicker IK (fewer restarts, fewer pre-images kept per grasp).
  std::optional<int> restarts;
  std::optional<int> max_solutions;
  double padding = 0.01;
  std::vector<Box> obstacles;
  std::vector<Spot> locations;
  std::vector<Thing> objects;
  std::vector<std::pair<std::string, std::string>> tasks;  // name, formula
  // Two arms: the location graph (intermediate nodes, edges), each arm's
  // reach and the handoff site.
  std::vector<std::string> intermediate;
  std::vector<std::pair<std::string, std::string>> edges;
  std::vector<std::vector<std::string>> reach;  // per arm
  std::optional<Eigen::Vector3d> handoff;       // node "H"
  std::vector<std::string> notes;               // what was found and chosen
};

// The arm's world: sampled configurations of its chain, collision-free in
// the robot's own company, with where the tool is then.
struct Sample {
  motion::Configuration q;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  // tool point
  Eigen::Vector3d a = Eigen::Vector3d::UnitZ(); // approach axis (tool z)
};
[[nodiscard]] std::vector<Sample> sample_workspace(const motion::World& w, std::size_t n, std::uint64_t seed);

// The lowest point of the robot's geometry at q (z), and of its static part.
struct Extent {
  double lowest = 0.0, static_lowest = 0.0, static_highest = 0.0;
};
[[nodiscard]] Extent robot_extent(const motion::World& w);

// Where the table goes (workspace.cpp): its top's height, its box, whether
// the robot stands on it, and the floor under a robot that stands beside it.
struct Table {
  double top = 0.0;
  Box box;
  std::optional<Box> floor;
  bool mounted = false;
  double yaw = 0.0;                // of the table's depth axis: the direction away from the robot
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double width = 0.0, depth = 0.0;  // along its width (side to side) and depth
  std::string text;                 // one line: where it is
};
// The likeliest placements (a few heights, and the table a small arm stands
// on): scene init probes each with IK and keeps the one that reaches most.
[[nodiscard]] std::vector<Table> table_candidates(const std::vector<const motion::World*>& arms,
                                                  const std::vector<std::vector<Sample>>& samples, const Options& o);

// The scenario as YAML with comments; paths relative to `dir`.
[[nodiscard]] std::string write_yaml(const Draft& d, const std::filesystem::path& dir);

// The draft loaded as `ltlmp plan` would load it (from its YAML text, as if
// it were the output file), with or without the pre-images.
[[nodiscard]] std::shared_ptr<const motion::World> load_draft(const Draft& d, const Options& o, bool images);

}  // namespace ltlmp::sceneinit::detail
