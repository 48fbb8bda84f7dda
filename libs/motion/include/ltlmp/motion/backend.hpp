#pragma once
// The motion backend interface: one query is one HOLD/MOVE segment (thesis
// Sec. 4.2.2), from a post-image to any of a set of pre-images, in a given
// world state. Virtual on purpose: a call takes milliseconds.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ltlmp/motion/world.hpp"

namespace ltlmp::motion {

// When to give up on a query.
struct StopCondition {
  double time_limit_s = 1.0;
  std::function<bool()> cancel;  // optional: polled often; true stops

  static StopCondition within(double seconds) {
    StopCondition s;
    s.time_limit_s = seconds;
    return s;
  }
};

// What the segment means at task level, for backends that script outcomes and
// for messages. Location and object indices are World's (or the scenario's).
struct SegmentLabel {
  std::optional<std::size_t> from;     // location of the post-image; none: the initial configuration
  std::optional<std::size_t> to;       // location of the pre-image
  std::optional<std::size_t> holding;  // the object carried (HOLD), none for MOVE
  friend bool operator==(const SegmentLabel&, const SegmentLabel&) = default;
};

struct MotionQuery {
  Configuration start;
  std::vector<Configuration> goals;  // any one will do
  WorldState state;                  // the held object is state.held
  // A failed query with a key is kept; calling plan again with the same key
  // (and the same start, goals and state) continues its exploration.
  std::optional<std::uint64_t> resume_key;
  SegmentLabel segment;
  // Several arms (World::arms): the arm that moves; state.others holds the
  // others where they stand.
  std::size_t arm = 0;
  // Two arms at once: `arm` and `with_arm` move together along one path in
  // their joint space (start and goals: arm's joints, then with_arm's;
  // state.others holds with_arm with what it holds, at its start). A
  // backend that cannot answers invalid_query. resume_key is not used.
  std::optional<std::size_t> with_arm;
};

enum class MotionStatus { solved, timeout, invalid_start, invalid_goal, invalid_query };
[[nodiscard]] const char* to_string(MotionStatus s);

struct MotionResult {
  MotionStatus status = MotionStatus::invalid_query;
  std::vector<Configuration> path;  // start first, goals[goal_index] last
  std::size_t goal_index = 0;
  double time_s = 0.0;        // spent in this call
  double total_time_s = 0.0;  // spent on this query over all resumptions
  bool resumed = false;       // this call continued a kept query
  std::string message;        // why, when not solved
  explicit operator bool() const { return status == MotionStatus::solved; }
};

class MotionBackend {
 public:
  virtual ~MotionBackend() = default;
  virtual MotionResult plan(const MotionQuery& query, const StopCondition& stop) = 0;
  // Drops a kept failed query (no-op when there is none).
  virtual void forget(std::uint64_t /*resume_key*/) {}
  [[nodiscard]] virtual std::string name() const = 0;
};

}  // namespace ltlmp::motion
