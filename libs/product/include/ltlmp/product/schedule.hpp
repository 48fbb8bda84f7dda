#pragma once
// The schedule of a multi-arm guide (docs/plan-format.md, "Makespan"): when
// each step can happen with the arms acting at once, and the makespan.
//
// Durations are the initial weights (a move, a carry or a handoff takes 1,
// a grasp or a place 0). Each step starts when every arm it changes is done
// with its previous step (a handoff waits for both arms), and after the last
// step that grasped or placed at the same location or moved the same object;
// the steps that change the letter (`letter`: the formula's propositions
// true at a step) keep the guide's order among themselves, so the executed
// word is the guide's — a step that leaves the letter alone may move past
// them, because every proposition belongs to one object, so whether a step
// changes the letter does not depend on the others. Without `letter`, every
// grasp and place keeps its order. The earliest such start is taken for every
// step, so the makespan is the guide's shortest execution with the arms in
// parallel — of this guide: the search minimised the sum of actions, not
// the makespan. With one arm every step waits for the one before: the
// makespan is the cost.

#include <cstdint>
#include <functional>
#include <vector>

#include <ltlmp/abstraction/abstraction.hpp>

namespace ltlmp::product {

struct Schedule {
  std::vector<double> start;   // by step (the initial step at 0)
  std::vector<double> end;
  double makespan = 0;
};

using LetterOf = std::function<std::uint64_t(const abstraction::Step&)>;
// Steps of a guide: GuideStep::step (guide.hpp) or plain abstraction::Step.
Schedule schedule(const std::vector<abstraction::Step>& steps, const LetterOf& letter = nullptr);

}  // namespace ltlmp::product
