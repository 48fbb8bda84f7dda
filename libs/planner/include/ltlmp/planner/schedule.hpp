#pragma once
// The schedule of a guide lives in ltlmp::product (product/schedule.hpp:
// find_guide reports the makespan with it); named here for the planner's
// users, with an overload for guide steps.
#include <vector>

#include <ltlmp/product/guide.hpp>
#include <ltlmp/product/schedule.hpp>

namespace ltlmp::planner {

using product::LetterOf;
using product::Schedule;

inline Schedule schedule(const std::vector<product::GuideStep>& steps, const LetterOf& letter = nullptr) {
  std::vector<abstraction::Step> plain;
  plain.reserve(steps.size());
  for (const auto& s : steps) plain.push_back(s.step);
  return product::schedule(plain, letter);
}

}  // namespace ltlmp::planner
