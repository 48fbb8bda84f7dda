#pragma once
// The pieces replay_json() assembles (internal to ltlmp::viewer).
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/scene/scenario.hpp>
#include <ltlmp/viewer/page.hpp>

namespace ltlmp::viewer::detail {

// Location index (scene node number) per object per step; -1 = in the gripper.
std::vector<std::vector<int>> step_placements(const scene::Scenario& s, const planner::PlanFile& plan);

// How far the task is at each step: the formula's top-level conjuncts, and
// per step whether each one is already satisfied ("done"), can no longer be
// ("failed") or is still open, plus whether the whole formula holds there.
struct Progress {
  std::vector<std::string> conjuncts;
  std::vector<std::vector<std::string>> status;  // [step][conjunct]
  std::vector<bool> accepting;                   // [step]
};
Progress task_progress(const scene::Scenario& s, const planner::PlanFile& plan,
                       const std::vector<std::vector<int>>& placements);

// Node positions of the 2D schematic (intermediate areas on a line, each
// location of interest on a circle around the area it hangs off).
nlohmann::json schematic_layout(const scene::Scenario& s);

// The 3D scene (robot bodies, obstacles, locations, objects) and the sampled
// timeline (chain-frame poses by forward kinematics), with each step's
// interval. The world's objects and locations are the scenario's, in order.
struct Timeline {
  nlohmann::json scene;
  std::string samples;  // a JSON object, written by hand to keep numbers short
  double duration = 0;
  std::vector<double> step_t0, step_t1;
};
Timeline motion_timeline(const motion::World& world, const planner::PlanFile& plan, const PageOptions& options);
// Several arms (World::arms): every arm's frames in one robot, the motions
// one at a time (timeline_arms.cpp).
Timeline motion_timeline_arms(const motion::World& world, const planner::PlanFile& plan, const PageOptions& options);

// The page template with three.js, the viewer's script and style, `title`
// and the page's JSON `data` filled in (page.cpp).
std::string fill_page(const std::string& title, const std::string& data);

// "0.123457": fixed 6 decimals, trailing zeros dropped, "-0" as "0".
void append_number(std::string& out, double x);

}  // namespace ltlmp::viewer::detail
