// ltlmp sweep: benchmark campaigns (docs/benchmarking.md).
//
//   ltlmp sweep list  SWEEP.yaml [--shard I/N]            the runs, one id a line
//   ltlmp sweep run   SWEEP.yaml --out FILE [--shard I/N] [--isolate [--memory-limit MIB] [--cpu-limit S]]
//                                                          run one shard, resumable
//   ltlmp sweep merge SWEEP.yaml SHARD.jsonl... --out FILE [--ompl-logs DIR] [--db FILE]
//   ltlmp sweep ompl-db LOG... --db FILE                  OMPL logs -> Planner Arena's SQLite
//
// `run` appends one fsync'd record per finished run to FILE and skips runs
// already there, so a shard that was killed is simply started again; SIGINT
// or SIGTERM stops the run in progress (not recorded) and exits 130 / 143.
// `--isolate` runs each run in a process of its own under rlimits, so that a
// crash, an allocation past the memory limit or a kill is recorded with its
// cause (status crashed / out_of_memory / killed) and the shard goes on.
// `merge` exits 1 when a run is missing or recorded twice.
#include <CLI/CLI.hpp>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fmt/core.h>
#include <memory>
#include <set>
#include <stdexcept>
#include <unistd.h>

#include <ltlmp/planner/output_file.hpp>
#include <ltlmp/sweep/merge.hpp>
#include <ltlmp/sweep/ompl_log.hpp>
#include <ltlmp/sweep/record_log.hpp>
#include <ltlmp/sweep/runner.hpp>
#include <ltlmp/sweep/sweep_file.hpp>

#include "command.hpp"
#include "interrupt.hpp"
#include "output.hpp"

// Its own namespace: unity batches (LTLMP_UNITY) put commands in one file.
namespace ltlmp::cli::cmd_sweep {
namespace {

struct Options {
  std::string sweep, shard = "1/1", out, ompl_logs, db, plans;
  std::vector<std::string> inputs;
  bool quiet = false;
  bool allow_mixed = false;  // merge: records of several provenances
  bool dedupe = false;       // merge: a run's first record, the others dropped
  bool isolate = false;      // run: each run in a process of its own
  std::size_t memory_limit_mib = 0;  // run --isolate: RLIMIT_AS of each run's process
  double cpu_limit_s = -1;           // run --isolate: RLIMIT_CPU; < 0: 2 x the run's time limit + 30 s
};

sweep::Sweep load(const std::string& file) {
  try {
    return sweep::load_sweep_file(file);
  } catch (const sweep::SweepError& e) {
    throw BadInput(e.what());
  }
}

sweep::Shard shard_of(const std::string& text) {
  try {
    return sweep::parse_shard(text);
  } catch (const sweep::SweepError& e) {
    throw BadInput(e.what());
  }
}

int list(const Options& opt) {
  const auto sw = load(opt.sweep);
  const auto shard = shard_of(opt.shard);
  const auto runs = sweep::shard_runs(sw, shard);
  for (const auto* r : runs) fmt::print("{}\n", r->id);
  fmt::print(stderr, "sweep {}: {} runs, {} in shard {}\n", sw.name, sw.runs.size(), runs.size(), shard.str());
  return kExitOk;
}

int run(const Options& opt) {
  const auto sw = load(opt.sweep);
  const auto shard = shard_of(opt.shard);
  if (opt.out.empty()) throw BadInput("--out FILE is required (the shard's record file, JSON lines)");
  if (std::filesystem::is_directory(opt.out)) throw BadInput(fmt::format("--out {}: is a folder", opt.out));
  std::unique_ptr<sweep::RecordLog> log;
  try {
    log = std::make_unique<sweep::RecordLog>(opt.out);
  } catch (const sweep::RecordError& e) {
    throw BadInput(e.what());
  }
  if (log->torn_bytes() > 0)
    fmt::print(stderr, "sweep: {}: cut a torn last line ({} bytes: a run interrupted while it was written)\n",
               opt.out, log->torn_bytes());
  // Runs already recorded (by this shard or any other) are skipped; a record
  // of another sweep means the wrong file.
  std::set<std::string> done;
  std::set<std::string> ids;
  for (const auto& r : sw.runs) ids.insert(r.id);
  std::size_t line = 0;
  for (const auto& rec : log->existing()) {
    ++line;
    const std::string id = rec.value("id", std::string());
    if (rec.value("sweep", std::string()) != sw.name || !ids.contains(id))
      throw BadInput(fmt::format("{}:{}: a record of run '{}' of sweep '{}', not of {} (another sweep's file?)",
                                 opt.out, line, id, rec.value("sweep", std::string("?")), opt.sweep));
    done.insert(id);
  }
  if (!opt.isolate && (opt.memory_limit_mib > 0 || opt.cpu_limit_s >= 0))
    throw BadInput("--memory-limit and --cpu-limit are limits of each run's own process: they need --isolate");
  if (opt.cpu_limit_s == 0) throw BadInput("--cpu-limit: expected a positive number of seconds, not 0");
  const auto runs = sweep::shard_runs(sw, shard);
  std::size_t todo = 0;
  for (const auto* r : runs) todo += done.contains(r->id) ? 0 : 1;
  if (!opt.quiet)
    fmt::print(stderr, "sweep {}: shard {}: {} runs, {} already in {}, {} to run\n", sw.name, shard.str(),
               runs.size(), runs.size() - todo, opt.out, todo);
  const nlohmann::json machine = sweep::machine_info();
  sweep::Runner runner;
  if (!opt.plans.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_directory(opt.plans, ec))
      throw BadInput(fmt::format("--plans {}: not a folder (create it first)", opt.plans));
    runner.keep_plans(opt.plans);
  }
  const InterruptScope interrupt;
  std::size_t n = 0;
  for (const auto* r : runs) {
    if (done.contains(r->id)) continue;
    ++n;
    nlohmann::json rec;
    try {
      if (opt.isolate) {
        sweep::IsolationLimits limits;
        limits.memory_mib = opt.memory_limit_mib;
        // A run that ignores its cooperative time limit is killed at twice it.
        limits.cpu_s = opt.cpu_limit_s > 0 ? opt.cpu_limit_s : 2 * r->budget.time_limit_s + 30;
        rec = runner.run_isolated(sw, *r, limits, interrupt.flag());
      } else {
        rec = runner.run(sw, *r, interrupt.flag());
      }
    } catch (const sweep::SweepError& e) {
      throw BadInput(e.what());
    } catch (const std::length_error& e) {  // a product state wider than any node type (as `plan` says it)
      throw BadInput(fmt::format("run '{}': {}", r->id, e.what()));
    }
    if (interrupt.signal() != 0) {
      fmt::print(stderr, "sweep: interrupted ({}): run '{}' not recorded; start the shard again to resume\n",
                 interrupt.signal() == SIGINT ? "SIGINT" : "SIGTERM", r->id);
      return interrupt.exit_code(kExitOk);
    }
    rec["shard"] = shard.str();
    rec["machine"] = machine;
    try {
      log->append(rec);
    } catch (const sweep::RecordError& e) {
      throw BadInput(e.what());
    }
    if (!opt.quiet)
      fmt::print(stderr, "sweep {} {}: {}/{} {}: {}{}{} {:.3f} s\n", sw.name, shard.str(), n, todo, r->id,
                 rec["status"].get<std::string>(), rec["valid"].get<bool>() ? ", valid" : "",
                 rec.contains("signal") ? " (" + rec["signal"].get<std::string>() + ")" : std::string(),
                 rec["wall"].get<double>());
  }
  return kExitOk;
}

int merge(const Options& opt) {
  const auto sw = load(opt.sweep);
  if (opt.inputs.empty()) throw BadInput("no record files to merge");
  check_outputs({{"--out", opt.out}, {"--db", opt.db}});
  // --ompl-logs: a folder, or one to make (after the check) in a folder that exists.
  if (!opt.ompl_logs.empty()) {
    const std::filesystem::path d(opt.ompl_logs);
    const auto parent = d.has_parent_path() ? d.parent_path() : std::filesystem::path(".");
    if (std::filesystem::exists(d) ? !std::filesystem::is_directory(d) : !std::filesystem::is_directory(parent))
      throw BadInput(fmt::format("--ompl-logs {}: not a folder, nor one that can be made", opt.ompl_logs));
  }
  std::vector<std::filesystem::path> files(opt.inputs.begin(), opt.inputs.end());
  sweep::MergeResult m;
  try {
    sweep::MergeOptions mo;
    mo.allow_mixed = opt.allow_mixed;
    mo.dedupe = opt.dedupe;
    m = sweep::merge_records(sw, files, mo);
  } catch (const sweep::RecordError& e) {
    throw BadInput(e.what());
  }
  if (!m.complete()) {
    fmt::print(stderr, "ltlmp sweep merge: {}: {}\n", sw.name, m.describe());
    return kExitNoPlan;
  }
  if (!opt.out.empty()) write_output(opt.out, sweep::to_json_lines(m.records));
  if (!opt.ompl_logs.empty()) {
    std::error_code ec;
    std::filesystem::create_directory(opt.ompl_logs, ec);
    if (ec) throw BadInput(fmt::format("--ompl-logs {}: {}", opt.ompl_logs, ec.message()));
  }
  std::vector<std::filesystem::path> logs;
  if (!opt.ompl_logs.empty() || !opt.db.empty()) {
    const auto ompl = sweep::ompl_logs(sw, m.records);
    const std::filesystem::path dir(opt.ompl_logs);
    std::filesystem::path tmpdir;
    if (dir.empty()) {  // --db alone: the logs only on the way
      tmpdir = std::filesystem::temp_directory_path() / fmt::format("ltlmp-sweep-{}", ::getpid());
      std::filesystem::create_directories(tmpdir);
    }
    for (const auto& l : ompl) {
      logs.push_back((dir.empty() ? tmpdir : dir) / l.file_name);
      write_output(logs.back().string(), l.text);
    }
    if (!opt.db.empty()) {
      try {
        sweep::ompl_logs_to_sqlite(logs, opt.db);
      } catch (const sweep::OmplLogError& e) {
        throw BadInput(e.what());
      }
    }
    if (!tmpdir.empty()) std::filesystem::remove_all(tmpdir);
  }
  if (!opt.quiet)
    fmt::print("sweep {}: {} runs, each recorded once{}{}{}\n", sw.name, m.records.size(),
               m.dropped ? fmt::format(" ({} later records of them dropped: --dedupe)", m.dropped) : std::string(),
               opt.ompl_logs.empty() ? "" : fmt::format("; {} OMPL logs in {}", logs.size(), opt.ompl_logs),
               opt.db.empty() ? "" : fmt::format("; database {}", opt.db));
  return kExitOk;
}

int ompl_db(const Options& opt) {
  if (opt.inputs.empty()) throw BadInput("no OMPL benchmark logs given");
  check_outputs({{"--db", opt.db}});
  std::vector<std::filesystem::path> logs(opt.inputs.begin(), opt.inputs.end());
  try {
    sweep::ompl_logs_to_sqlite(logs, opt.db);
  } catch (const sweep::OmplLogError& e) {
    throw BadInput(e.what());
  }
  if (!opt.quiet) fmt::print("{} logs -> {}\n", logs.size(), opt.db);
  return kExitOk;
}

Runner setup(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  app.require_subcommand(1);
  auto* l = app.add_subcommand("list", "print the runs of a sweep (or of one shard), one id a line");
  l->add_option("sweep", opt->sweep, "sweep file (YAML, docs/benchmarking.md)")->required();
  l->add_option("--shard", opt->shard, "I/N: the runs whose slot (place in the order of their ids' hashes) s has s mod N = I - 1 (default 1/1)");
  auto* r = app.add_subcommand("run", "run one shard of a sweep, appending one record per run to --out");
  r->add_option("sweep", opt->sweep, "sweep file (YAML, docs/benchmarking.md)")->required();
  r->add_option("--shard", opt->shard, "I/N: the runs whose slot (place in the order of their ids' hashes) s has s mod N = I - 1 (default 1/1)");
  r->add_option("--out", opt->out, "the shard's record file (JSON lines); runs already in it are skipped")
      ->required();
  r->add_flag("-q,--quiet", opt->quiet, "no progress on stderr");
  r->add_option("--plans", opt->plans,
                "folder to keep each run's plan file in (docs/plan-format.md), named INDEX_ID.json; the record's "
                "plan_file names it");
  r->add_flag("--isolate", opt->isolate,
              "run each run in a process of its own: a crash, an allocation past --memory-limit or a kill "
              "is recorded (status crashed, out_of_memory, killed) and the shard goes on");
  r->add_option("--memory-limit", opt->memory_limit_mib,
                "with --isolate: each run's address space in MiB (RLIMIT_AS; includes the scene loaded before it)")
      ->check(CLI::PositiveNumber);
  r->add_option("--cpu-limit", opt->cpu_limit_s,
                "with --isolate: each run's CPU seconds (RLIMIT_CPU; default twice its time limit + 30)")
      ->check(CLI::NonNegativeNumber);
  auto* m = app.add_subcommand("merge", "check that every run is recorded once; write the merged records, "
                                         "OMPL benchmark logs and Planner Arena's database");
  m->add_option("sweep", opt->sweep, "sweep file (YAML)")->required();
  m->add_option("records", opt->inputs, "the shards' record files")->required();
  m->add_option("--out", opt->out, "merged records (JSON lines, in sweep order)");
  m->add_option("--ompl-logs", opt->ompl_logs, "folder for the OMPL benchmark logs, one per experiment");
  m->add_option("--db", opt->db, "SQLite database for Planner Arena (ompl_benchmark_statistics.py's schema)");
  m->add_flag("-q,--quiet", opt->quiet, "print nothing on stdout");
  m->add_flag("--allow-mixed", opt->allow_mixed,
              "merge records of different provenance (another ltlmp revision, edited scenario or geometry files)");
  m->add_flag("--dedupe", opt->dedupe,
              "keep the first record of a run recorded more than once (shards written twice by an interrupted resume)");
  auto* d = app.add_subcommand("ompl-db", "read OMPL benchmark logs into Planner Arena's SQLite database");
  d->add_option("logs", opt->inputs, "OMPL benchmark log files")->required();
  d->add_option("--db", opt->db, "the database to write (replaced whole)")->required();
  d->add_flag("-q,--quiet", opt->quiet, "print nothing on stdout");
  return [opt, l, r, m, d]() -> int {
    if (l->parsed()) return list(*opt);
    if (r->parsed()) return run(*opt);
    if (m->parsed()) return merge(*opt);
    if (d->parsed()) return ompl_db(*opt);
    throw BadInput("expected one of: list, run, merge, ompl-db");
  };
}

const Registration reg{"sweep", "benchmark sweeps: shards, records, OMPL logs (docs/benchmarking.md)", setup};

}  // namespace
}  // namespace ltlmp::cli::cmd_sweep
