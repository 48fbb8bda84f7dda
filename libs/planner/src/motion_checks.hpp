#pragma once
// Internal to validate: what the one-arm and the several-arm motion checks
// share (names, configuration distances, image matching, contacts along a
// line, the world of a step).
#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <optional>
#include <string>
#include <vector>

#include <ltlmp/motion/collision.hpp>
#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/planner/validate.hpp>

namespace ltlmp::planner::detail {

inline std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

inline std::optional<std::string> object_in(const PlanStep& st, const std::string& loc) {
  for (const auto& [o, l] : st.objects)
    if (l == loc) return o;
  return std::nullopt;
}

// The largest joint change from a to b (max norm), the short way round for
// a continuous joint (motion::RobotModel::max_difference).
inline double distance(const motion::RobotModel& robot, const std::vector<double>& a, const std::vector<double>& b) {
  return robot.max_difference(a, b);
}

// Indices i of `images` with images[i] within tol of q.
inline std::vector<std::size_t> matching(const motion::RobotModel& robot, const std::vector<motion::Configuration>& images,
                                         const std::vector<double>& q, double tol) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < images.size(); ++i)
    if (images[i].size() == q.size() && distance(robot, images[i], q) <= tol) out.push_back(i);
  return out;
}

// The configuration f of the way along the edge a -> b (the short way round
// for a continuous joint), into out.
inline void along(const motion::RobotModel& robot, const std::vector<double>& a, const std::vector<double>& b, double f,
                  std::vector<double>& out) {
  out.resize(a.size());
  robot.interpolate(a, b, f, out);
}

inline std::string contact_text(const std::optional<motion::Contact>& c) {
  return c ? fmt::format("{} with {}", c->first, c->second) : std::string("contact unknown");
}

// The first contact along a line of configurations, every edge interpolated
// so that no joint moves more than `resolution` between checks.
inline std::optional<motion::Contact> line_contact(motion::CollisionScene& scene, const std::vector<motion::Configuration>& line,
                                            double resolution) {
  const motion::RobotModel& robot = scene.world().robot;
  std::vector<double> q;
  for (std::size_t w = 0; w < line.size(); ++w) {
    if (auto c = scene.first_contact(line[w])) return c;
    if (w + 1 == line.size()) break;
    const auto& a = line[w];
    const auto& b = line[w + 1];
    const auto n = static_cast<std::size_t>(std::ceil(distance(robot, a, b) / resolution));
    for (std::size_t t = 1; t < n; ++t) {
      const double f = static_cast<double>(t) / static_cast<double>(n);
      along(robot, a, b, f, q);
      if (auto c = scene.first_contact(q)) return c;
    }
  }
  return std::nullopt;
}

// The world of a step: every object's placement and the held one; nullopt
// when a name is not the world's.
inline std::optional<motion::WorldState> state_of(const motion::World& world, const PlanStep& st) {
  motion::WorldState state;
  state.placement.assign(world.objects.size(), motion::WorldState::nowhere);
  for (const auto& [o, l] : st.objects) {
    const auto oi = world.object_index(o);
    if (!oi) return std::nullopt;
    if (l == "gripper") {
      state.held = *oi;
      continue;
    }
    const auto li = world.location_index(l);
    if (!li) return std::nullopt;
    state.placement[*oi] = static_cast<int>(*li);
  }
  return state;
}

// The exact distance at q (motion k, `where()` says where) to the nearest
// obstacle or resting object into r.clearance when nearer than any before;
// the text of a min_clearance problem when it is nearer than that (empty
// otherwise).
template <class Where>
std::string measure_clearance(motion::CollisionScene& scene, std::span<const double> q, std::size_t k, Where&& where,
                              const ValidateOptions& opt, ValidationReport& r) {
  const double horizon = r.clearance ? std::min(r.clearance->distance, opt.clearance_horizon) : opt.clearance_horizon;
  const double need = opt.min_clearance.value_or(0.0);
  const auto c = scene.clearance(q, std::max(horizon, need));
  if (!c) return {};
  if (!r.clearance || c->distance < r.clearance->distance)
    r.clearance = ClearanceReport{c->distance, k, where(), c->pair.first, c->pair.second};
  if (opt.min_clearance && c->distance < need)
    return fmt::format("{} passes {:.4f} m from {} ({}), nearer than the required clearance {} m", where(), c->distance,
                       c->pair.second, c->pair.first, need);
  return {};
}

}  // namespace ltlmp::planner::detail
