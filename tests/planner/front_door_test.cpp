// The front door (planner/request.hpp): `ltlmp plan` with its defaults, the
// library's PlanRequest{} and `ltlmp sweep run` give the same plan file for
// the same seed, on the thesis' Baxter phi4 and on the two-arm Baxter (a
// handoff); and
// every library options struct the CLI fills has the CLI's defaults.
// (Python's plan() is held to the same file in python/tests/test_planning.py.)
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include <ltlmp/motion/ompl_backend.hpp>
#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/planner/request.hpp>
#include <ltlmp/planner/task_plan.hpp>
#include <ltlmp/planner/validate.hpp>
#include <ltlmp/scene/load.hpp>
#include <ltlmp/search/memory.hpp>

#include "run_cli.hpp"

namespace {
namespace fs = std::filesystem;
using namespace ltlmp;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(LTLMP_BINARY_DIR) / "front_door_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}
std::string front_door_scenario(const std::string& f) { return std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/" + f; }

// A plan file without what depends on the clock (the run's times).
nlohmann::json untimed(const std::string& text) {
  nlohmann::json j = nlohmann::json::parse(text);
  j["stats"].erase("task_time_s");
  j["stats"].erase("motion_time_s");
  return j;
}
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  REQUIRE(in);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The library's plan file for (file, task) with PlanRequest{} and `seed`.
std::string library_plan(const std::string& file, const std::string& task, std::uint32_t seed) {
  auto loaded = scene::load_scenario_file(file);
  REQUIRE(loaded);
  const scene::Scenario& s = *loaded.scenario;
  planner::PlanRequest rq;
  rq.motion.seed = seed;
  const auto world = planner::load_plan_world(s, file, rq.load);
  const auto dfa = planner::task_dfa(s, file, task, "", rq.options.semantics);
  const auto r = planner::plan_request(s, dfa, world, rq);
  REQUIRE(r.solved());
  CHECK(planner::validate(s, r.plan, world.world.get()).valid());
  return planner::to_json(r.plan);
}

}  // namespace

TEST_CASE("front door: ltlmp plan, PlanRequest{} and sweep run give one plan file", "[planner][cli][front_door]") {
  struct Case {
    const char* file;
    const char* task;
    const char* abstraction;  // the scene's default, named for the sweep
  };
  for (const Case c : {Case{"baxter.yaml", "phi4", "manipulation"}, Case{"two_arms/baxter_handoff.yaml", "there_and_back", "multi"}}) {
    SECTION(std::string(c.file)) {
      std::string name = c.file;
      for (char& ch : name)
        if (ch == '/' || ch == '.') ch = '_';
      const fs::path dir = scratch(name);
      const std::string file = front_door_scenario(c.file);

      const auto cli = ltlmp::test::run_ltlmp("plan " + file + " --task " + c.task + " --seed 3 -q --json " +
                                       (dir / "cli.json").string());
      INFO(cli.out);
      REQUIRE(cli.rc == 0);

      const std::string lib = library_plan(file, c.task, 3);

      std::ofstream(dir / "sweep.yaml") << "name: front_door\n"
                                        << "scenes:\n  - {name: s, file: " << file << ", tasks: [" << c.task << "]}\n"
                                        << "abstractions: [" << c.abstraction << "]\n"
                                        << "searches: [auto]\nplanners: [RRTConnect]\nseeds: [3]\n";
      fs::create_directories(dir / "plans");
      const auto sw = ltlmp::test::run_ltlmp("sweep run " + (dir / "sweep.yaml").string() + " -q --out " +
                                      (dir / "records.jsonl").string() + " --plans " + (dir / "plans").string());
      INFO(sw.out);
      REQUIRE(sw.rc == 0);
      const auto record = nlohmann::json::parse(slurp(dir / "records.jsonl"));
      CHECK(record.at("status") == "solved");
      CHECK(record.at("valid") == true);
      const fs::path kept = dir / "plans" / record.at("plan_file").get<std::string>();
      REQUIRE(fs::exists(kept));

      const auto a = untimed(slurp(dir / "cli.json"));
      CHECK(a == untimed(lib));
      CHECK(a == untimed(slurp(kept)));
      // What validate needs to replay it, from the world it was planned in.
      CHECK(a.contains("padding"));
      CHECK(a.at("collision") == "convex");
    }
  }
}

TEST_CASE("front door: the library's options have ltlmp plan's defaults", "[planner][front_door]") {
  // The CLI takes its defaults from PlanRequest{} (apps/ltlmp/cmd_plan.cpp);
  // these are the values docs/cli.md states for `ltlmp plan`.
  const planner::PlanRequest rq;
  const planner::SynergisticOptions& so = rq.options;
  CHECK(so.abstraction.empty());   // the scene's: multi with robot.arms, else manipulation
  CHECK(so.semantics == automaton::Semantics::CoSafe);
  CHECK(so.search == product::Strategy::Auto);
  CHECK(so.weight == 2.0);
  CHECK(so.query_time_s == 1.0);
  CHECK(so.time_limit_s == 60.0);
  CHECK(so.weight_increase == 10.0);
  CHECK(so.max_memory_bytes == search::default_memory_budget());
  CHECK(so.max_stored == std::numeric_limits<std::uint64_t>::max());
  CHECK(so.symmetry);
  CHECK(so.relevance);
  CHECK(so.arms_at_once);
  CHECK(rq.motion.planner == "RRTConnect");
  CHECK(rq.motion.seed == 42);
  CHECK(rq.motion.resolution == 0.0005);
  CHECK(rq.motion.reuse == motion::MotionReuse::fresh);
  CHECK_FALSE(rq.load.padding.has_value());    // the scenario's geometry.padding
  CHECK_FALSE(rq.load.collision.has_value());  // the scenario's geometry.collision
  CHECK(rq.load.compute_images);
  // And the CLI says so in its help, from the same values.
  const auto help = ltlmp::test::run_ltlmp("plan --help");
  REQUIRE(help.rc == 0);
  CHECK(help.out.find("default RRTConnect") != std::string::npos);
  CHECK(help.out.find("default 60;") != std::string::npos);
  CHECK(help.out.find("(default 1)") != std::string::npos);
  CHECK(help.out.find("(default 42)") != std::string::npos);
  CHECK(help.out.find("(default 0.0005,") != std::string::npos);
  CHECK(help.out.find("(default 10)") != std::string::npos);
  CHECK(help.out.find("(default 2)") != std::string::npos);
}

TEST_CASE("front door: task-plan's and validate's library options have the CLI's defaults", "[planner][front_door]") {
  // ltlmp task-plan takes its defaults from TaskPlanOptions{}, ltlmp
  // validate from ValidateOptions{} (apps/ltlmp/cmd_task_plan.cpp,
  // cmd_validate.cpp); docs/cli.md states these.
  const planner::TaskPlanOptions to;
  CHECK(to.abstraction.empty());
  CHECK(to.semantics == automaton::Semantics::CoSafe);
  CHECK(to.guide.strategy == product::Strategy::Auto);
  CHECK(to.guide.cost == product::Cost::Sum);
  CHECK(to.guide.weight == 2.0);
  CHECK(to.guide.stop.time_limit_s == 60.0);
  CHECK(to.guide.stop.max_memory_bytes == search::default_memory_budget());
  CHECK(to.guide.stop.max_stored == std::numeric_limits<std::uint64_t>::max());
  CHECK(to.guide.symmetry);
  CHECK(to.relevance);
  CHECK_FALSE(to.product_size);
  const planner::ValidateOptions vo;
  CHECK(vo.resolution == 0.01);
  CHECK_FALSE(vo.min_clearance.has_value());
  // The library's plan of a task is the CLI's with no options.
  const std::string file = front_door_scenario("baxter.yaml");
  const fs::path dir = scratch("task_plan");
  const auto cli = ltlmp::test::run_ltlmp("task-plan " + file + " --task phi4 -q --json " + (dir / "cli.json").string());
  REQUIRE(cli.rc == 0);
  auto loaded = scene::load_scenario_file(file);
  REQUIRE(loaded);
  const auto dfa = planner::task_dfa(*loaded.scenario, file, "phi4", "", to.semantics);
  const auto r = planner::task_plan(*loaded.scenario, dfa.dfa, dfa.formula, to);
  REQUIRE(r.solved());
  auto a = untimed(slurp(dir / "cli.json")), b = untimed(planner::to_json(r.plan));
  for (auto* j : {&a, &b})
    for (const char* k : {"peak_bytes", "bytes_per_node"}) (*j)["stats"].erase(k);
  CHECK(a == b);
}

TEST_CASE("front door: a request the scene cannot take names its option", "[planner][front_door]") {
  const std::string file = front_door_scenario("baxter.yaml");
  auto loaded = scene::load_scenario_file(file);
  REQUIRE(loaded);
  planner::PlanRequest rq;
  rq.options.abstraction = "multi";
  try {
    (void)planner::request_abstraction(*loaded.scenario, rq);
    FAIL("multi on a one-arm scene was taken");
  } catch (const planner::RequestError& e) {
    CHECK(e.option == "abstraction");
    CHECK(e.value == "multi");
    CHECK(std::string(e.what()).find("names no arms") != std::string::npos);
  }
  rq.options.abstraction = "bogus";
  CHECK_THROWS_AS(planner::request_abstraction(*loaded.scenario, rq), planner::RequestError);
  rq.options.abstraction.clear();
  CHECK(planner::request_abstraction(*loaded.scenario, rq) == "manipulation");

  rq.motion.planner = "NoSuchPlanner";
  const auto world = planner::load_plan_world(*loaded.scenario, file, rq.load);
  const auto dfa = planner::task_dfa(*loaded.scenario, file, "trash_can", "", rq.options.semantics);
  try {
    (void)planner::plan_request(*loaded.scenario, dfa, world, rq);
    FAIL("an unknown planner was taken");
  } catch (const planner::RequestError& e) {
    CHECK(e.option == "planner");
    CHECK(e.value == "NoSuchPlanner");
  }

  // No geometry: nothing to plan motions in, said before anything loads.
  const fs::path flat_file = scratch("flat") / "task_only.yaml";
  std::ofstream(flat_file) << "name: flat\nlocations:\n  - {name: L1, labels: [a]}\n  - {name: L2, labels: [b]}\n"
                              "objects:\n  - {name: can, at: L1}\n";
  auto flat = scene::load_scenario_file(flat_file);
  REQUIRE(flat);
  REQUIRE_FALSE(flat.scenario->has_geometry());
  try {
    (void)planner::load_plan_world(*flat.scenario, flat_file, rq.load);
    FAIL("a scenario without geometry was loaded");
  } catch (const planner::RequestError& e) {
    CHECK(e.option == "geometry");
    CHECK(e.why.find("no `geometry:` key") != std::string::npos);
  }
}
