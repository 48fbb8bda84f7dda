#pragma once
// Runs the runs of a sweep in-process, as `ltlmp plan` (a motion planner) or
// `ltlmp task-plan` (planner "none") would, and checks each plan with
// planner::validate (what `ltlmp validate` runs). Scenarios and worlds are
// loaded once per file and shared by the runs that use them.
//
// A record (docs/benchmarking.md, "Records") holds the run's parameters
// (sweep, run, id, scene, scenario, task, abstraction, search, planner,
// reuse, query_time, time_limit, seed), its outcome (status, valid,
// problems when not valid), its figures (t_task, t_motion, wall,
// iterations, queries, cost, steps, joint_length, tool_distance), when and
// where it ran (started, machine), its peak memory (peak_rss_mib) and the
// shard that ran it.
#include <atomic>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include <ltlmp/sweep/isolate.hpp>
#include <ltlmp/sweep/sweep_file.hpp>

namespace ltlmp::planner {
struct TaskDfa;
}

namespace ltlmp::sweep {

// The machine a record was made on: host, cpu (model name), cores,
// memory_mib, kernel, and the Slurm job and array task when under Slurm.
nlohmann::json machine_info();

class Runner {
 public:
  Runner();
  ~Runner();
  Runner(const Runner&) = delete;
  Runner& operator=(const Runner&) = delete;

  // Runs one run to its end, or until *cancel becomes true (then the
  // record's status is "stopped": the caller does not keep it). Throws
  // SweepError when the scenario's geometry cannot be loaded.
  nlohmann::json run(const Sweep& sweep, const Run& run, const std::atomic<bool>* cancel = nullptr);

  // The same in a process of its own under the limits (isolate.hpp): what
  // the run shares with others is loaded first, here, and inherited. A run
  // that crashes, runs out of memory or is killed gives a record with
  // status "crashed", "out_of_memory" or "killed" (and "signal", "error"
  // where known), its parameters and peak memory. Every record also has
  // "cpu" (the child's CPU seconds) and "isolated" (the limits). Throws
  // SweepError as run() does.
  nlohmann::json run_isolated(const Sweep& sweep, const Run& run, const IsolationLimits& limits,
                              const std::atomic<bool>* cancel = nullptr);

  // Loads the run's scenario, its world when it plans motions, and its
  // task's DFA, unless loaded before. Throws SweepError.
  void prepare(const Run& run);

  // Keep each run's plan file (contracts §5) in `dir` (an existing folder),
  // named plan_file_name(run); its record then has "plan_file": that name.
  void keep_plans(std::filesystem::path dir) { plans_ = std::move(dir); }
  // "INDEX_ID.json", the run id's characters other than letters, digits,
  // '.', '-' and '_' as '_' (the index keeps the names apart).
  static std::string plan_file_name(const Run& run);

 private:
  struct Loaded;
  std::map<std::string, std::unique_ptr<Loaded>> loaded_;  // by scenario file
  std::filesystem::path plans_;                             // keep_plans(); empty: none kept
  Loaded& load(const Run& run);
  static const planner::TaskDfa& dfa(Loaded& l, const Run& run);
  nlohmann::json parameters(const Sweep& sweep, const Run& run);
};

}  // namespace ltlmp::sweep
