#pragma once
// `ltlmp scene init` (docs/scene-init.md): from a published robot
// description to a scenario that `ltlmp plan` solves as written. The arms
// and their grippers are found and measured (motion::find_arms), a table is
// placed where the arm reaches it from above and from the side (sampled
// configurations of the arm, its body kept clear), its surface sampled for
// locations at which every object can be grasped and placed with one grasp
// they share (the same checks as the planner's pre-images:
// motion::reach), objects sized to the measured opening, and tasks written:
// three deliveries in sequence and one that needs an object moved out of the
// way. Two arms get a region each, a shared middle and a handoff site.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <ltlmp/motion/effector.hpp>

namespace ltlmp::sceneinit {

struct Options {
  std::filesystem::path urdf;
  std::optional<std::filesystem::path> srdf;
  std::vector<std::string> groups;  // SRDF groups or arms found in the URDF; two: a two-arm scene
  std::vector<std::filesystem::path> package_paths;
  std::optional<std::string> base_link, tool_link;  // one chain, given (no SRDF group)
  // Table width (along the robot's side-to-side), depth and the height of
  // its top above the floor the robot stands on (m); none: chosen.
  std::optional<double> table_width, table_depth, table_height;
  std::size_t objects = 3;  // at least 3 (three sequenced deliveries)
  std::uint64_t seed = 1;   // of the configuration samples
  std::filesystem::path output;  // the scenario file it will be written to (relative paths are against its folder)
  std::string name;              // the scenario's name; empty: from the robot's
  // Called with each note as it is made (what was found and chosen).
  std::function<void(const std::string&)> note;
};

struct Result {
  std::string yaml;                // the scenario, with comments
  std::vector<std::string> notes;  // what was found and chosen, one line each (printed on stderr)
  std::vector<std::string> warnings;  // the description's, as load_world read them
};

// Throws motion::GeometryError (one line: what and why) when the
// description has no usable arm, or no table placement or set of locations
// works.
[[nodiscard]] Result scene_init(const Options& options);

// The robot alone, as scene_init drafts it before it places anything: the
// arms chosen as it chooses them (options.groups, or base_link/tool_link,
// else the one found, the right one of several), their geometry.robot keys
// as found and measured (the tool frame from the end effector, the fingers,
// the home state, trunk joints held still), and one location far below the
// robot, with no objects and no obstacles. Loaded with motion::load_world_string
// (source: options.output, against whose folder its paths are written; empty:
// the current folder) it is the robot by itself: Python's ltlmp.Robot.
// `state`: an SRDF group_state for the home instead of the one found. Throws
// motion::GeometryError as scene_init does (and for an unknown state).
struct RobotDraft {
  std::string yaml;                    // the scenario
  std::vector<motion::ArmFound> arms;  // the arms its geometry.robot has, as found
  std::vector<std::string> notes;      // what was found and chosen
};
[[nodiscard]] RobotDraft robot_draft(const Options& options, const std::string& state = {});

}  // namespace ltlmp::sceneinit
