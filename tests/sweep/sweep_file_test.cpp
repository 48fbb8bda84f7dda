// Sweep files: expansion, shard assignment, and every bad input a clear error.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <ltlmp/sweep/sweep_file.hpp>

namespace {

namespace fs = std::filesystem;
using ltlmp::sweep::SweepError;

const fs::path kSweepFileTiny = fs::path(LTLMP_SOURCE_DIR) / "tests/sweep/data/tiny.yaml";

fs::path write_sweep(const std::string& name, const std::string& body) {
  const fs::path d = fs::path(LTLMP_BINARY_DIR) / "test-sweep" / "files";
  fs::create_directories(d);
  const fs::path f = d / (name + ".yaml");
  std::ofstream(f) << "scenario_dir: " << LTLMP_SOURCE_DIR << "/data/scenarios\n" << body;
  return f;
}

std::string error_of(const std::string& name, const std::string& body) {
  try {
    (void)ltlmp::sweep::load_sweep_file(write_sweep(name, body));
  } catch (const SweepError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("a sweep file expands into runs in a fixed order, seeds alternating configurations", "[sweep]") {
  const auto sw = ltlmp::sweep::load_sweep_file(kSweepFileTiny);
  CHECK(sw.name == "tiny");
  // Baxter and PR2-1: 2 abstractions x 3 seeds x 2 searches; blocker: 2 x 3.
  REQUIRE(sw.runs.size() == 30);
  CHECK(sw.runs[0].id == "Baxter|phi4|manipulation|dijkstra|none|none|q=1|t=60|seed=1");
  CHECK(sw.runs[1].id == "Baxter|phi4|manipulation|astar|none|none|q=1|t=60|seed=1");
  CHECK(sw.runs[2].id == "Baxter|phi4|manipulation|dijkstra|none|none|q=1|t=60|seed=2");
  CHECK(sw.runs[29].id == "blocker|serve|naive|dijkstra|RRTConnect|fresh|q=1|t=60|seed=3");
  CHECK(sw.runs[29].motions());
  CHECK_FALSE(sw.runs[0].motions());
  std::set<std::string> ids;
  for (std::size_t i = 0; i < sw.runs.size(); ++i) {
    CHECK(sw.runs[i].index == i);
    ids.insert(sw.runs[i].id);
  }
  CHECK(ids.size() == sw.runs.size());
}

TEST_CASE("shards partition the runs, deterministically and evenly", "[sweep]") {
  const auto sw = ltlmp::sweep::load_sweep_file(kSweepFileTiny);
  for (std::size_t n : {1u, 2u, 4u, 7u, 30u, 31u}) {
    std::multiset<std::string> seen;
    for (std::size_t i = 1; i <= n; ++i) {
      const auto runs = ltlmp::sweep::shard_runs(sw, ltlmp::sweep::parse_shard(std::to_string(i) + "/" + std::to_string(n)));
      CHECK(runs.size() >= sw.runs.size() / n);
      CHECK(runs.size() <= sw.runs.size() / n + 1);
      for (const auto* r : runs) seen.insert(r->id);
    }
    CHECK(seen.size() == sw.runs.size());
    CHECK(std::set<std::string>(seen.begin(), seen.end()).size() == sw.runs.size());
  }
  // Slots are a permutation; a shard runs its runs in expansion order.
  std::set<std::size_t> slots;
  for (const auto& r : sw.runs) slots.insert(r.slot);
  CHECK(slots.size() == sw.runs.size());
  CHECK(*slots.rbegin() == sw.runs.size() - 1);
  const auto a = ltlmp::sweep::shard_runs(sw, {2, 4});
  REQUIRE(a.size() == 8);
  for (std::size_t i = 1; i < a.size(); ++i) CHECK(a[i - 1]->index < a[i]->index);
  // The same file, the same shards.
  const auto again = ltlmp::sweep::load_sweep_file(kSweepFileTiny);
  for (std::size_t i = 0; i < sw.runs.size(); ++i) CHECK(again.runs[i].slot == sw.runs[i].slot);
}

TEST_CASE("no axis of a sweep lines up with its shards", "[sweep]") {
  // Table 5.1: 2 planners innermost; round robin over 4 shards would give
  // shards 1 and 3 only RRTConnect.
  const auto sw = ltlmp::sweep::load_sweep_file(fs::path(LTLMP_SOURCE_DIR) / "bench/sweep/table51.yaml");
  REQUIRE(sw.runs.size() == 1800);
  for (std::size_t i = 1; i <= 4; ++i) {
    const auto runs = ltlmp::sweep::shard_runs(sw, {i, 4});
    CHECK(runs.size() == 450);
    std::size_t kpiece = 0, shelf_kpiece = 0;
    for (const auto* r : runs) {
      kpiece += r->planner == "KPIECE1";
      shelf_kpiece += r->planner == "KPIECE1" && r->scene == "shelf";
    }
    INFO("shard " << i << "/4: " << kpiece << " KPIECE1 runs, " << shelf_kpiece << " on the shelf");
    CHECK(kpiece > 180);
    CHECK(kpiece < 270);
    CHECK(shelf_kpiece > 10);  // the slow ones (about 10 s each): 100 in all
    CHECK(shelf_kpiece < 40);
  }
}

TEST_CASE("a shard is I/N with 1 <= I <= N", "[sweep]") {
  CHECK(ltlmp::sweep::parse_shard("3/4").index == 3);
  CHECK(ltlmp::sweep::parse_shard("3/4").count == 4);
  for (const char* bad : {"0/4", "5/4", "1/0", "4", "a/b", "-1/4", "1/4/2", "", "/4", "1/", " 1/4"}) {
    INFO(bad);
    try {
      (void)ltlmp::sweep::parse_shard(bad);
      FAIL("accepted");
    } catch (const SweepError& e) {
      CHECK_THAT(e.what(), Catch::Contains("expected I/N with 1 <= I <= N"));
    }
  }
}

TEST_CASE("bad sweep files are refused with the file, the key and what is valid", "[sweep]") {
  const std::string scene = "scenes: [{file: baxter.yaml, tasks: [phi4]}]\n";
  CHECK_THAT(error_of("noname", scene), Catch::Contains("name: missing"));
  CHECK_THAT(error_of("badyaml", "name: x\nscenes: [unclosed\n"), Catch::Contains("not valid YAML"));
  CHECK_THAT(error_of("topkey", "name: x\n" + scene + "planer: [RRTConnect]\n"),
             Catch::Contains("unknown key 'planer'"));
  CHECK_THAT(error_of("noscene", "name: x\n"), Catch::Contains("scenes: expected a non-empty list"));
  CHECK_THAT(error_of("unknownfile", "name: x\nscenes: [{file: nowhere.yaml, tasks: [a]}]\n"),
             Catch::Contains("nowhere.yaml"));
  CHECK_THAT(error_of("unknowntask", "name: x\nscenes: [{file: baxter.yaml, tasks: [phi9]}]\n"),
             Catch::Contains("scenes[0].tasks: unknown value 'phi9' (valid: phi4"));
  CHECK_THAT(error_of("planner", "name: x\n" + scene + "planners: [RRTconnect]\n"),
             Catch::Contains("planners: unknown value 'RRTconnect' (valid: none, ") && Catch::Contains("RRTConnect"));
  CHECK_THAT(error_of("search", "name: x\n" + scene + "searches: [bfs]\n"),
             Catch::Contains("searches: unknown value 'bfs' (valid: auto, dijkstra, astar"));
  CHECK_THAT(error_of("abstraction", "name: x\n" + scene + "abstractions: [symbolic]\n"),
             Catch::Contains("abstractions: unknown value 'symbolic' (valid: manipulation, naive, multi)"));
  CHECK_THAT(error_of("reuse", "name: x\n" + scene + "reuse: [always]\n"),
             Catch::Contains("reuse: unknown value 'always' (valid: fresh, roadmap)"));
  CHECK_THAT(error_of("budget", "name: x\n" + scene + "budgets: [{query_time: 0}]\n"),
             Catch::Contains("budgets[0].query_time: 0: must be a positive number of seconds"));
  CHECK_THAT(error_of("budgetkey", "name: x\n" + scene + "budgets: [{query: 1}]\n"),
             Catch::Contains("unknown key 'query' (valid: query_time, time_limit)"));
  CHECK_THAT(error_of("budgettype", "name: x\n" + scene + "budgets: [{time_limit: soon}]\n"),
             Catch::Contains("budgets[0].time_limit: expected a number, got 'soon'"));
  CHECK_THAT(error_of("seeds", "name: x\n" + scene + "seeds: {from: 5, to: 1}\n"),
             Catch::Contains("seeds: from 5 is after to 1"));
  CHECK_THAT(error_of("seedneg", "name: x\n" + scene + "seeds: [1, -2]\n"),
             Catch::Contains("seeds[1]: '-2': a seed is a whole number"));
  CHECK_THAT(error_of("seeddup", "name: x\n" + scene + "seeds: [1, 1]\n"), Catch::Contains("seed 1 listed twice"));
  CHECK_THAT(error_of("scenekey", "name: x\nscenes: [{file: baxter.yaml, tasks: [phi4], seed: 3}]\n"),
             Catch::Contains("scenes[0]: unknown key 'seed'"));
  CHECK_THAT(error_of("dupscene", "name: x\nscenes: [{file: baxter.yaml, tasks: [phi4]}, {file: baxter.yaml, "
                                  "tasks: [phi4]}]\n"),
             Catch::Contains("comes twice"));
  CHECK_THAT(error_of("badname", "name: two words\n" + scene), Catch::Contains("a name is one word"));
  // A key twice: yaml-cpp would answer the first; YAML 1.2 refuses it.
  CHECK_THAT(error_of("dupkey", "name: x\n" + scene + "planners: [RRTConnect]\nplanners: [KPIECE1]\n"),
             Catch::Contains("line 5: duplicate key 'planners' (first at line 4)"));
  CHECK_THAT(error_of("dupdeep", "name: x\n" + scene + "budgets: [{time_limit: 5, time_limit: 9}]\n"),
             Catch::Contains("duplicate key 'budgets[0].time_limit'"));
  const fs::path list = write_sweep("notamap", "");
  std::ofstream(list) << "- a\n- b\n";
  try {
    (void)ltlmp::sweep::load_sweep_file(list);
    FAIL("accepted a list");
  } catch (const SweepError& e) {
    CHECK_THAT(e.what(), Catch::Contains("top level: expected a map"));
  }
}

TEST_CASE("a scene without geometry takes task planning only", "[sweep]") {
  const fs::path dir = fs::path(LTLMP_BINARY_DIR) / "test-sweep" / "files";
  fs::create_directories(dir);
  std::ofstream(dir / "flat.yaml") << "name: flat\nlocations: [{name: A}, {name: B, labels: [goal]}]\n"
                                      "objects: [{name: box, at: A}]\ntasks: {t: \"F(box@goal)\"}\n";
  const fs::path f = dir / "flat_sweep.yaml";
  std::ofstream(f) << "name: flat\nscenes: [{file: flat.yaml, tasks: [t]}]\n";
  try {
    (void)ltlmp::sweep::load_sweep_file(f);
    FAIL("accepted a motion planner for a scene without geometry");
  } catch (const SweepError& e) {
    CHECK_THAT(e.what(), Catch::Contains("has no geometry: key, so its runs are task planning only (planners: [none])"));
  }
  std::ofstream(f) << "name: flat\nscenes: [{file: flat.yaml, tasks: [t], planners: [none]}]\nseeds: [1, 2]\n";
  CHECK(ltlmp::sweep::load_sweep_file(f).runs.size() == 2);
}
