// check_plan(): does the plan file belong to this scenario? Only what the page
// needs to draw it: names, every object placed once per step, and for
// motions the robot's joints. Whether the plan is *correct* (edges, the
// word, collisions) is `ltlmp validate`'s job; a wrong plan can be watched.
#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <set>

#include <ltlmp/viewer/page.hpp>

namespace ltlmp::viewer {

void check_plan(const scene::Scenario& s, const planner::PlanFile& plan, const motion::World* world) {
  auto fail = [](const std::string& what) { throw PlanMismatch(what); };
  static const std::set<std::string> actions{"MOVE", "GRASP", "HOLD", "PLACE"};
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const auto& st = plan.steps[i];
    const std::string where = fmt::format("plan: step {}", i);
    if (!actions.count(st.action))
      fail(fmt::format("{}: unknown action '{}' (expected MOVE, GRASP, HOLD or PLACE)", where, st.action));
    if (!s.node_index(st.ee))
      fail(fmt::format("{}: end effector at '{}', which is not a location or intermediate area of scenario '{}'",
                       where, st.ee, s.name()));
    if (st.holding && !s.object_index(*st.holding))
      fail(fmt::format("{}: holds '{}', which is not an object of scenario '{}'", where, *st.holding, s.name()));
    std::vector<bool> seen(s.num_objects(), false);
    for (const auto& [object, at] : st.objects) {
      const auto o = s.object_index(object);
      if (!o) fail(fmt::format("{}: unknown object '{}' (scenario '{}' has {})", where, object, s.name(),
                               s.num_objects()));
      if (seen[*o]) fail(fmt::format("{}: object '{}' is placed twice", where, object));
      seen[*o] = true;
      if (at == "gripper") continue;
      const auto n = s.node_index(at);
      if (!n || !s.is_location(*n))
        fail(fmt::format("{}: object '{}' at '{}', which is not a location of interest of scenario '{}'", where,
                         object, at, s.name()));
    }
    for (std::size_t o = 0; o < s.num_objects(); ++o)
      if (!seen[o]) fail(fmt::format("{}: object '{}' of the scenario is missing", where, s.objects()[o].name));
  }
  if (plan.motions.empty() && plan.joints.empty()) return;
  if (!world) return;  // drawn as a schematic; the caller decided
  if (!world->arms.empty()) {
    // Several arms: every arm's joints in order, each motion its arm's.
    std::vector<std::string> all;
    for (const auto& a : world->arms)
      for (const auto& j : a->robot.joints()) all.push_back(j.name);
    if (plan.joints != all)
      fail(fmt::format("plan: {} joint names, but the {} arms of scenario '{}' have {} movable joints",
                       plan.joints.size(), world->arms.size(), s.name(), all.size()));
    for (std::size_t m = 0; m < plan.motions.size(); ++m) {
      const auto& mo = plan.motions[m];
      const auto k = world->arm_index_of(mo.arm);
      if (!k) fail(fmt::format("plan: motion {}: arm '{}' is not an arm of scenario '{}'", m, mo.arm, s.name()));
      if (mo.last_step >= plan.steps.size() || mo.first_step > mo.last_step)
        fail(fmt::format("plan: motion {}: steps {}..{} are not steps of the plan ({} steps)", m, mo.first_step,
                         mo.last_step, plan.steps.size()));
      if (mo.path.empty()) fail(fmt::format("plan: motion {}: empty path", m));
      const std::size_t dof = world->arms[*k]->robot.dof();
      for (std::size_t w = 0; w < mo.path.size(); ++w) {
        if (mo.path[w].size() != dof)
          fail(fmt::format("plan: motion {}: waypoint {} has {} joint values, arm '{}' has {} joints", m, w,
                           mo.path[w].size(), mo.arm, dof));
        for (double v : mo.path[w])
          if (!std::isfinite(v)) fail(fmt::format("plan: motion {}: waypoint {} has a non-finite joint value", m, w));
      }
    }
    return;
  }
  if (std::any_of(plan.motions.begin(), plan.motions.end(), [](const auto& m) { return !m.arm.empty(); }))
    fail(fmt::format("plan: its motions name arms, but the robot of scenario '{}' has one", s.name()));
  const auto& joints = world->robot.joints();
  if (plan.joints.size() != joints.size())
    fail(fmt::format("plan: {} joint names, but the robot of scenario '{}' has {} movable joints", plan.joints.size(),
                     s.name(), joints.size()));
  for (std::size_t j = 0; j < joints.size(); ++j)
    if (plan.joints[j] != joints[j].name)
      fail(fmt::format("plan: joint {} is '{}', but the robot's joint {} is '{}'", j, plan.joints[j], j,
                       joints[j].name));
  for (std::size_t m = 0; m < plan.motions.size(); ++m) {
    const auto& mo = plan.motions[m];
    if (mo.first_step > mo.last_step || mo.last_step >= plan.steps.size())
      fail(fmt::format("plan: motion {}: steps {}..{} are not steps of the plan ({} steps)", m, mo.first_step,
                       mo.last_step, plan.steps.size()));
    if (mo.path.empty()) fail(fmt::format("plan: motion {}: empty path", m));
    for (std::size_t w = 0; w < mo.path.size(); ++w) {
      if (mo.path[w].size() != joints.size())
        fail(fmt::format("plan: motion {}: waypoint {} has {} joint values, the robot has {} joints", m, w,
                         mo.path[w].size(), joints.size()));
      for (double v : mo.path[w])
        if (!std::isfinite(v)) fail(fmt::format("plan: motion {}: waypoint {} has a non-finite joint value", m, w));
    }
  }
}

}  // namespace ltlmp::viewer
