#pragma once
// When a search gives up: a time limit, a budget of expanded nodes, a budget
// of stored nodes. Checked cheaply (the clock every 1024 expansions).

#include <chrono>
#include <cstdint>
#include <limits>

namespace ltlmp::search {

struct StopCondition {
  double time_limit_s = std::numeric_limits<double>::infinity();
  std::uint64_t max_expanded = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t max_stored = std::numeric_limits<std::uint64_t>::max();

  static StopCondition none() { return {}; }
  static StopCondition time(double s) { StopCondition c; c.time_limit_s = s; return c; }
  static StopCondition nodes(std::uint64_t n) { StopCondition c; c.max_stored = n; return c; }
};

enum class Status : std::uint8_t { Solved, Infeasible, Stopped };

constexpr const char* to_string(Status s) noexcept {
  return s == Status::Solved ? "solved" : s == Status::Infeasible ? "infeasible" : "timeout";
}

struct Stats {
  std::uint64_t expanded = 0;    // states taken off the open list and expanded
  std::uint64_t generated = 0;   // successor edges produced (duplicates included)
  std::uint64_t stored = 0;      // distinct states registered (peak: nothing is freed)
  std::uint64_t reopened = 0;    // improved after being generated
  double bytes_per_node = 0.0;   // registry + per-state data, per stored state
  double time_s = 0.0;
};

}  // namespace ltlmp::search
