// A guide's segments (thesis Sec. 4.2): each maximal run of MOVE/HOLD steps
// with the GRASP or PLACE that ends it, one motion-planning query each.
#include <cstddef>
#include <vector>

#include <ltlmp/planner/synergistic.hpp>

namespace ltlmp::planner {

namespace {
bool free_motion(abstraction::Action a) { return a == abstraction::Action::Move || a == abstraction::Action::Hold; }
}  // namespace

std::vector<Segment> split_segments(const std::vector<abstraction::Step>& steps) {
  std::vector<Segment> out;
  std::size_t i = 0;
  while (i < steps.size()) {
    if (!free_motion(steps[i].action)) { ++i; continue; }
    std::size_t j = i;
    while (j + 1 < steps.size() && free_motion(steps[j + 1].action)) ++j;
    if (j + 1 < steps.size()) out.push_back({i, j, j + 1});
    i = j + 1;
  }
  return out;
}

std::vector<Segment> split_segments(const std::vector<product::GuideStep>& steps) {
  std::vector<abstraction::Step> s;
  s.reserve(steps.size());
  for (const auto& g : steps) s.push_back(g.step);
  return split_segments(s);
}

}  // namespace ltlmp::planner
