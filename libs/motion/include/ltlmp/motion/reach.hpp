#pragma once
// Reachability that says why (docs/reach.md, `ltlmp reach`): for every
// location x object x grasp, whether it has a pre-image, and otherwise the
// first cause that kills it — as MoveIt Task Constructor's stages keep a
// comment on every candidate they reject. The same checks, in the same
// order, as the pre-images of load_world (compute_images): a record with no
// cause is a grasp the planner has images for.
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ltlmp/motion/grasps.hpp"

namespace ltlmp::motion {

class World;

// In the order the checks run: a candidate killed later got further.
enum class ReachCause {
  none,            // reachable: pre-images kept
  too_wide,        // the object is wider (across the closing axis) than the fingers open
  ik,              // no IK solution for the pre-grasp pose, even outside the joint limits
  joint_limits,    // a solution exists only outside the joint limits
  self_collision,  // every solution has the robot touch itself
  collision,       // every solution has a link touch an obstacle or the object
  approach_line,   // the straight approach to the grasp is blocked, or the arm cannot follow it
  lift_line,       // the lift (or the lifted post-image, with the padding) is blocked
};
[[nodiscard]] const char* to_string(ReachCause c);

struct ReachRecord {
  std::size_t location = 0, object = 0, grasp = 0;  // indices (World::locations, objects, ObjectModel::grasps)
  std::size_t arm = 0;                               // World::arms index (0 for one arm)
  ReachCause cause = ReachCause::none;
  std::size_t images = 0;      // pre-images kept (cause none)
  std::size_t candidates = 0;  // candidates (turns of the grasp) tried
  // The candidate that got furthest (for a reachable grasp: its first kept one).
  double yaw = 0.0;
  Eigen::Vector3d approach = Eigen::Vector3d::Zero();
  // ik: the pose error of the closest descent.
  double position_error = 0.0, orientation_error = 0.0;
  // joint_limits: the joints a solution without limits puts outside them:
  // name, value, lower, upper.
  struct Limit {
    std::string joint;
    double value = 0.0, lower = 0.0, upper = 0.0;
  };
  std::vector<Limit> limits;
  // self_collision, collision, approach_line, lift_line: the contact
  // ("robot:<link>", "held:<object>", "obstacle:<name>", "object:<name>").
  std::string first, second;
  // approach_line, lift_line: where along the line it failed (0 its start,
  // 1 its end) and how: "blocked" (a contact), "no IK" or "a joint jumps"
  // (the arm cannot follow the straight line), "padding" (the lifted
  // post-image is closer than the padding to something).
  double fraction = 0.0;
  std::string how;
  double width = 0.0, opening = 0.0;  // too_wide: the object's width and the widest opening
};

// One line: "T1 can top: ik (closest pose 0.042 m, 0.31 rad off)".
[[nodiscard]] std::string describe(const World& w, const ReachRecord& r);

struct ReachOptions {
  std::optional<std::size_t> location, object;  // only these
};

// Every record of `world` (each arm's, for several arms), location by
// location, object by object, grasp by grasp. Computes IK as load_world
// does (the world may be loaded with LoadOptions::compute_images = false).
[[nodiscard]] std::vector<ReachRecord> reach(const World& world, const ReachOptions& options = {});

// The records as a JSON array, one object per record with the keys
// `ltlmp reach --format json` prints (and Python's Scenario.reach()
// returns the same): location, object, grasp, kind, reachable, cause (null
// when reachable), images, candidates, yaw, approach, text, arm (several
// arms), and per cause width/opening, position_error/orientation_error,
// limits [{joint, value, lower, upper}], contact [a, b], fraction/how.
// indent < 0: one line; else nlohmann's dump(indent).
[[nodiscard]] std::string reach_json(const World& world, const std::vector<ReachRecord>& records, int indent = -1);

// What killed most of `records` (reachable ones left out), and the record
// that got furthest: what load_world names for a location no object can be
// grasped at. Nothing when every record is reachable.
// Ties go to the cause further along the checks: it says more about the
// location (the arm got that far) than one an earlier check stopped.
struct ReachSummary {
  ReachCause cause = ReachCause::none;  // the most frequent cause
  std::size_t count = 0, failed = 0;    // records with it, records with any cause
  const ReachRecord* nearest = nullptr; // the one whose candidate got furthest
  // Every cause met with its count, most frequent first (cause, count above
  // is the first of these).
  std::vector<std::pair<ReachCause, std::size_t>> causes;
};
[[nodiscard]] std::optional<ReachSummary> dominant_cause(const std::vector<ReachRecord>& records);

}  // namespace ltlmp::motion
