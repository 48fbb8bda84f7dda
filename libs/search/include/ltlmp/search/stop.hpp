#pragma once
// When a search gives up: a time limit, a budget of expanded nodes, of stored
// nodes, or of memory. Checked cheaply (clock and memory every 1024
// expansions). A search that gives up says which budget it reached
// (StopReason); reaching one is never an error.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <string>

namespace ltlmp::search {

struct StopCondition {
  double time_limit_s = std::numeric_limits<double>::infinity();
  std::uint64_t max_expanded = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t max_stored = std::numeric_limits<std::uint64_t>::max();
  // Bytes the search's own tables may take (states, per-state data, open
  // list, heuristic tables), including room for the hash table's next
  // doubling.
  std::uint64_t max_memory_bytes = std::numeric_limits<std::uint64_t>::max();
  // When set and true, the search stops (StopReason::Interrupted) at its next
  // budget check, every 1,024 expansions: a flag that a signal handler or
  // another thread may set (an atomic store is async-signal-safe), so that
  // Ctrl-C and the Python bindings stop a search within milliseconds.
  const std::atomic<bool>* cancel = nullptr;

  static StopCondition none() { return {}; }
  static StopCondition time(double s) { StopCondition c; c.time_limit_s = s; return c; }
  static StopCondition nodes(std::uint64_t n) { StopCondition c; c.max_stored = n; return c; }
  static StopCondition memory(std::uint64_t bytes) { StopCondition c; c.max_memory_bytes = bytes; return c; }
};

enum class Status : std::uint8_t { Solved, Infeasible, Stopped };

// Which budget a stopped search reached.
enum class StopReason : std::uint8_t {
  None,       // not stopped
  Time,       // time limit
  Expanded,   // budget of expanded nodes
  Stored,     // budget of stored nodes
  Memory,     // memory budget
  Registry,   // the state registry's id space (2^31 - 2 states)
  Automaton,  // the on-the-fly automaton's states outgrew the product state's field for them
  Interrupted,  // StopCondition::cancel was set (Ctrl-C, a caller's thread)
};

// The plan-file status (contracts §5): "solved", "infeasible", "timeout" for
// the time limit, "stopped" for every other budget.
constexpr const char* to_string(Status s, StopReason why = StopReason::Time) noexcept {
  if (s == Status::Solved) return "solved";
  if (s == Status::Infeasible) return "infeasible";
  return why == StopReason::Time ? "timeout" : "stopped";
}

namespace detail {
inline std::string fixed(double v, int prec) {
  std::string s = std::to_string(v);
  const auto dot = s.find('.');
  return dot == std::string::npos ? s : s.substr(0, prec == 0 ? dot : dot + 1 + prec);
}
}  // namespace detail

// "512.0 MiB", "1.50 GiB", "12 KiB".
inline std::string format_bytes(std::uint64_t b) {
  const double x = static_cast<double>(b);
  if (x >= 1024.0 * 1024 * 1024) return detail::fixed(x / (1024.0 * 1024 * 1024), 2) + " GiB";
  if (x >= 1024.0 * 1024) return detail::fixed(x / (1024.0 * 1024), 1) + " MiB";
  return detail::fixed(x / 1024.0, 0) + " KiB";
}

// Names the budget, e.g. "the memory budget (4.00 GiB, --max-memory)".
inline std::string describe(StopReason why, const StopCondition& stop) {
  auto num = detail::fixed;
  switch (why) {
    case StopReason::None: return "no budget";
    case StopReason::Time: return "the time limit (" + num(stop.time_limit_s, 1) + " s)";
    case StopReason::Expanded: return "the budget of " + std::to_string(stop.max_expanded) + " expanded nodes";
    case StopReason::Stored: return "the budget of " + std::to_string(stop.max_stored) + " stored nodes (--max-nodes)";
    case StopReason::Memory:
      return "the memory budget (" + format_bytes(stop.max_memory_bytes) + ", --max-memory)";
    case StopReason::Registry: return "the state registry's limit of 2^31 - 2 states";
    case StopReason::Automaton:
      return "the on-the-fly automaton's state limit (the DFA-state field of a packed product state is full)";
    case StopReason::Interrupted: return "an interrupt";
  }
  return "?";
}

struct Stats {
  std::uint64_t expanded = 0;    // states taken off the open list and expanded
  std::uint64_t generated = 0;   // successor edges produced (duplicates included)
  std::uint64_t stored = 0;      // distinct states registered (peak: nothing is freed)
  std::uint64_t reopened = 0;    // improved after being generated
  std::uint64_t evaluated = 0;   // heuristic evaluations (0 when the strategy uses none)
  double bytes_per_node = 0.0;   // registry + per-state data, per stored state
  std::uint64_t peak_bytes = 0;  // the search's tables at their largest
  double time_s = 0.0;
  StopReason stop_reason = StopReason::None;
};

}  // namespace ltlmp::search
