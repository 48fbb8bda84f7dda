#pragma once
// OMPL's benchmark log format (what ompl::tools::Benchmark::saveResultsToStream
// writes and OMPL's ompl_benchmark_statistics.py reads; docs/benchmarking.md)
// and the SQLite database Planner Arena opens.
//
// One log per experiment, an experiment being one planning problem under one
// budget: (scene, task, query time, time limit). Each configuration
// (abstraction, search, motion planner, reuse) is one "planner", named
// "ABSTRACTION/SEARCH/PLANNER" ("roadmap+PLANNER" when reuse is roadmap;
// "none" for task planning only), and each seed one run of it, with the
// properties: time (the whole run, s), solved, correct solution (the plan
// passed planner::validate), plan status (an enum: solved, infeasible,
// timeout, stopped), task time, motion time, iterations, queries, cost,
// steps, product nodes, solution length (joint-space path length, rad),
// tool distance (m) and seed.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <ltlmp/sweep/sweep_file.hpp>

namespace ltlmp::sweep {

struct OmplLogError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct OmplLog {
  std::string file_name;  // "SWEEP.SCENE.TASK.qQ.tT.log", spaces and '/' as '_'
  std::string experiment; // the log's experiment name (no spaces: the script reads its last word)
  std::string text;
};

// The logs of a merged sweep's records (merge_records' order), one per
// experiment, in sweep order.
std::vector<OmplLog> ompl_logs(const Sweep& sweep, const std::vector<nlohmann::json>& records);

// Reads OMPL benchmark logs (ours or any ompl::tools::Benchmark's) into a new
// SQLite database at `db` (replaced whole: built beside it, then renamed),
// with the tables, columns and views ompl_benchmark_statistics.py makes:
// experiments, plannerConfigs, enums, runs, progress (one column per
// property), bestPlannerConfigsPerExperiment, bestPlannerConfigs. Throws
// OmplLogError "FILE:LINE: expected ..." on a malformed log, and on a
// database that cannot be written.
void ompl_logs_to_sqlite(const std::vector<std::filesystem::path>& logs, const std::filesystem::path& db);

}  // namespace ltlmp::sweep
