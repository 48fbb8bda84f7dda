// Links every installed module: a scenario through ltlmp::scene, a plan
// file refused by ltlmp::planner, a one-step guide drawn by ltlmp::viewer,
// ltlmp::motion's loader refusing a missing file.
#include <cstdio>

#include <ltlmp/motion/errors.hpp>
#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/scene/load.hpp>
#include <ltlmp/viewer/page.hpp>

int main() {
  auto r = ltlmp::scene::load_scenario_string(
      "name: t\nlocations: [{name: A}, {name: B}]\nobjects: [{name: can, at: A}]\n");
  if (!r) {
    std::fprintf(stderr, "%s\n", r.error.c_str());
    return 1;
  }
  if (ltlmp::planner::parse_plan("{}")) return 1;  // a plan file needs its keys
  ltlmp::planner::PlanFile guide;
  guide.formula = "F(can@B)";
  guide.steps.push_back({"MOVE", "I", std::nullopt, {{"can", "A"}}, 0});
  if (ltlmp::viewer::page_html(*r.scenario, guide, nullptr).rfind("<!doctype html>", 0) != 0) return 1;
  try {
    (void)ltlmp::motion::load_world("/nonexistent/scenario.yaml");
  } catch (const ltlmp::motion::GeometryError& e) {
    std::printf("modules ok: %s\n", e.what());
    return 0;
  }
  return 1;
}
