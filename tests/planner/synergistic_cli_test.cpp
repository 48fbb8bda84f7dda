// `ltlmp plan` end to end: exit codes 0 / 1 / 2, the summary and the plan
// JSON (contracts §3, §5). Needs the ltlmp target built (warns otherwise).
#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>

#include <ltlmp/planner/plan_file.hpp>

namespace {
struct Run {
  int rc;
  std::string out;  // stdout and stderr
};
const std::string& exe() {
  static const std::string e = LTLMP_EXE;
  return e;
}
bool have_exe() {
  // Built with the test (add_dependencies in CMakeLists.txt): missing is a failure.
  REQUIRE(std::filesystem::exists(exe()));
  return true;
}
Run run(const std::string& args) {
  const std::string cmd = exe() + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p);
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}
std::string data(const std::string& f) { return std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/" + f; }
std::string tmp(const std::string& f) {
  auto dir = std::filesystem::path(LTLMP_BINARY_DIR) / "synergistic_cli_test";
  std::filesystem::create_directories(dir);
  return (dir / f).string();
}
}  // namespace

TEST_CASE("ltlmp plan: Baxter trash_can solved, summary and plan JSON", "[planner][cli]") {
  if (!have_exe()) return;
  const auto json = tmp("trash_can.json");
  auto r = run("plan " + data("baxter.yaml") + " --task trash_can --time-limit 20 --json " + json);
  INFO(r.out);
  REQUIRE(r.rc == 0);
  CHECK(r.out.find("plan baxter: solved") != std::string::npos);
  CHECK(r.out.find("iterations 1") != std::string::npos);
  CHECK(r.out.find("grasp can at L2") != std::string::npos);
  auto p = ltlmp::planner::read_plan_file(json);
  REQUIRE(p);
  CHECK(p.plan->status == "solved");
  CHECK(p.plan->cost == 3.0);
  CHECK(p.plan->joints.size() == 7);
  CHECK(p.plan->motions.size() == 2);
  CHECK(p.plan->stats.iterations == 1);
}

TEST_CASE("ltlmp plan: infeasible exits 1, bad input exits 2", "[planner][cli]") {
  if (!have_exe()) return;
  auto inf = run("plan " + data("baxter.yaml") + " --formula 'F(can@cus1 & snack@cus1)' --json " + tmp("inf.json"));
  CHECK(inf.rc == 1);
  CHECK(inf.out.find("infeasible") != std::string::npos);
  auto p = ltlmp::planner::read_plan_file(tmp("inf.json"));
  REQUIRE(p);
  CHECK(p.plan->status == "infeasible");
  CHECK_FALSE(p.plan->cost.has_value());

  for (const std::string& args :
       {"plan " + data("baxter.yaml"), "plan " + data("baxter.yaml") + " --task nope",
        "plan " + data("baxter.yaml") + " --task phi4 --planner NoSuchPlanner",
        "plan " + data("baxter.yaml") + " --task phi4 --time-limit 0",
        "plan " + data("baxter.yaml") + " --formula 'F(ghost@cus1)'"}) {
    auto r = run(args);
    INFO(args << "\n" << r.out);
    CHECK(r.rc == 2);
    CHECK(r.out.find("ltlmp plan") != std::string::npos);
  }
  // a scenario without geometry: a clear error
  const std::string s = tmp("nogeo.yaml");
  {
    std::FILE* f = std::fopen(s.c_str(), "w");
    REQUIRE(f);
    std::fputs("name: nogeo\nlocations:\n  - {name: L1, labels: [a]}\n  - {name: L2}\nobjects:\n  - {name: can, at: L1}\n", f);
    std::fclose(f);
  }
  auto r = run("plan " + s + " --formula 'F(can@L2)'");
  INFO(r.out);
  CHECK(r.rc == 2);
  CHECK(r.out.find("no `geometry:`") != std::string::npos);
}
