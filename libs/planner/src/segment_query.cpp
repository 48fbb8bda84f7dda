#include "segment_query.hpp"

#include <algorithm>
#include <fmt/core.h>

namespace ltlmp::planner::detail {

motion::StopCondition RunContext::stop_within(double seconds) const {
  auto stop = motion::StopCondition::within(seconds);
  if (opt.cancel) stop.cancel = [flag = opt.cancel] { return flag->load(std::memory_order_relaxed); };
  return stop;
}

search::StopCondition RunContext::budgets() const {
  search::StopCondition c;
  c.time_limit_s = opt.time_limit_s;
  c.max_memory_bytes = opt.max_memory_bytes;
  c.max_stored = opt.max_stored;
  c.cancel = opt.cancel;
  return c;
}

search::StopCondition RunContext::remaining() const {
  search::StopCondition c = budgets();
  c.time_limit_s = std::max(0.0, left());
  return c;
}

motion::MotionResult RunContext::plan(const motion::MotionQuery& q, double left_s) {
  auto res = backend.plan(q, stop_within(std::min(opt.query_time_s, left_s)));
  ++result.queries;
  result.plan.stats.motion_time_s += res.time_s;
  return res;
}

std::optional<motion::MotionResult> RunContext::query(const motion::MotionQuery& q) {
  const double l = left();
  if (l <= 0 || cancelled()) return std::nullopt;
  auto res = plan(q, l);
  if (cancelled() && !res) return std::nullopt;
  return res;
}

std::vector<double> others_key(const std::vector<motion::ArmPose>& others) {
  std::vector<double> out;
  for (const auto& a : others) {
    out.push_back(static_cast<double>(a.arm));
    out.push_back(a.held ? static_cast<double>(*a.held + 1) : 0.0);
    out.push_back(static_cast<double>(a.held_grasp));
    out.insert(out.end(), a.q.begin(), a.q.end());
  }
  return out;
}

Entry& SegmentCache::entry(const QueryKey& key) {
  auto [it, fresh] = entries_.try_emplace(key);
  if (fresh) it->second.resume_key = next_key_++;
  return it->second;
}

SegmentResult SegmentCache::ask(const SegmentAsk& ask, RunContext& run) {
  Entry& e = entry(ask.key);
  SegmentResult out;
  out.entry = &e;
  if (e.solved) {
    ++run.result.segments_recalled;
    out.answer = SegmentAnswer::recalled;
    return out;
  }
  out.spent = run.opt.query_time_s;  // charged for a segment that cannot be queried
  bool queried = false;
  if (!e.dead && !ask.query.goals.empty()) {
    motion::MotionQuery q = ask.query;
    q.resume_key = e.resume_key;
    // Out of time or interrupted: no weight change, no cache entry beyond
    // the query's kept exploration.
    const auto answer = run.query(q);
    if (!answer) {
      out.answer = SegmentAnswer::interrupted;
      return out;
    }
    const motion::MotionResult& res = *answer;
    queried = true;
    if (res) {
      e.solved = true;
      e.path = res.path;
      e.goal_index = ask.usable.at(res.goal_index);
      ++run.result.segments_solved;
      out.answer = SegmentAnswer::solved;
      return out;
    }
    if (res.status == motion::MotionStatus::timeout) {
      out.spent = res.time_s;
      out.why = fmt::format("no motion within {:.2g} s", res.time_s);
    } else {
      e.dead = true;
      run.backend.forget(e.resume_key);
      if (ask.collision_is_fact && res.status == motion::MotionStatus::invalid_goal)
        e.dead_because = fmt::format("every pre-image is in collision ({})", res.message);
      out.why = res.message.empty() ? "the motion planner gave up" : res.message;
    }
  } else if (e.dead) {
    out.why = e.dead_because ? *e.dead_because : "failed for good before";
  } else if (ask.wrong_grasp) {
    out.why = "no pre-image with the grasp this guide needs";
  } else {
    e.dead = true;
    e.dead_because = ask.dead_without_goals;
    out.why = ask.dead_without_goals ? *ask.dead_without_goals : "no pre-image free here";
  }
  ++(queried ? run.result.segments_failed : run.result.segments_dead);
  out.answer = SegmentAnswer::failed;
  return out;
}

}  // namespace ltlmp::planner::detail
