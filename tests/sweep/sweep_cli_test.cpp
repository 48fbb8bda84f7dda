// `ltlmp sweep`: bad input ends in one line on stderr and exit 2; an
// incomplete merge in exit 1; list prints a shard's runs.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "run_cli.hpp"

namespace {

namespace fs = std::filesystem;
using ltlmp::test::run_ltlmp;

const std::string kCliTiny = std::string(LTLMP_SOURCE_DIR) + "/tests/sweep/data/tiny.yaml";

fs::path cli_scratch(const std::string& name) {
  const fs::path d = fs::path(LTLMP_BINARY_DIR) / "test-sweep-cli" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Lines that are run ids (run_ltlmp mixes stderr into the output).
std::size_t cli_lines(const std::string& s) {
  std::size_t n = 0;
  for (std::size_t b = 0, e; (e = s.find('\n', b)) != std::string::npos; b = e + 1)
    n += s.substr(b, e - b).find("|seed=") != std::string::npos ? 1 : 0;
  return n;
}

}  // namespace

TEST_CASE("sweep list prints every run of a shard, one id a line", "[sweep][cli]") {
  auto r = run_ltlmp("sweep list " + kCliTiny);
  CHECK(r.rc == 0);
  CHECK(cli_lines(r.out) == 30);
  r = run_ltlmp("sweep list " + kCliTiny + " --shard 4/4");
  CHECK(r.rc == 0);
  CHECK(cli_lines(r.out) == 7);  // 30 runs in 4 shards: 8, 8, 7, 7
  CHECK_THAT(r.out, Catch::Contains("sweep tiny: 30 runs, 7 in shard 4/4"));
}

TEST_CASE("sweep: every bad input is exit 2 with one line that says what", "[sweep][cli]") {
  const fs::path d = cli_scratch("bad");
  std::ofstream(d / "malformed.yaml") << "name: x\nscenes: [{file: baxter.yaml\n";
  std::ofstream(d / "unknown_scene.yaml") << "name: x\nscenes: [{file: nowhere.yaml, tasks: [a]}]\n";
  std::ofstream(d / "unknown_planner.yaml") << "name: x\nscenario_dir: " << LTLMP_SOURCE_DIR
                                            << "/data/scenarios\nscenes: [{file: baxter.yaml, tasks: [phi4]}]\n"
                                               "planners: [RRTStar2]\n";
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"sweep run " + (d / "malformed.yaml").string() + " --out " + (d / "o.jsonl").string(), "not valid YAML"},
      {"sweep run " + (d / "unknown_scene.yaml").string() + " --out " + (d / "o.jsonl").string(), "nowhere.yaml"},
      {"sweep run " + (d / "unknown_planner.yaml").string() + " --out " + (d / "o.jsonl").string(),
       "planners: unknown value 'RRTStar2'"},
      {"sweep run " + kCliTiny + " --shard 5/4 --out " + (d / "o.jsonl").string(), "--shard '5/4': expected I/N"},
      {"sweep run " + kCliTiny + " --shard 1 --out " + (d / "o.jsonl").string(), "--shard '1': expected I/N"},
      {"sweep list " + (d / "absent.yaml").string(), "cannot read the sweep file"},
      {"sweep run " + kCliTiny + " --out " + d.string(), "is a folder"},
      {"sweep run " + kCliTiny + " --out /nonexistent/dir/o.jsonl", "cannot write '/nonexistent/dir/o.jsonl'"},
      {"sweep merge " + kCliTiny + " " + (d / "absent.jsonl").string(), "no such record file"},
      {"sweep ompl-db " + (d / "malformed.yaml").string() + " --db " + (d / "x.db").string(),
       "malformed.yaml:1: expected 'Experiment NAME'"},
      {"sweep frobnicate", ""},
  };
  for (const auto& c : cases) {
    INFO(c.args);
    const auto r = run_ltlmp(c.args);
    CHECK(r.rc == 2);
    CHECK_THAT(r.out, Catch::Contains(c.message));
    CHECK_THAT(r.out, !Catch::Contains("internal error") && !Catch::Contains("terminate"));
  }
}

TEST_CASE("sweep run refuses another sweep's record file, and the merge of a partial sweep is exit 1", "[sweep][cli]") {
  const fs::path d = cli_scratch("foreign");
  std::ofstream(d / "other.jsonl") << "{\"sweep\":\"other\",\"id\":\"x\"}\n";
  auto r = run_ltlmp("sweep run " + kCliTiny + " --out " + (d / "other.jsonl").string());
  CHECK(r.rc == 2);
  CHECK_THAT(r.out, Catch::Contains("other.jsonl:1: a record of run 'x' of sweep 'other'"));

  // Two runs only: the merge names the 28 others (the first five).
  r = run_ltlmp("sweep list " + kCliTiny + " --shard 1/15");
  REQUIRE(cli_lines(r.out) == 2);
  r = run_ltlmp("sweep run " + kCliTiny + " --shard 1/15 -q --out " + (d / "part.jsonl").string());
  REQUIRE(r.rc == 0);
  r = run_ltlmp("sweep merge " + kCliTiny + " " + (d / "part.jsonl").string() + " --out " + (d / "m.jsonl").string());
  CHECK(r.rc == 1);
  CHECK_THAT(r.out, Catch::Contains("tiny: 28 runs missing: '") && Catch::Contains("and 23 more"));
  CHECK_FALSE(fs::exists(d / "m.jsonl"));
}

TEST_CASE("sweep merge of a complete sweep writes the records, the logs (making their folder) and the database",
          "[sweep][cli]") {
  const fs::path d = cli_scratch("complete");
  auto r = run_ltlmp("sweep run " + kCliTiny + " -q --out " + (d / "all.jsonl").string());
  REQUIRE(r.rc == 0);
  std::ofstream(d / "file") << "x";
  r = run_ltlmp("sweep merge " + kCliTiny + " " + (d / "all.jsonl").string() + " --ompl-logs " + (d / "file").string());
  CHECK(r.rc == 2);
  CHECK_THAT(r.out, Catch::Contains("--ompl-logs " + (d / "file").string() + ": not a folder"));
  r = run_ltlmp("sweep merge " + kCliTiny + " " + (d / "all.jsonl").string() + " --ompl-logs " +
                (d / "nowhere" / "logs").string());
  CHECK(r.rc == 2);
  r = run_ltlmp("sweep merge " + kCliTiny + " " + (d / "all.jsonl").string() + " --out " + (d / "m.jsonl").string() +
                " --ompl-logs " + (d / "logs").string() + " --db " + (d / "b.db").string());
  REQUIRE(r.rc == 0);
  CHECK_THAT(r.out, Catch::Contains("sweep tiny: 30 runs, each recorded once; 3 OMPL logs in"));
  CHECK(fs::exists(d / "logs" / "tiny.blocker.serve.q1.t60.log"));
  CHECK(fs::file_size(d / "b.db") > 0);
  std::ifstream in(d / "m.jsonl");
  std::size_t n = 0;
  for (std::string l; std::getline(in, l);) n += l.find("\"sweep\":\"tiny\"") != std::string::npos ? 1 : 0;
  CHECK(n == 30);
}
