// The GRASP controller's approach line in the actual world state
// (tests/motion/data/planar_approach.yaml: a pebble on B stands on the
// approach to A, although every pre-image is free): `plan` sees it and moves
// the pebble first (iterations 2); `validate` rejects a plan that grasps at A
// with the pebble still there, naming the line and the contact.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "run_cli.hpp"

#include <ltlmp/planner/plan_file.hpp>

namespace {
ltlmp::test::CliRun run(const std::string& args) { return ltlmp::test::run_ltlmp(args); }
const std::string kScene = std::string(LTLMP_SOURCE_DIR) + "/tests/motion/data/planar_approach.yaml";
std::string controller_tmp(const std::string& f) {
  auto dir = std::filesystem::path(LTLMP_BINARY_DIR) / "controller_cli_test";
  std::filesystem::create_directories(dir);
  return (dir / f).string();
}
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
void replace_all(std::string& s, const std::string& a, const std::string& b) {
  for (auto at = s.find(a); at != std::string::npos; at = s.find(a, at + b.size())) s.replace(at, a.size(), b);
}
}  // namespace

TEST_CASE("ltlmp plan: a blocked approach line makes the planner clear it first", "[planner][cli]") {
  const auto json = controller_tmp("box_dest.json");
  auto r = run("plan " + kScene + " --task box_dest --json " + json);
  INFO(r.out);
  REQUIRE(r.rc == 0);
  // The cheapest guide (cost 3) grasps the box at once; its MOVE to A has no
  // usable goal, so the loop re-weights and the final guide moves the pebble.
  const auto p = ltlmp::planner::read_plan_file(json);
  REQUIRE(p);
  CHECK(p.plan->stats.iterations == 2);
  CHECK(*p.plan->cost == 7);
  std::size_t pebble_grasp = 0, box_grasp = 0;
  for (std::size_t i = 0; i < p.plan->steps.size(); ++i) {
    const auto& st = p.plan->steps[i];
    if (st.action != "GRASP") continue;
    for (const auto& [o, l] : st.objects)
      if (l == st.ee) (o == "pebble" ? pebble_grasp : box_grasp) = i;
  }
  CHECK(pebble_grasp > 0);
  CHECK(box_grasp > pebble_grasp);
  auto v = run("validate " + kScene + " " + json);
  INFO(v.out);
  CHECK(v.rc == 0);
}

TEST_CASE("ltlmp validate: a grasp whose approach line hits another object is a problem", "[planner][cli]") {
  // Plan where the pebble is out of the way (on D), then claim it was on B
  // all along: every motion is unchanged, only the world differs.
  std::string scene = slurp(kScene);
  replace_all(scene, "../../../data/robots/planar3.urdf", std::string(LTLMP_SOURCE_DIR) + "/data/robots/planar3.urdf");
  replace_all(scene, "  - {name: pebble, at: B}", "  - {name: pebble, at: D}");
  const auto elsewhere = controller_tmp("pebble_on_D.yaml");
  std::ofstream(elsewhere) << scene;
  const auto json = controller_tmp("grasp_at_once.json");
  auto r = run("plan " + elsewhere + " --task box_dest --json " + json);
  INFO(r.out);
  REQUIRE(r.rc == 0);
  std::string plan = slurp(json);
  replace_all(plan, "\"pebble\": \"D\"", "\"pebble\": \"B\"");
  const auto moved = controller_tmp("grasp_at_once_pebble_on_B.json");
  std::ofstream(moved) << plan;
  auto ok = run("validate " + elsewhere + " " + json);
  CHECK(ok.rc == 0);
  auto v = run("validate " + kScene + " " + moved);
  INFO(v.out);
  CHECK(v.rc == 1);
  CHECK(v.out.find("motion 0: step 2's GRASP of box at A: the controller's approach line is in collision "
                   "(robot:link3 with object:pebble)") != std::string::npos);
}
