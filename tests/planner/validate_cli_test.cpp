// `ltlmp validate` end to end: exit codes 0 / 1 / 2 and messages, on plans
// written by `ltlmp task-plan --json` itself.
#include "validate_support.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include "run_cli.hpp"

using namespace ltlmp::planner;
using namespace ltlmp::planner::test;

namespace {
using Run = ltlmp::test::CliRun;
Run validate_run(const std::string& args) { return ltlmp::test::run_ltlmp(args); }
std::string validate_tmp(const std::string& f) {
  auto dir = std::filesystem::path(LTLMP_BINARY_DIR) / "validate_cli_test";
  std::filesystem::create_directories(dir);
  return (dir / f).string();
}
std::string write(const std::string& f, const std::string& text) {
  const std::string p = validate_tmp(f);
  std::ofstream(p) << text;
  return p;
}
}  // namespace

TEST_CASE("ltlmp validate: task-plan output is valid (exit 0)", "[validate][cli]") {
  for (const char* a : {"manipulation", "naive"}) {
    const std::string json = validate_tmp(std::string("phi4_") + a + ".json");
    auto t = validate_run("task-plan " + data("baxter.yaml") + " --task phi4 -q --abstraction " + a + " --json " + json);
    REQUIRE(t.rc == 0);
    auto r = validate_run("validate " + data("baxter.yaml") + " " + json);
    INFO(r.out);
    CHECK(r.rc == 0);
    CHECK(r.out == "valid: 36 steps, 0 motions (task level only: the plan has no motions)\n");
  }
  const std::string json = validate_tmp("phi2.json");
  REQUIRE(validate_run("task-plan " + data("pr2_1.yaml") + " --task phi2 -q --json " + json).rc == 0);
  auto r = validate_run("validate " + data("pr2_1.yaml") + " " + json + " --resolution 0.02");
  INFO(r.out);
  CHECK(r.rc == 0);
}

TEST_CASE("ltlmp validate: invalid plans exit 1, one problem per line", "[validate][cli]") {
  const std::string json = validate_tmp("phi4.json");
  REQUIRE(validate_run("task-plan " + data("baxter.yaml") + " --task phi4 -q --json " + json).rc == 0);
  auto plan = read_plan_file(json);
  REQUIRE(plan);
  PlanFile p = *plan.plan;
  p.cost = 3;
  p.steps[20].ee = "L4";
  p.steps[19].ee = "L4";
  const std::string bad = write("phi4_bad.json", to_json(p));
  auto r = validate_run("validate " + data("baxter.yaml") + " " + bad);
  INFO(r.out);
  CHECK(r.rc == 1);
  CHECK(r.out.rfind("step 20: PLACE at L4 onto an occupied location (can is there)\n", 0) == 0);
  CHECK(r.out.find("plan: cost 3 but the steps cost 15") != std::string::npos);
  CHECK(r.out.find("invalid: ") != std::string::npos);
}

TEST_CASE("ltlmp validate: bad input exits 2", "[validate][cli]") {
  const std::string json = validate_tmp("phi4_ok.json");
  REQUIRE(validate_run("task-plan " + data("baxter.yaml") + " --task phi4 -q --json " + json).rc == 0);
  // Unreadable or malformed plan file: plan_file's message naming the key.
  auto r = validate_run("validate " + data("baxter.yaml") + " " + validate_tmp("missing.json"));
  CHECK(r.rc == 2);
  r = validate_run("validate " + data("baxter.yaml") + " " + write("malformed.json", "{\"status\": \"solved\", \"formula\": \"F(can@L1)\", \"steps\": 3}"));
  INFO(r.out);
  CHECK(r.rc == 2);
  CHECK(r.out.find("malformed.json: semantics: missing") != std::string::npos);
  CHECK(validate_run("validate " + data("baxter.yaml") + " " + write("broken.json", "{\"status\": ")).rc == 2);
  // Unreadable scenario.
  r = validate_run("validate " + validate_tmp("missing.yaml") + " " + json);
  CHECK(r.rc == 2);
  r = validate_run("validate " + write("bad.yaml", "name: x\nlocations: 3\n") + " " + json);
  CHECK(r.rc == 2);
  // Bad option.
  r = validate_run("validate " + data("baxter.yaml") + " " + json + " --resolution 0");
  CHECK(r.rc == 2);
  // A plan with motions against a scenario without geometry.
  auto plan = read_plan_file(json);
  REQUIRE(plan);
  PlanFile p = *plan.plan;
  p.joints = {"j1"};
  p.motions = {{0, 1, std::nullopt, {{0.0}, {0.1}}}};
  const std::string with_motions = write("with_motions.json", to_json(p));
  const std::string task_only = write("task_only.yaml",
                                      "name: baxter-task\n"
                                      "locations:\n"
                                      "  - {name: L1, labels: [cus1]}\n  - {name: L2, labels: [cus2]}\n"
                                      "  - {name: L3, labels: [cus2]}\n  - {name: L4, labels: [trash]}\n"
                                      "  - {name: L5, labels: [trash]}\n  - {name: L6, labels: [trash]}\n"
                                      "objects:\n  - {name: can, at: L2}\n  - {name: snack, at: L5}\n"
                                      "  - {name: tipjar, at: L6}\n");
  REQUIRE(validate_run("validate " + task_only + " " + json).rc == 0);
  r = validate_run("validate " + task_only + " " + with_motions);
  INFO(r.out);
  CHECK(r.rc == 2);
  CHECK(r.out.find("no geometry") != std::string::npos);
  // With geometry the motions are checked (and these are wrong: exit 1).
  r = validate_run("validate " + data("baxter.yaml") + " " + with_motions);
  INFO(r.out);
  CHECK(r.rc == 1);
  CHECK(r.out.find("plan: joints [j1]") != std::string::npos);
}

TEST_CASE("ltlmp validate: an `ltlmp plan` result is valid with its motions", "[validate][cli]") {
  const std::string json = validate_tmp("plan_trash_can.json");
  auto p = validate_run("plan " + data("baxter.yaml") + " --task trash_can --time-limit 20 --json " + json);
  INFO(p.out);
  REQUIRE(p.rc == 0);
  auto r = validate_run("validate " + data("baxter.yaml") + " " + json);
  INFO(r.out);
  CHECK(r.rc == 0);
  CHECK(r.out.starts_with("valid: 8 steps, 2 motions\nnearest approach 0.0"));
  CHECK(r.out.ends_with("; planned with padding 0.01 m\n"));
}

TEST_CASE("ltlmp plan --padding is kept in the plan file and validate reports the nearest approach", "[validate][cli]") {
  const std::string json = validate_tmp("plan_trash_can_padded.json");
  auto p = validate_run("plan " + data("baxter.yaml") + " --task trash_can --padding 0.02 --time-limit 20 --json " + json);
  INFO(p.out);
  REQUIRE(p.rc == 0);
  const auto plan = ltlmp::planner::read_plan_file(json);
  REQUIRE(plan.plan);
  REQUIRE(plan.plan->padding);
  CHECK(*plan.plan->padding == 0.02);
  // validate loads the pre-images with the plan's padding: the motions' ends
  // match them (with the default padding's images they would not).
  auto r = validate_run("validate " + data("baxter.yaml") + " " + json);
  INFO(r.out);
  REQUIRE(r.rc == 0);
  CHECK(r.out.ends_with("; planned with padding 0.02 m\n"));
  const auto at = r.out.find("nearest approach ");
  REQUIRE(at != std::string::npos);
  const double d = std::stod(r.out.substr(at + 17));
  // At validate's samples, between the planner's (0.0005 of the extent apart).
  CHECK(d >= 0.015);
  CHECK(d < 0.05);
  // Asking for more clearance than any plan near a table has is a problem.
  auto strict = validate_run("validate " + data("baxter.yaml") + " " + json + " --min-clearance 0.3");
  INFO(strict.out);
  CHECK(strict.rc == 1);
  CHECK(strict.out.find("nearer than the required clearance 0.3 m") != std::string::npos);
  auto lenient = validate_run("validate " + data("baxter.yaml") + " " + json + " --min-clearance 0.01");
  CHECK(lenient.rc == 0);
  auto bad = validate_run("validate " + data("baxter.yaml") + " " + json + " --min-clearance -1");
  CHECK(bad.rc == 2);
  CHECK(bad.out.find("--min-clearance -1: must be a distance >= 0") != std::string::npos);
}

TEST_CASE("ltlmp plan refuses a negative padding", "[validate][cli]") {
  auto p = validate_run("plan " + data("baxter.yaml") + " --task trash_can --padding -0.01");
  CHECK(p.rc == 2);
  CHECK(p.out.find("--padding -0.01: must be a distance in metres") != std::string::npos);
}
