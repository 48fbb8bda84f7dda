#pragma once
// Independent validation of a plan file (contracts §2, §5) against a
// scenario, as `ltlmp validate` runs it (docs/validate.md).
//
// Task level: the steps form a path of the manipulation abstraction from the
// scenario's initial node (the six rules of thesis Fig. 4.2, re-implemented
// here from the step fields, not by asking the abstraction), the cost is the
// initial-weight cost, and the plan's word satisfies the formula, decided by
// a direct evaluator of the formula on the finite word (the strong
// finite-trace reading for co-safe formulas: the word is an informative good
// prefix) and cross-checked against the formula's DFA.
// Motion level (when the plan has motions and a World is given): joint
// names, segment coverage, configuration sizes, limits, endpoints at the
// pre-/post-images of GRASP and PLACE, and collision freedom of every
// waypoint and every edge interpolated at a resolution.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::planner {

struct ValidateOptions {
  double resolution = 0.01;           // rad: largest joint step when checking a path edge
  double endpoint_tolerance = 1e-6;   // rad: motion endpoints vs. pre-/post-images
  double limit_tolerance = 1e-9;      // rad: slack on joint limits
  // The nearest approach of the robot (and the held object) to obstacles and
  // resting objects is measured at every checked sample, up to this far (m).
  double clearance_horizon = 0.05;
  // When set: a sample nearer than this (m) to an obstacle or resting object
  // is a problem (collisions always are).
  std::optional<double> min_clearance;
};

// Where a plan's motions come nearest to an obstacle or resting object.
struct ClearanceReport {
  double distance = 0.0;          // m, exact shapes
  std::size_t motion = 0;
  std::string where;              // "waypoint 3", "edge 2 -> 3 at 0.412 of the way"
  std::string first, second;      // "robot:<link>" / "held:<object>", "obstacle:<name>" / "object:<name>"
};

struct Problem {
  enum class Kind { Plan, Step, Motion, Internal };
  Kind kind = Kind::Plan;
  std::optional<std::size_t> index;   // the step or motion index (Step, Motion)
  std::string message;                // what is wrong, without the location prefix
  // "step 7: PLACE at L3 onto an occupied location (snack is there)",
  // "motion 0: waypoint 3 in collision (robot:x with obstacle:table)", "plan: ...".
  std::string text() const;
};

struct ValidationReport {
  std::vector<Problem> problems;
  std::size_t steps = 0;
  std::size_t motions = 0;
  bool motions_checked = false;       // false: task level only
  // The nearest approach over all checked samples; none when nothing came
  // within ValidateOptions::clearance_horizon (or no motions were checked).
  std::optional<ClearanceReport> clearance;
  bool valid() const noexcept { return problems.empty(); }
  // Every problem's text(), in order.
  std::vector<std::string> lines() const;
};

// world == nullptr: task level only (the plan's motions, if any, are not
// looked at). The world must belong to the same scenario (objects and
// locations are matched by name).
ValidationReport validate(const scene::Scenario& scenario, const PlanFile& plan,
                          const motion::World* world = nullptr, const ValidateOptions& options = {});

// The parts, for callers that want one level only; validate() runs both.
void validate_task(const scene::Scenario& scenario, const PlanFile& plan, ValidationReport& report);
void validate_motions(const scene::Scenario& scenario, const PlanFile& plan, const motion::World& world,
                      const ValidateOptions& options, ValidationReport& report);
// Several arms (World::arms; validate_motions calls it for such a world or
// plan): the motions replayed one at a time in their order, each arm from
// its home through the post-images its GRASPs, PLACEs and handoffs leave it
// at, every motion checked with the other arms where the replay has them.
void validate_arm_motions(const scene::Scenario& scenario, const PlanFile& plan, const motion::World& world,
                          const ValidateOptions& options, ValidationReport& report);

}  // namespace ltlmp::planner
