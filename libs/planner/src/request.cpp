// The front door (request.hpp): what `ltlmp plan`, Python's plan() and the
// sweep runner each did by hand before, once.
#include <ltlmp/planner/request.hpp>

#include <chrono>
#include <fmt/core.h>

#include <ltlmp/product/dispatch.hpp>

namespace ltlmp::planner {

RequestError::RequestError(std::string option_, std::string value_, const std::string& why_)
    : std::invalid_argument(fmt::format("{} '{}': {}", option_, value_, why_)),
      option(std::move(option_)),
      value(std::move(value_)),
      why(why_) {}

std::string request_abstraction(const scene::Scenario& s, const PlanRequest& request) {
  const std::string a =
      request.options.abstraction.empty() ? std::string(product::default_abstraction(s)) : request.options.abstraction;
  if (a != "manipulation" && a != "naive" && a != "multi")
    throw RequestError("abstraction", a, "expected manipulation, naive or multi");
  if (a != "multi") {
    if (const std::string why = s.one_arm_error(); !why.empty()) throw RequestError("abstraction", a, why);
  } else if (!s.declares_arms()) {
    throw RequestError("abstraction", a, "the scene names no arms (robot.arms); its robot has one arm");
  }
  return a;
}

namespace {
std::vector<std::string> notes_of(const motion::World& w, const Geometry& g) {
  std::vector<std::string> out;
  // Not an error (docs/geometry.md): the planner works around these pairs,
  // but a task that needs one becomes infeasible, so say which they are.
  for (const auto& [l, o] : unreachable_pairs(g, w.locations.size(), w.objects.size()))
    out.push_back(fmt::format("no collision-free grasp of '{}' at '{}': GRASP/PLACE of it there are left out of the "
                              "product",
                              w.objects[o].name, w.locations[l].name));
  return out;
}
}  // namespace

PlanWorld plan_world(std::shared_ptr<const motion::World> world, double load_s) {
  PlanWorld pw;
  pw.geometry = std::make_shared<const WorldGeometry>(world);
  pw.world = std::move(world);
  pw.load_s = load_s;
  pw.notes = notes_of(*pw.world, *pw.geometry);
  return pw;
}

PlanWorld load_plan_world(const scene::Scenario& s, const std::filesystem::path& scenario_file,
                          const motion::LoadOptions& load) {
  if (!s.has_geometry())
    throw RequestError("geometry", scenario_file.string(),
                       "the scenario has no `geometry:` key, so there is nothing to plan motions in "
                       "(docs/geometry.md; task planning needs none)");
  const auto t0 = std::chrono::steady_clock::now();
  auto world = motion::load_world(scenario_file, load);
  return plan_world(std::move(world), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

SynergisticResult plan_request(const scene::Scenario& s, const TaskDfa& task, const PlanWorld& world,
                               const PlanRequest& request, motion::MotionBackend* backend) {
  SynergisticOptions so = request.options;
  so.abstraction = request_abstraction(s, request);
  std::unique_ptr<motion::OmplBackend> ompl;
  if (!backend) {
    try {
      ompl = std::make_unique<motion::OmplBackend>(world.world, request.motion);
    } catch (const std::invalid_argument& e) {
      throw RequestError("planner", request.motion.planner, e.what());
    }
    backend = ompl.get();
  }
  SynergisticResult r = plan(s, task.dfa, task.formula, *world.geometry, *backend, so);
  // validate and view load the pre-images as the planner did.
  r.plan.padding = world.world->padding;
  r.plan.collision = motion::to_string(world.world->collision);
  return r;
}

}  // namespace ltlmp::planner
