// OMPL benchmark logs of merged records, and their SQLite database with the
// tables and columns Planner Arena reads (ompl_benchmark_statistics.py's
// schema). OMPL's own script reads the same logs in tests/sweep_shell/parallel_test.sh.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include <sqlite3.h>

#include <ltlmp/sweep/ompl_log.hpp>
#include <ltlmp/sweep/sweep_file.hpp>

#include "scratch.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path scratch(const std::string& name) { return ltlmp::test::scratch_dir("test-sweep", name); }

const fs::path kTiny = fs::path(LTLMP_SOURCE_DIR) / "tests/sweep/data/tiny.yaml";

// Records shaped as the runner writes them, without running anything.
std::vector<json> fake_records(const ltlmp::sweep::Sweep& sw) {
  std::vector<json> out;
  for (const auto& r : sw.runs) {
    const bool solved = r.seed != 2;
    out.push_back({{"sweep", sw.name}, {"run", r.index}, {"id", r.id}, {"scene", r.scene},
                   {"scenario", r.scenario.filename().string()}, {"task", r.task}, {"formula", "F(x)"},
                   {"abstraction", r.abstraction}, {"search", r.search}, {"planner", r.planner}, {"reuse", r.reuse},
                   {"query_time", r.budget.query_time_s}, {"time_limit", r.budget.time_limit_s}, {"seed", r.seed},
                   {"status", solved ? "solved" : "timeout"}, {"valid", solved}, {"t_task", 0.25}, {"t_motion", 0.5},
                   {"wall", 0.75 + r.seed}, {"iterations", 1}, {"queries", 4}, {"cost", solved ? json(7.0) : json()},
                   {"steps", 12}, {"product_nodes", 100}, {"expanded", 50}, {"peak_rss_mib", 30.5 + r.seed},
                   {"joint_length", r.motions() && solved ? json(3.5) : json()}, {"tool_distance", json()},
                   {"started", "2026-12-17T05:39:05Z"},
                   {"machine", {{"host", "node1"}, {"cpu", "CPU"}, {"cores", 2}, {"memory_mib", 1024}, {"kernel", "Linux"}}}});
  }
  return out;
}

struct Sql {
  explicit Sql(const fs::path& p) { REQUIRE(sqlite3_open_v2(p.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK); }
  ~Sql() { sqlite3_close(db); }
  std::vector<std::vector<std::string>> rows(const std::string& sql) {
    sqlite3_stmt* st = nullptr;
    REQUIRE(sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr) == SQLITE_OK);
    std::vector<std::vector<std::string>> out;
    while (sqlite3_step(st) == SQLITE_ROW) {
      std::vector<std::string> row;
      for (int i = 0; i < sqlite3_column_count(st); ++i) {
        const auto* t = sqlite3_column_text(st, i);
        row.emplace_back(t ? reinterpret_cast<const char*>(t) : "NULL");
      }
      out.push_back(std::move(row));
    }
    sqlite3_finalize(st);
    return out;
  }
  std::set<std::string> columns(const std::string& table) {
    std::set<std::string> out;
    for (const auto& r : rows("PRAGMA table_info(" + table + ")")) out.insert(r[1]);
    return out;
  }
  sqlite3* db = nullptr;
};

}  // namespace

TEST_CASE("one OMPL log per experiment, in the format ompl::tools::Benchmark writes", "[sweep][ompl]") {
  const auto sw = ltlmp::sweep::load_sweep_file(kTiny);
  const auto logs = ltlmp::sweep::ompl_logs(sw, fake_records(sw));
  REQUIRE(logs.size() == 3);  // Baxter phi4, PR2-1 phi1, blocker serve
  CHECK(logs[0].file_name == "tiny.Baxter.phi4.q1.t60.log");
  CHECK(logs[1].experiment == "tiny:PR2-1:phi1:q=1:t=60");
  const std::string& t = logs[2].text;
  CHECK(t.rfind("ltlmp version 0.1.0\nExperiment tiny:blocker:serve:q=1:t=60\n2 experiment properties\n", 0) == 0);
  CHECK_THAT(t, Catch::Contains("\nRunning on node1\nStarting at 2026-12-17 05:39:05\n<<<|\n"));
  CHECK_THAT(t, Catch::Contains("|>>>\n<<<|\nnode1: CPU, 2 cores, 1024 MiB, Linux\n|>>>\n1 is the random seed\n"
                                "60 seconds per run\n0 MB per run\n3 runs per planner\n"));
  CHECK_THAT(t, Catch::Contains("1 enum type\nplan_status|solved|infeasible|timeout|stopped|crashed|out_of_memory|"
                                "killed\n2 planners\n"
                                "manipulation/dijkstra/RRTConnect\n4 common properties\nabstraction = manipulation\n"));
  CHECK_THAT(t, Catch::Contains("15 properties for each run\ncorrect solution BOOLEAN\ncost REAL\n"
                                "iterations INTEGER\nmemory REAL\nmotion time REAL\n"));
  // Seed 2 timed out: solved 0, no cost and no path length (empty = NULL).
  CHECK_THAT(t, Catch::Contains("3 runs\n1; 7; 1; 31.5; 0.5; 0; 100; 4; 1; 3.5; 1; 12; 0.25; 1.75; ; \n"
                                "0; ; 1; 32.5; 0.5; 2; 100; 4; 2; ; 0; 12; 0.25; 2.75; ; \n"));
  CHECK(t.substr(t.size() - 2) == ".\n");
}

TEST_CASE("the logs convert into Planner Arena's SQLite database", "[sweep][ompl]") {
  const auto sw = ltlmp::sweep::load_sweep_file(kTiny);
  const fs::path d = scratch("ompl-db");
  std::vector<fs::path> files;
  for (const auto& l : ltlmp::sweep::ompl_logs(sw, fake_records(sw))) {
    files.push_back(d / l.file_name);
    std::ofstream(files.back()) << l.text;
  }
  ltlmp::sweep::ompl_logs_to_sqlite(files, d / "benchmark.db");
  Sql db(d / "benchmark.db");
  std::set<std::string> tables;
  for (const auto& r : db.rows("SELECT name FROM sqlite_master WHERE type IN ('table', 'view')")) tables.insert(r[0]);
  for (const char* t : {"experiments", "plannerConfigs", "enums", "runs", "progress", "bestPlannerConfigs",
                        "bestPlannerConfigsPerExperiment"})
    CHECK(tables.contains(t));
  const auto exp = db.columns("experiments");
  for (const char* c : {"id", "name", "totaltime", "timelimit", "memorylimit", "runcount", "version", "hostname",
                        "cpuinfo", "date", "seed", "setup", "query_time", "time_limit"})
    CHECK(exp.contains(c));
  CHECK(db.columns("plannerConfigs") == std::set<std::string>{"id", "name", "settings"});
  CHECK(db.columns("enums") == std::set<std::string>{"name", "value", "description"});
  const auto runs = db.columns("runs");
  for (const char* c : {"id", "experimentid", "plannerid", "time", "solved", "correct_solution", "plan_status",
                        "iterations", "queries", "solution_length", "task_time", "motion_time", "seed"})
    CHECK(runs.contains(c));
  CHECK(db.columns("progress") == std::set<std::string>{"runid", "time"});

  CHECK(db.rows("SELECT COUNT(*) FROM experiments")[0][0] == "3");
  CHECK(db.rows("SELECT COUNT(*) FROM runs")[0][0] == "30");
  CHECK(db.rows("SELECT COUNT(*) FROM plannerConfigs")[0][0] == "6");  // 4 task-level + 2 motion configurations
  CHECK(db.rows("SELECT version, hostname, runcount FROM experiments WHERE name = 'tiny:blocker:serve:q=1:t=60'") ==
        std::vector<std::vector<std::string>>{{"ltlmp 0.1.0", "node1", "3"}});
  CHECK(db.rows("SELECT description FROM enums WHERE name = 'plan_status' ORDER BY value") ==
        std::vector<std::vector<std::string>>{
            {"solved"}, {"infeasible"}, {"timeout"}, {"stopped"}, {"crashed"}, {"out_of_memory"}, {"killed"}});
  // Typed as the script's ALTER TABLE makes them; NULL where the log is empty.
  CHECK(db.rows("SELECT typeof(time), typeof(solved), typeof(cost) FROM runs WHERE seed = 2 LIMIT 1") ==
        std::vector<std::vector<std::string>>{{"real", "integer", "null"}});
  CHECK(db.rows("SELECT AVG(solved) FROM runs")[0][0].rfind("0.666", 0) == 0);
  CHECK(db.rows("SELECT COUNT(*) FROM bestPlannerConfigs")[0][0] == "6");
}

TEST_CASE("a malformed log is refused with its file and line", "[sweep][ompl]") {
  const fs::path d = scratch("ompl-bad");
  std::ofstream(d / "bad.log") << "OMPL version 1.5.2\nExperiment x\nRunning on h\nStarting at now\nnot a block\n";
  try {
    ltlmp::sweep::ompl_logs_to_sqlite({d / "bad.log"}, d / "bad.db");
    FAIL("accepted");
  } catch (const ltlmp::sweep::OmplLogError& e) {
    CHECK_THAT(e.what(), Catch::Contains("bad.log:5: expected '<<<|'"));
  }
  CHECK_FALSE(fs::exists(d / "bad.db"));
  std::ofstream(d / "count.log") << "OMPL version 1.5.2\nExperiment x\nmany experiment properties\nRunning on h\n";
  try {
    ltlmp::sweep::ompl_logs_to_sqlite({d / "count.log"}, d / "bad.db");
    FAIL("accepted");
  } catch (const ltlmp::sweep::OmplLogError& e) {
    CHECK_THAT(e.what(), Catch::Contains("count.log:3: 'many': expected a count of experiment properties"));
  }
}

TEST_CASE("scene names that read alike in a file name still get a log each", "[sweep][ompl]") {
  const fs::path d = scratch("ompl-alike");
  std::ofstream(d / "alike.yaml") << "name: alike\nscenario_dir: " << LTLMP_SOURCE_DIR
                                  << "/data/scenarios\nscenes:\n  - {name: \"x y\", file: baxter.yaml, tasks: [phi4], "
                                     "planners: [none]}\n  - {name: x_y, file: baxter.yaml, tasks: [phi4], planners: [none]}\n";
  const auto sw = ltlmp::sweep::load_sweep_file(d / "alike.yaml");
  const auto logs = ltlmp::sweep::ompl_logs(sw, fake_records(sw));
  REQUIRE(logs.size() == 2);
  CHECK(logs[0].file_name == "alike.x_y.phi4.q1.t60.log");
  CHECK(logs[1].file_name == "alike.x_y.phi4.q1.t60.2.log");
  CHECK(logs[0].experiment != logs[1].experiment);
}
