#pragma once
// The plan file of contracts §5 (docs/plan-format.md), as written by
// `ltlmp task-plan --json` and `ltlmp plan --json` and read by
// `ltlmp validate`. Names, not indices: a plan file stands on its own and is
// checked against a scenario by name.

#include <cstdint>
#include <filesystem>
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ltlmp::planner {

// One arm's part of a step of the multi-arm abstraction (docs/plan-format.md).
struct PlanArm {
  std::string name;
  std::string action;
  std::string ee;
  std::optional<std::string> holding;
  friend bool operator==(const PlanArm&, const PlanArm&) = default;
};

struct PlanStep {
  std::string action;                                       // MOVE, GRASP, HOLD, PLACE
  std::string ee;                                           // end-effector node
  std::optional<std::string> holding;                       // object in the gripper
  std::vector<std::pair<std::string, std::string>> objects; // object -> location or "gripper", scenario order
  std::uint32_t dfa_state = 0;
  // Several arms: the arm that acted to reach this step (action, ee and
  // holding are its), and every arm's part; empty for one arm.
  std::string arm;
  std::vector<PlanArm> arms;
  // Several arms: when the step happens with the arms acting at once (the
  // guide's schedule, docs/plan-format.md "Makespan"); written when set.
  std::optional<double> start = std::nullopt, end = std::nullopt;
  friend bool operator==(const PlanStep&, const PlanStep&) = default;
};

// One run of MOVE/HOLD steps (a segment, thesis Sec. 4.2.2) and its joint path
// from the post-image after step first_step - 1 (or the robot's start) to the
// pre-image of step last_step + 1's GRASP or PLACE.
//
// Several arms (docs/plan-format.md "Motions of several arms"): the motion
// of arm `arm` (its joints: PlanFile::arm_joints) before its next GRASP,
// PLACE or handoff at step last_step + 1, from its start (first_step 0) or
// the post-image of its previous one; first_step is the step right after
// that controller (a GRASP/PLACE step + 1, a handoff step itself). Motions
// run one at a time in the order listed, the other arms standing still.
// How the GRASP or PLACE a motion leads to holds its object
// (docs/plan-format.md "Grasps"): the object's grasp (motion::Grasp), its
// kind, and the world yaw and approach direction of the pre-image's
// candidate.
struct PlanGrasp {
  std::string name;  // "side", "side-y", "top", "top-x", "side+u", ...
  std::string kind;  // "side" or "top"
  double yaw = 0.0;  // rad: of the approach (side) or of the closing axis (top)
  std::array<double, 3> approach{0.0, 0.0, 0.0};  // unit, world: the way the tool moves to grasp
  friend bool operator==(const PlanGrasp&, const PlanGrasp&) = default;
};

struct PlanMotion {
  std::size_t first_step = 0, last_step = 0;
  std::optional<std::string> holding;
  std::vector<std::vector<double>> path;
  std::string arm = {};  // several arms: the arm that moves; empty for one arm
  // Several arms: runs at once with the motion before it (another arm's),
  // waypoint for waypoint (both paths have as many waypoints); the two
  // GRASPs/PLACEs follow in step order.
  bool with_previous = false;
  // The grasp of the GRASP/PLACE (or handoff) at step last_step + 1; none
  // in files written before grasps had kinds.
  std::optional<PlanGrasp> grasp = {};
  friend bool operator==(const PlanMotion&, const PlanMotion&) = default;
};

struct PlanStats {
  std::size_t dfa_states = 0;
  // "explicit" (dfa_state numbers are the minimal DFA's) or "lazy" (the
  // on-the-fly automaton's, in the order the search built its states).
  std::string automaton = "explicit";
  std::size_t product_nodes = 0;
  std::size_t expanded = 0;
  double task_time_s = 0;
  double motion_time_s = 0;
  std::size_t iterations = 0;
  // `plan` only: (location, object) pairs without a collision-free pre-image,
  // whose GRASP/PLACE the planner left out of the product. Written only when
  // there are any.
  std::vector<std::pair<std::string, std::string>> unreachable;
  // `task-plan` (and the Python task_plan): the search's own figures,
  // written when set (docs/plan-format.md, "Additions").
  std::optional<bool> optimal;                  // proven optimal under the initial weights
  std::optional<std::uint64_t> generated;       // successor edges produced
  std::optional<double> bytes_per_node;         // registry + per-state data, per stored node
  std::optional<std::uint64_t> peak_bytes;      // the search's tables at their largest
  std::optional<bool> symmetry;                 // ran on the symmetry quotient
  std::optional<std::uint64_t> left_out_objects;  // relevance: objects the search left where they stand
  // `plan` with relevance: left-out objects the motion planner found in the
  // way and the search took back in, in the order found (written when any).
  std::vector<std::string> readded_objects;
  std::optional<std::string> stopped_at;        // timeout/stopped: the budget reached
  std::optional<std::uint64_t> reachable_product_nodes;  // --product-size
  std::optional<double> makespan;               // several arms (or minimised): the guide's schedule with the arms at once
  std::optional<std::string> minimised;         // "makespan" when the search minimised it (--cost makespan)
  friend bool operator==(const PlanStats&, const PlanStats&) = default;
};

// Why a task is infeasible (status "infeasible"; docs/plan-format.md).
struct PlanExplanation {
  std::string text;                    // one line: the conjuncts and facts below in words
  // The smallest set of the formula's top-level conjuncts that is infeasible
  // on its own (1-minimal: dropping any one of them makes the rest feasible).
  std::vector<std::string> conjuncts;
  // `plan`: the facts of the geometry behind it, one per action the
  // geometry rules out and its cause, the arrangements of objects that do not
  // matter folded ("PLACE of snack at T is impossible while bottle rests at
  // F, snack is held, wherever cup and can rest (12 arrangements): ...").
  std::vector<std::string> facts;
  // False when a search of the minimisation ran out of budget: the set is
  // infeasible but may not be minimal.
  bool minimal = true;
  // `plan`: the root causes the text leads with: objects that rest where
  // every fact needs them gone and that cannot be moved ("bottle cannot be
  // moved from F: no grasp of it there has a pre-image (stats.unreachable)").
  // (Last, so that aggregate initialisations of the fields above still hold.)
  std::vector<std::string> causes;
  friend bool operator==(const PlanExplanation&, const PlanExplanation&) = default;
};

struct PlanFile {
  std::string status = "solved";        // solved, infeasible, timeout
  std::string formula;
  std::string semantics = "cosafe";
  std::string abstraction = "manipulation";
  std::optional<std::string> search;    // the strategy's name (task-plan writes it)
  std::optional<double> cost;           // under the thesis' initial weights
  std::vector<PlanStep> steps;          // the guide, initial node first
  PlanStats stats;
  // `plan` only: the safety padding (m) the motions were planned with
  // (World::padding). Absent in older files: read as 0 by validate and view,
  // whose pre-images must be the planner's.
  std::optional<double> padding;
  // `plan` only: how collisions were checked ("convex", "exact" or
  // "spheres"; absent: convex), so that validate and view compute the
  // planner's pre-images.
  std::optional<std::string> collision;
  std::optional<PlanExplanation> explanation;  // status infeasible: why
  std::vector<std::string> joints;      // `plan` only (several arms: every arm's, in arm order)
  // `plan` with several arms: each arm's name and joints (its motions' paths).
  std::vector<std::pair<std::string, std::vector<std::string>>> arm_joints = {};
  std::vector<PlanMotion> motions;      // `plan` only
  friend bool operator==(const PlanFile&, const PlanFile&) = default;
};

// Pretty-printed JSON (2-space indent), keys as in contracts §5.
std::string to_json(const PlanFile& plan);

struct PlanFileResult {
  std::optional<PlanFile> plan;
  std::string error;   // "FILE: key steps[3].action: ..." when plan is empty
  explicit operator bool() const noexcept { return plan.has_value(); }
};

PlanFileResult parse_plan(std::string_view json, std::string_view source = "<string>");
PlanFileResult read_plan_file(const std::filesystem::path& path);

}  // namespace ltlmp::planner
