// `ltlmp plan` and `ltlmp validate` on a scene with a (location, object) pair
// without a pre-image (tests/motion/data/planar_shelf.yaml): reported on
// stderr and in the plan's stats, planned around (exit 0, validates), a
// task that needs the pair is infeasible (exit 1), and a location no object
// can be grasped at is still bad input (exit 2).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "run_cli.hpp"

#include <ltlmp/planner/plan_file.hpp>

namespace {
using Run = ltlmp::test::CliRun;
Run run(const std::string& args) { return ltlmp::test::run_ltlmp(args); }
const std::string kShelf = std::string(LTLMP_SOURCE_DIR) + "/tests/motion/data/planar_shelf.yaml";
std::string tmp(const std::string& f) {
  auto dir = std::filesystem::path(LTLMP_BINARY_DIR) / "unreachable_cli_test";
  std::filesystem::create_directories(dir);
  return (dir / f).string();
}
const std::string kReport =
    "plan: no collision-free grasp of 'bottle' at 'A': GRASP/PLACE of it there are left out of the product";
}  // namespace

TEST_CASE("ltlmp plan: an unreachable pair is reported, planned around, and the plan validates", "[planner][cli]") {
  const auto json = tmp("bottle_dest.json");
  auto r = run("plan " + kShelf + " --task bottle_dest --json " + json);
  INFO(r.out);
  REQUIRE(r.rc == 0);
  CHECK(r.out.find(kReport + "\n") != std::string::npos);
  CHECK(r.out.find("place bottle at C") != std::string::npos);
  CHECK(r.out.find("place bottle at A") == std::string::npos);
  auto p = ltlmp::planner::read_plan_file(json);
  REQUIRE(p);
  CHECK(p.plan->stats.unreachable == std::vector<std::pair<std::string, std::string>>{{"A", "bottle"}});
  auto v = run("validate " + kShelf + " " + json);
  INFO(v.out);
  CHECK(v.rc == 0);
  // Without geometry the task planner takes the bottle to A (nothing is
  // unreachable at task level).
  auto t = run("task-plan " + kShelf + " --task bottle_dest");
  CHECK(t.rc == 0);
  CHECK(t.out.find("place bottle at A") != std::string::npos);
}

TEST_CASE("ltlmp plan: a task that needs the unreachable pair is infeasible, exit 1", "[planner][cli]") {
  const auto json = tmp("bottle_A.json");
  auto r = run("plan " + kShelf + " --task bottle_A --json " + json);
  INFO(r.out);
  CHECK(r.rc == 1);
  CHECK(r.out.find(kReport) != std::string::npos);
  CHECK(r.out.find("plan planar-shelf: infeasible") != std::string::npos);
  auto p = ltlmp::planner::read_plan_file(json);
  REQUIRE(p);
  CHECK(p.plan->status == "infeasible");
  CHECK(p.plan->stats.unreachable.size() == 1);
}

TEST_CASE("ltlmp plan: a location no object can be grasped at is bad input naming it, exit 2", "[planner][cli]") {
  std::ifstream in(kShelf);
  std::stringstream text;
  text << in.rdbuf();
  std::string y = text.str();
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"../../../data/robots/planar3.urdf",
                                                                     std::string(LTLMP_SOURCE_DIR) +
                                                                         "/data/robots/planar3.urdf"},
                                 {"A: {xyz: [0.75, 0.0, -0.025]}", "A: {xyz: [2.5, 0.0, -0.025]}"}}) {
    const auto at = y.find(from);
    REQUIRE(at != std::string::npos);
    y.replace(at, from.size(), to);
  }
  const auto file = tmp("shelf_far.yaml");
  std::ofstream(file) << y;
  auto r = run("plan " + file + " --task box_A");
  INFO(r.out);
  CHECK(r.rc == 2);
  CHECK(r.out.find("location 'A' is not reachable") != std::string::npos);
}
