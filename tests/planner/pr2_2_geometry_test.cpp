// PR2-2 with geometry (data/scenarios/pr2_2_kK.yaml, generate_pr2_2.sh): the
// task level is the generated files' (so the thesis' |P| anchors hold), every
// location has its pre-images, and phi3 plans with motions that validate, the
// base sliding along the bar to the far customers.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>

#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/scene/load.hpp>

#include "run_cli.hpp"

namespace {
std::string data(const std::string& f) { return std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/" + f; }
std::string tmp(const std::string& f) {
  auto dir = std::filesystem::path(LTLMP_BINARY_DIR) / "pr2_2_geometry_test";
  std::filesystem::create_directories(dir);
  return (dir / f).string();
}
}  // namespace

TEST_CASE("PR2-2 with geometry: the task level is the generated scene's", "[planner][pr2_2]") {
  for (int k = 2; k <= 8; ++k) {
    const std::string name = "pr2_2_k" + std::to_string(k) + ".yaml";
    auto with = ltlmp::scene::load_scenario_file(data(name));
    auto task = ltlmp::scene::load_scenario_file(data("generated/" + name));
    INFO(name << ": " << with.error << task.error);
    REQUIRE(with);
    REQUIRE(task);
    CHECK(with.scenario->has_geometry());
    CHECK_FALSE(task.scenario->has_geometry());
    CHECK(with.scenario->name() == task.scenario->name());
    REQUIRE(with.scenario->num_nodes() == task.scenario->num_nodes());
    for (std::uint32_t n = 0; n < with.scenario->num_nodes(); ++n)
      CHECK(with.scenario->node_name(n) == task.scenario->node_name(n));
    for (std::size_t l = 0; l < with.scenario->num_locations(); ++l)
      CHECK(with.scenario->locations()[l].labels == task.scenario->locations()[l].labels);
    REQUIRE(with.scenario->num_objects() == task.scenario->num_objects());
    for (std::size_t o = 0; o < with.scenario->num_objects(); ++o) {
      CHECK(with.scenario->objects()[o].name == task.scenario->objects()[o].name);
      CHECK(with.scenario->objects()[o].at == task.scenario->objects()[o].at);
    }
    CHECK(with.scenario->tasks() == task.scenario->tasks());
    CHECK(with.scenario->adjacency() == task.scenario->adjacency());
  }
  // The thesis' |P| anchors (Table 5.1) on the geometric files themselves.
  auto r = ltlmp::test::run_ltlmp("task-plan " + data("pr2_2_k2.yaml") + " --task phi3 --product-size");
  INFO(r.out);
  CHECK(r.out.find("reachable product |P|: 30888 nodes") != std::string::npos);
  r = ltlmp::test::run_ltlmp("task-plan " + data("pr2_2_k3.yaml") + " --task phi3 --product-size");
  CHECK(r.out.find("reachable product |P|: 273564 nodes") != std::string::npos);
}

TEST_CASE("PR2-2 with geometry: every location has pre-images for every object, up to k = 8", "[planner][pr2_2]") {
  for (int k : {2, 4, 8}) {
    const auto world = ltlmp::motion::load_world(data("pr2_2_k" + std::to_string(k) + ".yaml"));
    REQUIRE(world->locations.size() == static_cast<std::size_t>(2 * k + 2));
    for (std::size_t l = 0; l < world->locations.size(); ++l)
      for (std::size_t o = 0; o < world->objects.size(); ++o) {
        INFO("k " << k << ", " << world->locations[l].name << ", " << world->objects[o].name);
        CHECK_FALSE(world->images[l][o].grasp_pre.empty());
      }
  }
}

TEST_CASE("PR2-2 with geometry: phi3 plans with motions for k = 2, 3, 4 and validates", "[planner][pr2_2]") {
  for (int k : {2, 3, 4}) {
    const std::string scene = data("pr2_2_k" + std::to_string(k) + ".yaml");
    const std::string json = tmp("k" + std::to_string(k) + ".json");
    auto r = ltlmp::test::run_ltlmp("plan " + scene + " --task phi3 --json " + json);
    INFO(r.out);
    REQUIRE(r.rc == 0);
    auto p = ltlmp::planner::read_plan_file(json);
    REQUIRE(p);
    CHECK(p.plan->status == "solved");
    CHECK(p.plan->cost == 2.0 * k + 5);  // the task-level optimum (docs/results.md, Table 5.1): 9, 11, 13
    auto v = ltlmp::test::run_ltlmp("validate " + scene + " " + json);
    INFO(v.out);
    CHECK(v.rc == 0);
    // The base (joint 0, base_y_joint) slides along the bar to the far ends.
    REQUIRE(p.plan->joints.front() == "base_y_joint");
    double lo = 1e9, hi = -1e9;
    for (const auto& m : p.plan->motions)
      for (const auto& q : m.path) {
        lo = std::min(lo, q[0]);
        hi = std::max(hi, q[0]);
      }
    CHECK(hi - lo > 0.5 * (2 * k + 1) * std::min(0.6, 4.8 / (2 * k + 1)));
  }
}
