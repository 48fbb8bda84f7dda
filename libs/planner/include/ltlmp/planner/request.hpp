#pragma once
// The planner's one front door (docs/planner.md, "One front door"): a
// PlanRequest holds everything a run of the synergistic planner depends on
// besides its scene and task -- the guide loop's options, the OMPL
// backend's and how the world is loaded -- with `ltlmp plan`'s defaults;
// plan_request() builds the backend, plans, and stamps the plan file with
// what `validate` and `view` need to replay it (padding, mesh check).
// `ltlmp plan`, Python's plan() and `ltlmp sweep run` all go through it, so
// one request gives one plan file whichever of them asks.
//
//   planner::PlanRequest rq;                    // ltlmp plan's defaults
//   rq.motion.seed = 1;
//   auto world = planner::load_plan_world("data/scenarios/baxter.yaml", rq.load);
//   auto task = planner::task_dfa(scenario, "baxter.yaml", "phi4", "", rq.options.semantics);
//   auto r = planner::plan_request(scenario, task, world, rq);

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <ltlmp/motion/backend.hpp>
#include <ltlmp/motion/ompl_backend.hpp>
#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/synergistic.hpp>
#include <ltlmp/planner/task_plan.hpp>
#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::planner {

struct PlanRequest {
  SynergisticOptions options;  // the guide loop: abstraction, search, budgets, relevance, arms at once
  motion::OmplOptions motion;  // the motion planner: planner, seed, motion-check resolution, reuse
  motion::LoadOptions load;    // the world: padding, mesh check, package paths
};

// A request the scenario cannot take. `option` names the request's field
// ("abstraction", "planner"), `value` its value and `why` the reason, so
// that each front end can name the option its own way (--planner X, planner='X').
class RequestError : public std::invalid_argument {
 public:
  RequestError(std::string option, std::string value, const std::string& why);
  std::string option, value, why;
};

// The world a scenario's plans are made in, loaded once: the runs of one
// scene in a sweep share it.
struct PlanWorld {
  std::shared_ptr<const motion::World> world;
  std::shared_ptr<const WorldGeometry> geometry;
  double load_s = 0;  // seconds the loading took (the images' inverse kinematics included)
  // What the user should hear before planning besides the world's own
  // warnings (world->warnings): each (location, object) pair without a
  // collision-free grasp (the planner leaves its GRASP/PLACE out of the
  // product), one line each.
  std::vector<std::string> notes;
};

// The abstraction `request` plans with on `scenario`: options.abstraction,
// or when empty the scene's default (multi when it declares robot.arms,
// else manipulation). Throws RequestError{"abstraction"} for an unknown
// name, a one-arm abstraction the scene cannot be represented in, or
// "multi" on a one-arm scene.
std::string request_abstraction(const scene::Scenario& scenario, const PlanRequest& request);

// Loads the world of `scenario_file` (scenario: the same file, read) with
// `load`. Throws RequestError{"geometry"} when the scenario has no
// `geometry:` key, motion::GeometryError for a bad one.
PlanWorld load_plan_world(const scene::Scenario& scenario, const std::filesystem::path& scenario_file,
                          const motion::LoadOptions& load);
// The same for a world loaded otherwise (Python's scenario dictionaries).
PlanWorld plan_world(std::shared_ptr<const motion::World> world, double load_s = 0);

// One run of the synergistic planner on the world. `backend`: the caller's
// motion backend, or null for an OmplBackend of request.motion (an unknown
// planner: RequestError{"planner"}). The plan file records the world's
// padding and mesh check. Throws RequestError as request_abstraction(), and
// std::length_error when a product state does not fit the widest node type.
SynergisticResult plan_request(const scene::Scenario& scenario, const TaskDfa& task, const PlanWorld& world,
                               const PlanRequest& request, motion::MotionBackend* backend = nullptr);

}  // namespace ltlmp::planner
