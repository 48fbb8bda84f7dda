#include <ltlmp/product/schedule.hpp>

#include <algorithm>
#include <map>

namespace ltlmp::product {

using abstraction::Action;

Schedule schedule(const std::vector<abstraction::Step>& steps, const LetterOf& letter) {
  Schedule out;
  if (steps.empty()) return out;
  const std::size_t arms = std::max<std::size_t>(steps[0].arms.size(), 1);
  std::vector<double> ready(arms, 0.0);
  std::map<std::uint32_t, double> location_done, object_done;
  double handled = 0;   // the last step that changed the letter (or grasped or placed, without `letter`)
  out.start.push_back(0);
  out.end.push_back(0);
  for (std::size_t i = 1; i < steps.size(); ++i) {
    const auto& a = steps[i - 1];
    const auto& b = steps[i];
    // The arms this step changes (one arm: always that one).
    std::vector<std::size_t> acting;
    if (b.arms.empty() || a.arms.size() != b.arms.size()) {
      acting.push_back(0);
    } else {
      for (std::size_t k = 0; k < b.arms.size(); ++k)
        if (a.arms[k] != b.arms[k]) acting.push_back(k);
    }
    double duration = 0;
    if (acting.size() >= 2) {
      duration = 1;   // a handoff
    } else if (!acting.empty()) {
      const std::size_t k = acting[0];
      const auto& x = b.arms.empty() ? abstraction::ArmStep{a.action, a.ee, a.holding} : a.arms[k];
      const auto& y = b.arms.empty() ? abstraction::ArmStep{b.action, b.ee, b.holding} : b.arms[k];
      if (x.action == y.action && (x.action == Action::Move || x.action == Action::Hold) && x.ee != y.ee) duration = 1;
    }
    double start = 0;
    for (auto k : acting) start = std::max(start, ready[k]);
    // Objects that change place: grasped from, or placed at, a location.
    std::vector<std::uint32_t> locations, objects;
    for (std::uint32_t o = 0; o < b.objects.size() && o < a.objects.size(); ++o)
      if (a.objects[o] != b.objects[o]) {
        objects.push_back(o);
        if (a.objects[o] != abstraction::kGripper) locations.push_back(a.objects[o]);
        if (b.objects[o] != abstraction::kGripper) locations.push_back(b.objects[o]);
      }
    // A handoff moves the object between grippers: it waits for that object.
    if (acting.size() >= 2)
      for (auto k : acting)
        if (a.arms[k].holding) objects.push_back(*a.arms[k].holding);
    const bool handles = !locations.empty() && (!letter || letter(a) != letter(b));
    if (handles) start = std::max(start, handled);
    for (auto l : locations) start = std::max(start, location_done[l]);
    for (auto o : objects) start = std::max(start, object_done[o]);
    const double end = start + duration;
    for (auto k : acting) ready[k] = end;
    for (auto l : locations) location_done[l] = end;
    for (auto o : objects) object_done[o] = end;
    if (handles) handled = end;
    out.start.push_back(start);
    out.end.push_back(end);
    out.makespan = std::max(out.makespan, end);
  }
  return out;
}

}  // namespace ltlmp::product
