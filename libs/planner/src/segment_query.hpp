#pragma once
// A segment's motion-planning query and its cache, apart from the guide
// loop's templates (synergistic.cpp): whatever the abstraction, a segment is
// asked once per world state — recalled when solved before, given up
// without a query when dead (no goal, or failed for a reason more time will
// not cure), otherwise planned under the query time and what is left of the
// run — and comes back solved, failed (with the time to charge it, and why
// when the world state alone rules it out) or interrupted. What a failure
// does to the product (a weight raised, a transition removed) is the loop's.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <ltlmp/motion/backend.hpp>
#include <ltlmp/planner/synergistic.hpp>
#include <ltlmp/search/stop.hpp>

namespace ltlmp::planner::detail {

using Clock = std::chrono::steady_clock;

// One run of the loop: its options, backend, clock and counters, handed to
// the parts of the loop instead of the timing and interrupt state one by one.
struct RunContext {
  const SynergisticOptions& opt;
  motion::MotionBackend& backend;
  SynergisticResult& result;  // the counters, and plan.stats.motion_time_s
  Clock::time_point t0 = Clock::now();

  [[nodiscard]] double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0).count(); }
  [[nodiscard]] double left() const { return opt.time_limit_s - elapsed(); }
  [[nodiscard]] bool cancelled() const { return opt.cancel && opt.cancel->load(std::memory_order_relaxed); }
  // The run's termination condition (time limit, memory, stored nodes,
  // interrupt) as the options give it: what a stop is described against.
  [[nodiscard]] search::StopCondition budgets() const;
  // The same with what is left of the time: every search inside the run.
  [[nodiscard]] search::StopCondition remaining() const;
  // The stop condition of a query of at most `seconds`, interruptible.
  [[nodiscard]] motion::StopCondition stop_within(double seconds) const;
  // backend.plan(q) under min(query time, what is left), counted in
  // result.queries and motion time.
  motion::MotionResult plan(const motion::MotionQuery& q, double left_s);
  // The same under what is left of the run: nullopt when nothing is left
  // or the run is interrupted, before the query or during it (an
  // interrupted query says nothing about its segment). Every query of the
  // loop goes through here.
  std::optional<motion::MotionResult> query(const motion::MotionQuery& q);
};

// A query's identity: a solved one recalled under this key is exactly valid
// (same start, same goals, same obstacles).
struct QueryKey {
  motion::Configuration start;
  motion::Action action;
  std::size_t location, object;
  std::vector<int> placement;
  std::optional<std::size_t> held;
  // Several arms: the arm, what its segment ends at (0 GRASP/PLACE, 1 the
  // giver's and 2 the receiver's side of a handoff, with its image), and
  // the other arms where they stand (others_key).
  std::size_t arm = 0;
  int role = 0;
  std::size_t image = 0;
  std::vector<double> others = {};
  // Grasps: how the held object is held, and the grasps the goals may have
  // (a GRASP's: those the next PLACE of its object can use; a PLACE's: the
  // held one). Empty: any.
  std::size_t held_grasp = 0;
  std::vector<std::size_t> allowed = {};
  friend bool operator<(const QueryKey& a, const QueryKey& b) {
    return std::tie(a.start, a.action, a.location, a.object, a.placement, a.held, a.arm, a.role, a.image, a.others,
                    a.held_grasp, a.allowed) <
           std::tie(b.start, b.action, b.location, b.object, b.placement, b.held, b.arm, b.role, b.image, b.others,
                    b.held_grasp, b.allowed);
  }
};

// The other arms where they stand, as a key: (arm, held + 1, grasp, joints...).
std::vector<double> others_key(const std::vector<motion::ArmPose>& others);

struct Entry {
  std::uint64_t resume_key = 0;
  bool solved = false;
  bool dead = false;  // failed for a reason more time will not cure (invalid start/goal, no goals)
  // Why, when the reason is the world state alone: the transition into the
  // segment's GRASP/PLACE is removed wherever a guide reaches this entry.
  std::optional<std::string> dead_because;
  bool looked_for_blockers = false;  // relevance: planned once without the left-out objects
  std::vector<motion::Configuration> path;
  std::size_t goal_index = 0;  // the pre-image the path ends at
};

// A segment's question.
struct SegmentAsk {
  QueryKey key;
  motion::MotionQuery query;          // start, goals, state, arm, segment (the resume key is the entry's)
  std::vector<std::size_t> usable;    // the image index of each goal
  // No goals because of the grasp this guide needs, while other grasps have
  // some: the guide fails, the segment is not dead.
  bool wrong_grasp = false;
  // Without goals (and not wrong_grasp) the segment is dead; this is why,
  // when the world state alone is to blame (its transition is removed).
  std::optional<std::string> dead_without_goals;
  // Every goal in collision (MotionStatus::invalid_goal) is a fact about the
  // world state too (one arm: nothing else moves).
  bool collision_is_fact = false;
};

enum class SegmentAnswer { recalled, solved, failed, interrupted };

struct SegmentResult {
  SegmentAnswer answer = SegmentAnswer::failed;
  double spent = 0;           // failed: the time to charge it (the query time when it could not be asked)
  const Entry* entry = nullptr;
  std::string why;            // failed: in words, for the progress lines ("no motion within 1 s")
  [[nodiscard]] bool ok() const { return answer == SegmentAnswer::recalled || answer == SegmentAnswer::solved; }
};

class SegmentCache {
 public:
  // Asks (or recalls) the segment, counting it in run.result's segments_*.
  SegmentResult ask(const SegmentAsk& ask, RunContext& run);
  // The entry for a key (made when new), for what the loop keeps beside the
  // query (Entry::looked_for_blockers).
  Entry& entry(const QueryKey& key);

 private:
  std::map<QueryKey, Entry> entries_;
  std::uint64_t next_key_ = 1;
};

}  // namespace ltlmp::planner::detail
