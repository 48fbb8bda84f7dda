#include "ltlmp/motion/reach.hpp"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "ltlmp/motion/world.hpp"
#include "preimages.hpp"

namespace ltlmp::motion {

const char* to_string(ReachCause c) {
  switch (c) {
    case ReachCause::none: return "none";
    case ReachCause::too_wide: return "too_wide";
    case ReachCause::ik: return "ik";
    case ReachCause::joint_limits: return "joint_limits";
    case ReachCause::self_collision: return "self_collision";
    case ReachCause::collision: return "collision";
    case ReachCause::approach_line: return "approach_line";
    case ReachCause::lift_line: return "lift_line";
  }
  return "?";
}

namespace {
double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

std::string line_text(const World& w, const ReachRecord& r, const char* line) {
  const int at = static_cast<int>(std::lround(100.0 * r.fraction));
  if (r.how == "padding")
    return fmt::format("the lifted post-image is closer than the padding ({:g} m): {} near {}", w.padding, r.first,
                       r.second);
  if (r.how == "blocked") return fmt::format("the {} is blocked at {}%: {} touches {}", line, at, r.first, r.second);
  return fmt::format("the arm cannot follow the {} at {}% ({})", line, at, r.how);
}
}  // namespace

std::string describe(const World& w, const ReachRecord& r) {
  std::string who = fmt::format("{} {} {}", w.locations.at(r.location).name, w.objects.at(r.object).name,
                                w.objects.at(r.object).grasps.at(r.grasp).name);
  if (!w.arm_name.empty()) who += " (arm " + w.arm_name + ")";
  const std::string yaw = fmt::format("yaw {:.0f} deg", degrees(r.yaw));
  switch (r.cause) {
    case ReachCause::none:
      return fmt::format("{}: reachable, {} pre-image{} ({})", who, r.images, r.images == 1 ? "" : "s", yaw);
    case ReachCause::too_wide:
      return fmt::format("{}: too_wide: {:.3f} m across the fingers, which open {:.3f} m", who, r.width, r.opening);
    case ReachCause::ik:
      if (!std::isfinite(r.position_error)) return fmt::format("{}: ik: no IK solution ({})", who, yaw);
      return fmt::format("{}: ik: no IK solution; the closest pose is {:.3f} m and {:.0f} deg off ({})", who,
                         r.position_error, degrees(r.orientation_error), yaw);
    case ReachCause::joint_limits: {
      std::string js;
      for (const auto& l : r.limits)
        js += fmt::format("{}{} at {:.3f}, limits [{:.3f}, {:.3f}]", js.empty() ? "" : "; ", l.joint, l.value, l.lower,
                          l.upper);
      return fmt::format("{}: joint_limits: a solution exists only outside the limits ({}) ({})", who, js, yaw);
    }
    case ReachCause::self_collision:
      return fmt::format("{}: self_collision: {} touches {} ({})", who, r.first, r.second, yaw);
    case ReachCause::collision: return fmt::format("{}: collision: {} touches {} ({})", who, r.first, r.second, yaw);
    case ReachCause::approach_line:
      return fmt::format("{}: approach_line: {} ({})", who, line_text(w, r, "approach line"), yaw);
    case ReachCause::lift_line: return fmt::format("{}: lift_line: {} ({})", who, line_text(w, r, "lift line"), yaw);
  }
  return who;
}

std::vector<ReachRecord> reach(const World& world, const ReachOptions& options) {
  std::vector<ReachRecord> out;
  std::vector<const World*> arms;
  if (world.arms.empty()) arms.push_back(&world);
  for (const auto& a : world.arms) arms.push_back(a.get());
  for (const World* w : arms) {
    detail::ImageScenes scenes(*w);
    GraspImages scratch;
    for (std::size_t l = 0; l < w->locations.size(); ++l) {
      if (options.location && *options.location != l) continue;
      for (std::size_t o = 0; o < w->objects.size(); ++o) {
        if (options.object && *options.object != o) continue;
        detail::images_at(*w, scenes, l, o, scratch, &out);
      }
    }
  }
  return out;
}

namespace {
// One record as JSON (what `ltlmp reach --format json` prints).
nlohmann::json record_json(const World& world, const ReachRecord& r) {
  const World& w = world.arms.empty() ? world : *world.arms.at(r.arm);
  const Grasp& g = w.objects.at(r.object).grasps.at(r.grasp);
  nlohmann::json j{{"location", w.locations.at(r.location).name},
                   {"object", w.objects.at(r.object).name},
                   {"grasp", g.name},
                   {"kind", to_string(g.kind)},
                   {"reachable", r.cause == ReachCause::none},
                   {"cause", r.cause == ReachCause::none ? nlohmann::json(nullptr) : nlohmann::json(to_string(r.cause))},
                   {"images", r.images},
                   {"candidates", r.candidates},
                   {"yaw", r.yaw},
                   {"approach", {r.approach.x(), r.approach.y(), r.approach.z()}},
                   {"text", describe(w, r)}};
  if (!w.arm_name.empty()) j["arm"] = w.arm_name;
  using C = ReachCause;
  switch (r.cause) {
    case C::too_wide:
      j["width"] = r.width;
      j["opening"] = r.opening;
      break;
    case C::ik:
      if (std::isfinite(r.position_error)) {
        j["position_error"] = r.position_error;
        j["orientation_error"] = r.orientation_error;
      }
      break;
    case C::joint_limits: {
      auto& ls = j["limits"] = nlohmann::json::array();
      for (const auto& l : r.limits)
        ls.push_back({{"joint", l.joint}, {"value", l.value}, {"lower", l.lower}, {"upper", l.upper}});
      break;
    }
    case C::self_collision:
    case C::collision: j["contact"] = {r.first, r.second}; break;
    case C::approach_line:
    case C::lift_line:
      j["fraction"] = r.fraction;
      j["how"] = r.how;
      if (!r.first.empty()) j["contact"] = {r.first, r.second};
      break;
    case C::none: break;
  }
  return j;
}
}  // namespace

std::string reach_json(const World& world, const std::vector<ReachRecord>& records, int indent) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : records) out.push_back(record_json(world, r));
  return out.dump(indent);
}

std::optional<ReachSummary> dominant_cause(const std::vector<ReachRecord>& records) {
  std::array<std::size_t, 8> count{};
  ReachSummary s;
  for (const auto& r : records) {
    if (r.cause == ReachCause::none) continue;
    ++count[static_cast<std::size_t>(r.cause)];
    ++s.failed;
    // Further along the checks; for IK, the closest pose.
    if (!s.nearest || static_cast<int>(r.cause) > static_cast<int>(s.nearest->cause) ||
        (r.cause == ReachCause::ik && s.nearest->cause == ReachCause::ik &&
         r.position_error < s.nearest->position_error))
      s.nearest = &r;
  }
  if (s.failed == 0) return std::nullopt;
  for (std::size_t c = count.size(); c-- > 1;)
    if (count[c] > 0) s.causes.emplace_back(static_cast<ReachCause>(c), count[c]);
  // Stable: among equal counts the later cause (listed first above) stays first.
  std::stable_sort(s.causes.begin(), s.causes.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  s.cause = s.causes.front().first;
  s.count = s.causes.front().second;
  return s;
}

}  // namespace ltlmp::motion
