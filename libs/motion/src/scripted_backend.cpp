#include "ltlmp/motion/scripted_backend.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace ltlmp::motion {

const char* to_string(MotionStatus s) {
  switch (s) {
    case MotionStatus::solved: return "solved";
    case MotionStatus::timeout: return "timeout";
    case MotionStatus::invalid_start: return "invalid_start";
    case MotionStatus::invalid_goal: return "invalid_goal";
    case MotionStatus::invalid_query: return "invalid_query";
  }
  return "?";
}

ScriptedBackend::ScriptedBackend(Script script) : script_(std::move(script)) {}

ScriptedBackend ScriptedBackend::forbidding(std::vector<SegmentLabel> forbidden, double solve_time_s) {
  return ScriptedBackend([forbidden = std::move(forbidden), solve_time_s](const MotionQuery& q, std::size_t) {
    const bool bad = std::find(forbidden.begin(), forbidden.end(), q.segment) != forbidden.end();
    return bad ? ScriptedOutcome{false, std::numeric_limits<double>::infinity()}
               : ScriptedOutcome{true, solve_time_s};
  });
}

MotionResult ScriptedBackend::plan(const MotionQuery& query, const StopCondition& stop) {
  const auto attempt = static_cast<std::size_t>(std::count_if(
      log_.begin(), log_.end(), [&](const MotionQuery& q) { return q.segment == query.segment; }));
  log_.push_back(query);
  const ScriptedOutcome out = script_ ? script_(query, attempt) : ScriptedOutcome{};
  MotionResult r;
  r.time_s = std::clamp(out.time_s, 0.0, stop.time_limit_s);
  r.total_time_s = r.time_s;
  r.resumed = attempt > 0;
  if (out.solved) {
    r.status = MotionStatus::solved;
    if (!query.goals.empty()) r.path = {query.start, query.goals.front()};
  } else {
    r.status = MotionStatus::timeout;
    r.message = "scripted failure";
  }
  return r;
}

}  // namespace ltlmp::motion
