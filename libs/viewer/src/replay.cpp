// replay_json(): everything the page draws, as one JSON object
// (docs/viewer.md, "Replay data").
#include <cmath>
#include <fmt/core.h>
#include <stdexcept>

#include "parts.hpp"

namespace ltlmp::viewer {

std::string replay_json(const scene::Scenario& s, const planner::PlanFile& plan, const motion::World* world,
                        const PageOptions& opt) {
  if (!(opt.joint_speed > 0) || !(opt.max_sample_step > 0) || !(opt.step_seconds > 0))
    throw std::invalid_argument("viewer: joint_speed, max_sample_step and step_seconds must be positive");
  const bool has_motions = !plan.motions.empty() || !plan.joints.empty();
  const bool three_d = has_motions && world && !opt.schematic;
  if (has_motions && !world && !opt.schematic)
    throw PlanMismatch(fmt::format("plan: it has motions but scenario '{}' has no geometry to show them in", s.name()));
  check_plan(s, plan, three_d ? world : nullptr);
  if (three_d) {
    // load_world() keeps the scenario's order; the page indexes both alike.
    bool same = world->objects.size() == s.num_objects() && world->locations.size() == s.num_locations();
    for (std::size_t o = 0; same && o < s.num_objects(); ++o) same = world->objects[o].name == s.objects()[o].name;
    for (std::size_t l = 0; same && l < s.num_locations(); ++l) same = world->locations[l].name == s.locations()[l].name;
    if (!same) throw PlanMismatch(fmt::format("plan: the world given is not scenario '{}''s", s.name()));
  }

  const auto placements = detail::step_placements(s, plan);
  const auto progress = detail::task_progress(s, plan, placements);

  nlohmann::json j;
  j["version"] = 1;
  j["title"] = opt.title.empty() ? fmt::format("{}: {}", s.name(), plan.formula) : opt.title;
  j["scenario"] = s.name();
  j["formula"] = plan.formula;
  j["semantics"] = plan.semantics;
  j["abstraction"] = plan.abstraction;
  j["status"] = plan.status;
  j["cost"] = plan.cost ? nlohmann::json(*plan.cost) : nlohmann::json(nullptr);
  j["stats"] = {{"dfa_states", plan.stats.dfa_states},     {"automaton", plan.stats.automaton},
                {"product_nodes", plan.stats.product_nodes}, {"expanded", plan.stats.expanded},
                {"task_time_s", plan.stats.task_time_s},     {"motion_time_s", plan.stats.motion_time_s},
                {"iterations", plan.stats.iterations}};
  // Why an infeasible plan has no guide (docs/planner.md, "Explanations").
  if (plan.explanation)
    j["explanation"] = {{"text", plan.explanation->text},
                        {"conjuncts", plan.explanation->conjuncts},
                        {"facts", plan.explanation->facts},
                        {"causes", plan.explanation->causes}};
  j["mode"] = three_d ? "3d" : "schematic";
  auto& nodes = j["nodes"] = nlohmann::json::array();
  for (std::uint32_t n = 0; n < s.num_nodes(); ++n) nodes.push_back(s.node_name(n));
  auto& locs = j["locations"] = nlohmann::json::array();
  for (const auto& l : s.locations()) locs.push_back({{"name", l.name}, {"labels", l.labels}});
  auto& objs = j["objects"] = nlohmann::json::array();
  for (const auto& o : s.objects()) objs.push_back(o.name);
  j["initial"] = nlohmann::json::array();
  for (const auto& o : s.objects()) j["initial"].push_back(o.at);
  j["robot_start"] = s.robot_start();
  // Several arms (the multi abstraction): their names and starts; each step
  // then lists every arm's end effector and held object.
  const bool arms = !plan.steps.empty() && !plan.steps[0].arms.empty();
  if (arms) {
    auto& a = j["arms"] = nlohmann::json::array();
    for (const auto& arm : s.arms()) a.push_back({{"name", arm.name}, {"start", arm.start}});
  }
  j["layout"] = detail::schematic_layout(s);
  j["conjuncts"] = progress.conjuncts;

  std::vector<double> t0(plan.steps.size()), t1(plan.steps.size());
  double duration = opt.step_seconds;
  detail::Timeline tl;
  if (three_d) {
    tl = detail::motion_timeline(*world, plan, opt);
    t0 = tl.step_t0;
    t1 = tl.step_t1;
    duration = tl.duration;
    j["scene"] = std::move(tl.scene);
  } else {
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
      t0[i] = opt.step_seconds * static_cast<double>(i);
      t1[i] = opt.step_seconds * static_cast<double>(i + 1);
    }
    if (!plan.steps.empty()) duration = t1.back();
  }
  j["duration"] = std::round(duration * 1e6) / 1e6;
  auto& steps = j["steps"] = nlohmann::json::array();
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const auto& st = plan.steps[i];
    steps.push_back({{"action", st.action},
                     {"ee", *s.node_index(st.ee)},
                     {"holding", st.holding ? static_cast<int>(*s.object_index(*st.holding)) : -1},
                     {"at", placements[i]},
                     {"dfa", st.dfa_state},
                     {"accepting", progress.accepting.empty() ? false : static_cast<bool>(progress.accepting[i])},
                     {"conjuncts", progress.status.empty() ? nlohmann::json::array() : nlohmann::json(progress.status[i])},
                     {"t0", std::round(t0[i] * 1e6) / 1e6},
                     {"t1", std::round(t1[i] * 1e6) / 1e6}});
    if (arms && st.arms.size() == s.num_arms()) {
      auto& a = steps.back()["arms"] = nlohmann::json::array();
      for (const auto& pa : st.arms)
        a.push_back({{"ee", *s.node_index(pa.ee)},
                     {"holding", pa.holding ? static_cast<int>(*s.object_index(*pa.holding)) : -1}});
      for (std::size_t k = 0; k < s.num_arms(); ++k)
        if (s.arms()[k].name == st.arm) steps.back()["arm"] = k;
      // The schedule with the arms at once (docs/plan-format.md "Makespan").
      if (st.start && st.end) steps.back()["when"] = {*st.start, *st.end};
    }
  }
  if (!three_d) return j.dump();
  j["samples"] = "@samples@";
  std::string out = j.dump();
  const auto at = out.find("\"@samples@\"");
  out.replace(at, 11, tl.samples);
  return out;
}

}  // namespace ltlmp::viewer
