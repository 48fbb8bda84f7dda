// `ltlmp plan` end to end: exit codes 0 / 1 / 2, the summary and the plan
// JSON (contracts §3, §5).
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <string>
#include "run_cli.hpp"

#include <ltlmp/planner/plan_file.hpp>

namespace {
using Run = ltlmp::test::CliRun;
Run run(const std::string& args) { return ltlmp::test::run_ltlmp(args); }
std::string cli_data(const std::string& f) { return std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/" + f; }
std::string cli_tmp(const std::string& f) {
  auto dir = std::filesystem::path(LTLMP_BINARY_DIR) / "synergistic_cli_test";
  std::filesystem::create_directories(dir);
  return (dir / f).string();
}
}  // namespace

TEST_CASE("ltlmp plan: Baxter trash_can solved, summary and plan JSON", "[planner][cli]") {
  const auto json = cli_tmp("trash_can.json");
  auto r = run("plan " + cli_data("baxter.yaml") + " --task trash_can --time-limit 20 --json " + json);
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
  auto inf = run("plan " + cli_data("baxter.yaml") + " --formula 'F(can@cus1 & snack@cus1)' --json " + cli_tmp("inf.json"));
  CHECK(inf.rc == 1);
  CHECK(inf.out.find("infeasible") != std::string::npos);
  auto p = ltlmp::planner::read_plan_file(cli_tmp("inf.json"));
  REQUIRE(p);
  CHECK(p.plan->status == "infeasible");
  CHECK_FALSE(p.plan->cost.has_value());

  for (const std::string& args :
       {"plan " + cli_data("baxter.yaml"), "plan " + cli_data("baxter.yaml") + " --task nope",
        "plan " + cli_data("baxter.yaml") + " --task phi4 --planner NoSuchPlanner",
        "plan " + cli_data("baxter.yaml") + " --task phi4 --time-limit 0",
        "plan " + cli_data("baxter.yaml") + " --task phi4 --motion-reuse bogus",
        "plan " + cli_data("baxter.yaml") + " --formula 'F(ghost@cus1)'"}) {
    auto r = run(args);
    INFO(args << "\n" << r.out);
    CHECK(r.rc == 2);
    CHECK(r.out.find("ltlmp plan") != std::string::npos);
  }
  // a scenario without geometry: a clear error
  const std::string s = cli_tmp("nogeo.yaml");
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

TEST_CASE("ltlmp plan --semantics ltlf: a finite task with G plans with motions and validates", "[planner][cli]") {
  // The co-safe phi1 guide parks the snack on B1 (cus2) to free A1; "never on
  // a cus2 location" makes the planner put it elsewhere.
  const auto json = cli_tmp("ltlf.json");
  auto r = run("plan " + cli_data("pr2_1.yaml") + " --semantics ltlf --formula 'F(drink1@cus1) & G(!snack@cus2)' --json " +
               json);
  INFO(r.out);
  REQUIRE(r.rc == 0);
  auto p = ltlmp::planner::read_plan_file(json);
  REQUIRE(p);
  CHECK(p.plan->semantics == "ltlf");
  CHECK_FALSE(p.plan->motions.empty());
  for (const auto& st : p.plan->steps)
    for (const auto& [o, at] : st.objects)
      if (o == "snack") CHECK((at != "B1" && at != "B2"));
  auto v = run("validate " + cli_data("pr2_1.yaml") + " " + json);
  INFO(v.out);
  CHECK(v.rc == 0);
  // The same formula is refused as co-safe (G is not co-safe), exit 2.
  auto c = run("plan " + cli_data("pr2_1.yaml") + " --formula 'F(drink1@cus1) & G(!snack@cus2)'");
  CHECK(c.rc == 2);
}

TEST_CASE("ltlmp plan --motion-reuse roadmap: solved and the plan validates", "[planner][cli]") {
  const auto json = cli_tmp("roadmap.json");
  auto r = run("plan " + cli_data("blocker.yaml") + " --task serve --motion-reuse roadmap --json " + json);
  INFO(r.out);
  REQUIRE(r.rc == 0);
  CHECK(r.out.find("roadmap+RRTConnect motion planner") != std::string::npos);
  auto v = run("validate " + cli_data("blocker.yaml") + " " + json);
  INFO(v.out);
  CHECK(v.rc == 0);
  // A bad mode is named in the message, exit 2.
  auto bad = run("plan " + cli_data("blocker.yaml") + " --task serve --motion-reuse lazy");
  INFO(bad.out);
  CHECK(bad.rc == 2);
  CHECK(bad.out.find("--motion-reuse lazy") != std::string::npos);
  CHECK(bad.out.find("'lazy'") != std::string::npos);
}
