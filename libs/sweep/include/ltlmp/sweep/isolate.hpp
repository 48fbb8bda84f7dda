#pragma once
// Runs in processes of their own, as a benchmark lab runs them
// (`ltlmp sweep run --isolate`, docs/benchmarking.md "Isolation"): the
// caller loads what the runs share (scenario, world, DFA) and forks; the
// child runs one run under rlimits and sends its record back through a
// pipe; the parent waits for it (wait4, for the child's peak memory) and
// tells what ended it. A run that segfaults, runs out of its memory or is
// killed is then one record with that cause, and the shard goes on.
//
// Linux only (fork, prctl, wait4, /proc): the sweep's machines are.
#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace ltlmp::sweep {

struct IsolationLimits {
  // The child's address space in MiB (RLIMIT_AS, as Fast Downward's lab sets
  // it): includes what the parent loaded before the fork, shared libraries
  // and thread stacks. 0: no limit.
  std::size_t memory_mib = 0;
  // The child's CPU time in seconds (RLIMIT_CPU: SIGXCPU at the limit,
  // SIGKILL 5 s later), all its threads together. 0: no limit.
  double cpu_s = 0;
};

// How the child ended.
struct ChildResult {
  // The body's record, when it returned one.
  std::optional<nlohmann::json> record;
  // Without a record: "crashed" (a fault signal, an abort, an exception, or
  // an exit without a record), "out_of_memory" (an allocation failed: the
  // memory limit) or "killed" (any other signal: SIGKILL, SIGXCPU at the CPU
  // limit, SIGTERM from outside).
  std::string status;
  int signal = 0;           // the signal that ended the child, 0 when it exited
  int exit_code = 0;        // its exit status when it exited
  std::string error;        // an exception's message (the body threw)
  bool rejected = false;    // the body threw `Rejected`: the run's input is bad, not the run
  double peak_rss_mib = 0;  // the child's peak resident memory (wait4's ru_maxrss)
  double cpu_s = 0;         // user + system time of the child
  double wall_s = 0;
};

// Thrown by a body for a problem of its input (error is its message): the
// caller treats it as in-process it would (exit 2), not as a crash.
struct Rejected : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs body() in a forked child under the limits. SIGTERM and SIGINT have
// their default action there (they end it: "killed"); when *cancel becomes
// true the child is sent SIGTERM. The child dies with its parent
// (PR_SET_PDEATHSIG).
ChildResult run_in_child(const std::function<nlohmann::json()>& body, const IsolationLimits& limits,
                         const std::atomic<bool>* cancel = nullptr);

// The signal's abbreviation: "SIGSEGV"; "SIG42" for one without.
std::string signal_name(int sig);

// Peak resident memory of this process since the last reset, in MiB
// (/proc/self/status VmHWM); reset_peak_rss() writes 5 to
// /proc/self/clear_refs so that one in-process run's peak can be told from
// the one before. Returns false when the kernel refuses (then the peak is
// the process's since it started).
bool reset_peak_rss();
double peak_rss_mib();

}  // namespace ltlmp::sweep
