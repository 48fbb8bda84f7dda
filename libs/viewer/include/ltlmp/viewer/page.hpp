#pragma once
// The plan viewer (docs/viewer.md): a plan file shown as one self-contained
// HTML page. Plans with motions get a 3D replay (robot links, obstacles,
// locations, objects riding in the gripper), task-level plans a 2D schematic
// of the location graph; both share the timeline and a side panel with the
// guide, the DFA state and which conjuncts of the formula already hold.
//
// The page needs no kinematics of its own: every chain frame's pose at every
// sample of the animation is computed here with ltlmp::motion's forward
// kinematics and written into the page (rounded to 1e-6).

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::viewer {

// The plan does not belong to the scenario (unknown names, a step without
// every object, wrong joint names or counts, motions without geometry): one
// line naming the first problem, as `ltlmp validate` names them.
struct PlanMismatch : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct PageOptions {
  std::string title;              // default: "<scenario>: <formula>"
  bool schematic = false;         // 2D schematic even when the plan has motions
  double joint_speed = 1.0;       // rad/s of the fastest joint at 1x playback
  double max_sample_step = 0.05;  // rad: largest joint step between written samples
  double step_seconds = 0.6;      // duration of one guide step in the schematic
  // A mesh (scene.meshes) with at most this many triangles is embedded as
  // it is, a larger one as its convex hull (docs/viewer.md, "Meshes").
  std::size_t mesh_triangles = 20000;
};

// Throws PlanMismatch when the plan does not belong to the scenario. A plan
// with motions needs the scenario's World (nullptr, or options.schematic:
// the schematic is drawn instead).
void check_plan(const scene::Scenario& scenario, const planner::PlanFile& plan, const motion::World* world);

// The replay data the page reads (JSON; docs/viewer.md lists the keys).
std::string replay_json(const scene::Scenario& scenario, const planner::PlanFile& plan,
                        const motion::World* world, const PageOptions& options = {});

// The whole page: HTML with three.js, the viewer's script and the replay
// data inlined.
std::string page_html(const scene::Scenario& scenario, const planner::PlanFile& plan,
                      const motion::World* world, const PageOptions& options = {});

// Text for HTML content or a double-quoted attribute (& < > " escaped): the
// page's title, and the page itself as an iframe's srcdoc (Python's
// Plan._repr_html_).
std::string escape_html(std::string_view text);

}  // namespace ltlmp::viewer
