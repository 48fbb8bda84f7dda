#pragma once
// SIGINT and SIGTERM during `task-plan` and `plan` (contracts §3): the first
// one sets the flag that the searches and motion queries poll, so that the
// run stops within milliseconds, writes the best plan it has (status
// "stopped") and exits 130 (143 for SIGTERM); a second one ends the process
// at once, as if there were no handler.
#include <atomic>

namespace ltlmp::cli {

// Installs the handlers for its lifetime (one at a time).
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
  // The flag to give the searches (search::StopCondition::cancel,
  // SynergisticOptions::cancel).
  [[nodiscard]] const std::atomic<bool>* flag() const;
  // 0, or the signal that arrived.
  [[nodiscard]] int signal() const;
  // 128 + the signal when one arrived (130, 143), else rc.
  [[nodiscard]] int exit_code(int rc) const;
};

}  // namespace ltlmp::cli
