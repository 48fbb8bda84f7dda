#pragma once
// Reading plan files' steps in tests.
#include <cstddef>
#include <string>

#include <ltlmp/planner/plan_file.hpp>

namespace ltlmp::test {

// Index of the first GRASP of `object` (the object resting where the end
// effector is), or p.steps.size() when there is none.
inline std::size_t first_grasp(const planner::PlanFile& p, const std::string& object) {
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    if (p.steps[i].action != "GRASP") continue;
    for (const auto& [o, at] : p.steps[i].objects)
      if (o == object && at == p.steps[i].ee) return i;
  }
  return p.steps.size();
}

}  // namespace ltlmp::test
