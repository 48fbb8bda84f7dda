// `ltlmp scene init` on every arm of the shipped descriptions
// (data/robots/example-robot-data, as their authors publish them): the
// scenario it writes loads, every object has a pre-image at every location,
// and `ltlmp plan` solves its three sequenced deliveries (and the task that
// needs an object moved first), each plan valid by `ltlmp validate` with
// exact meshes — with nothing edited by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/scene/load.hpp>

#include "run_cli.hpp"
#include "seeds.hpp"

namespace {
namespace fs = std::filesystem;
std::string src(const std::string& f) { return std::string(LTLMP_SOURCE_DIR) + "/" + f; }
std::string tmp(const std::string& f) {
  auto dir = fs::path(LTLMP_BINARY_DIR) / "sceneinit_test";
  fs::create_directories(dir);
  return (dir / f).string();
}
const std::string robots = src("data/robots/example-robot-data/robots");
const std::string packages = " --package-path " + src("data/robots");

// scene init, then `seeds` plans of deliver (and one of make_room), each validated.
void init_and_plan(const std::string& name, const std::string& args, int seeds) {
  const std::string scene = tmp(name + ".yaml");
  auto init = ltlmp::test::run_ltlmp("scene init " + args + packages + " -o " + scene);
  INFO(init.out);
  REQUIRE(init.rc == 0);
  CHECK(init.out.find("wrote " + scene) != std::string::npos);
  // Its locations and objects (the scenario alone: the pre-images are
  // `plan`'s to load, which says so for every pair without one).
  const auto loaded = ltlmp::scene::load_scenario_file(scene);
  REQUIRE(loaded);
  CHECK(loaded.scenario->num_locations() >= 4);
  CHECK(loaded.scenario->num_objects() == 3);
  for (int seed = 1; seed <= ltlmp::test::seeds(seeds, 1); ++seed) {
    for (const char* task : {"deliver", "make_room"}) {
      if (seed > 1 && std::string(task) == "make_room") continue;
#ifdef LTLMP_SANITIZED
      // One plan under the sanitizers, where each loads its images 20-30x slower.
      if (std::string(task) == "make_room") continue;
#endif
      INFO(name << " " << task << " seed " << seed);
      const std::string json = tmp(name + "_" + task + "_" + std::to_string(seed) + ".json");
      auto plan = ltlmp::test::run_ltlmp("plan " + scene + " --task " + task + " -q --seed " + std::to_string(seed) +
                                         packages + ltlmp::test::solving_budgets() + " --json " + json);
      INFO(plan.out);
      REQUIRE(plan.rc == 0);
      // Written as `plan` loads it: every object has pre-images at every
      // location (planner::unreachable_pairs, one line each otherwise).
      CHECK(plan.out.find("no collision-free grasp") == std::string::npos);
      auto v = ltlmp::test::run_ltlmp("validate " + scene + " " + json + packages);
      INFO(v.out);
      CHECK(v.rc == 0);
      const auto p = ltlmp::planner::read_plan_file(json);
      REQUIRE(p);
      CHECK(p.plan->status == "solved");
      // Every GRASP/PLACE records its grasp.
      for (const auto& m : p.plan->motions) CHECK(m.grasp.has_value());
    }
  }
}
}  // namespace

TEST_CASE("scene init: the Panda (its SRDF's arm group) plans and validates", "[sceneinit][robots]") {
  init_and_plan("panda", "--urdf " + robots + "/panda_description/urdf/panda.urdf --srdf " + robots +
                             "/panda_description/srdf/panda.srdf", 2);
}

#ifndef LTLMP_SANITIZED
TEST_CASE("scene init: the UR3 with its rigid two-jaw gripper plans and validates", "[sceneinit][robots]") {
  init_and_plan("ur3", "--urdf " + robots + "/ur_description/urdf/ur3_gripper.urdf --srdf " + robots +
                           "/ur_description/srdf/ur3_gripper.srdf", 2);
}

TEST_CASE("scene init: the UR5 with its rigid two-jaw gripper plans and validates", "[sceneinit][robots]") {
  init_and_plan("ur5", "--urdf " + robots + "/ur_description/urdf/ur5_gripper.urdf --srdf " + robots +
                           "/ur_description/srdf/ur5_gripper.srdf", 2);
}

TEST_CASE("scene init: the UR10 without a gripper (what its flange touches) plans and validates", "[sceneinit][robots]") {
  init_and_plan("ur10", "--urdf " + robots + "/ur_description/urdf/ur10_robot.urdf", 2);
}

TEST_CASE("scene init: TIAGo from its URDF alone (no SRDF, a five-finger hand) plans and validates",
          "[sceneinit][robots]") {
  init_and_plan("tiago", "--urdf " + robots + "/tiago_description/robots/tiago.urdf", 2);
}

TEST_CASE("scene init: TIAGo++ with both arms (a side each, a shared middle, a handoff site) plans and validates",
          "[sceneinit][robots]") {
  init_and_plan("tiago_dual", "--urdf " + robots + "/tiago_description/robots/tiago_dual.urdf --group left --group right",
                1);
}

TEST_CASE("scene init: Talos' left arm with the whole robot's SRDF plans and validates", "[sceneinit][robots]") {
  init_and_plan("talos", "--urdf " + robots + "/talos_data/robots/talos_left_arm.urdf --srdf " + robots +
                             "/talos_data/srdf/talos.srdf", 2);
}

TEST_CASE("scene init: the PR2 (its right_arm group, the left arm tucked) plans and validates", "[sceneinit][robots]") {
  init_and_plan("pr2", "--urdf " + robots + "/pr2_description/urdf/pr2.urdf --srdf " + robots +
                           "/pr2_description/srdf/pr2.srdf", 2);
}

TEST_CASE("scene init: Baxter (arms found in the URDF, the SRDF's disabled pairs) plans and validates",
          "[sceneinit][robots]") {
  init_and_plan("baxter", "--urdf " + robots + "/baxter_description/urdf/baxter.urdf --srdf " + robots +
                              "/baxter_description/srdf/baxter_manipulation.srdf", 2);
}
#endif

// Release only as well: under the sanitizers the Panda's scene init above is
// the one that runs (solve_ik_turn has its own test in tests/motion).
#ifndef LTLMP_SANITIZED
TEST_CASE("scene init: a five-joint arm grasps round objects at the turns it reaches", "[sceneinit][robots]") {
  // Five joints reach a position and an approach but only some turns about
  // it: no turn of the grid of candidates (15 and 30 degrees) is one, so a
  // plan exists only when the turn is solved with the joints.
  init_and_plan("five_joint_arm", "--urdf " + src("tests/sceneinit/data/five_joint_arm.urdf"), 1);
  const auto p = ltlmp::planner::read_plan_file(tmp("five_joint_arm_deliver_1.json"));
  REQUIRE(p);
  std::size_t off_grid = 0;
  for (const auto& m : p.plan->motions) {
    REQUIRE(m.grasp.has_value());
    const double deg = m.grasp->yaw * 180.0 / 3.14159265358979323846;
    if (std::abs(deg / 15.0 - std::round(deg / 15.0)) > 0.02) ++off_grid;
  }
  CHECK(off_grid > 0);
}

TEST_CASE("scene init: a group that lists the hand's joints plans its chain, the hand grips", "[sceneinit][robots]") {
  init_and_plan("panda_arm_and_hand", "--urdf " + robots + "/panda_description/urdf/panda.urdf --srdf " + robots +
                                          "/panda_description/srdf/panda.srdf --group arm_and_hand", 1);
}
#endif

TEST_CASE("scene init: bad input names the problem and exits 2", "[sceneinit][cli]") {
  const std::string panda = "--urdf " + robots + "/panda_description/urdf/panda.urdf";
  struct Case {
    std::string args, says;
  } cases[] = {
      {panda + packages + " --group nope -o " + tmp("x.yaml"), "'nope' is no SRDF group and no arm of"},
      {panda + packages + " --group nope -o " + tmp("x.yaml"), "(arms: arm (panda_link7))"},
      {"--urdf " + src("data/robots/planar3.urdf") + " -o " + tmp("x.yaml"), "no arm found"},
      {panda + packages + " --objects 2 -o " + tmp("x.yaml"), "--objects must be at least 3"},
      {panda + packages + " --table 1,2 -o " + tmp("x.yaml"), "expected three numbers W,D,H"},
      {panda + packages + " --table a,b,c -o " + tmp("x.yaml"), "expected W,D,H in metres"},
      {panda + packages + " -o /nonexistent-folder/x.yaml", "/nonexistent-folder"},
      {panda + packages + " --base-link panda_link0 -o " + tmp("x.yaml"), "--base-link needs --tool-link"},
      {panda + packages + " --base-link panda_link0 --tool-link nope -o " + tmp("x.yaml"), "tool link 'nope' is not a link"},
      {"--urdf " + src("no/such.urdf") + " -o " + tmp("x.yaml"), "no/such.urdf"},
  };
  for (const auto& c : cases) {
    INFO(c.args);
    auto r = ltlmp::test::run_ltlmp("scene init " + c.args);
    INFO(r.out);
    CHECK(r.rc == 2);
    CHECK(r.out.find(c.says) != std::string::npos);
    CHECK(r.out.find("internal error") == std::string::npos);
  }
}
