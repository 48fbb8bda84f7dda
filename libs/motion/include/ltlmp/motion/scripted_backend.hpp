#pragma once
// A MotionBackend that needs no geometry: every segment succeeds or fails as
// a script says, for exercising the synergistic planner's logic. The path of a
// solved query is [start, goals[0]] (empty when the query has none).
#include <cstddef>
#include <functional>
#include <vector>

#include "ltlmp/motion/backend.hpp"

namespace ltlmp::motion {

struct ScriptedOutcome {
  bool solved = true;
  double time_s = 0.0;  // reported time (nothing sleeps); clamped to the time limit
};

class ScriptedBackend final : public MotionBackend {
 public:
  // attempt: how many times this segment label was asked before (0 first).
  using Script = std::function<ScriptedOutcome(const MotionQuery&, std::size_t attempt)>;
  explicit ScriptedBackend(Script script);

  // Segments in `forbidden` always fail, reporting the whole time limit;
  // every other one is solved, reporting solve_time_s.
  static ScriptedBackend forbidding(std::vector<SegmentLabel> forbidden, double solve_time_s = 0.001);

  MotionResult plan(const MotionQuery& query, const StopCondition& stop) override;
  [[nodiscard]] std::string name() const override { return "scripted"; }
  [[nodiscard]] const std::vector<MotionQuery>& log() const { return log_; }  // every query, in order

 private:
  Script script_;
  std::vector<MotionQuery> log_;
};

}  // namespace ltlmp::motion
