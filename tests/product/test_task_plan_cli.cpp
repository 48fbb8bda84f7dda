#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <fstream>
#include <utility>
#include <nlohmann/json.hpp>
#include <string>

#include "run_cli.hpp"

namespace {
using Run = ltlmp::test::CliRun;
Run run(const std::string& args) { return ltlmp::test::run_ltlmp("task-plan " + args); }
std::string data(const std::string& f) { return std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/" + f; }
std::string tmp(const std::string& f) { return std::string(LTLMP_BINARY_DIR) + "/" + f; }
// task-plan ARGS --json tmp(NAME): the run and its plan file (null when none was written).
std::pair<Run, nlohmann::json> plan_json(const std::string& args, const std::string& name) {
  const std::string path = tmp(name);
  std::remove(path.c_str());
  Run r = run(args + " --json " + path);
  std::ifstream in(path);
  return {std::move(r), in ? nlohmann::json::parse(in) : nlohmann::json()};
}
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST_CASE("task-plan solves a case study: readable guide and plan JSON", "[cli]") {
  const std::string json = tmp("task_plan_phi1.json");
  auto r = run(data("pr2_1.yaml") + " --task phi1 --json " + json);
  INFO(r.out);
  REQUIRE(r.rc == 0);
  CHECK(r.out.find("grasp drink1 at P1") != std::string::npos);
  CHECK(r.out.find("place drink1 at A") != std::string::npos);
  std::ifstream in(json);
  auto j = nlohmann::json::parse(in);
  CHECK(j["status"] == "solved");
  CHECK(j["formula"] == "F(drink1@cus1)");
  CHECK(j["semantics"] == "cosafe");
  CHECK(j["abstraction"] == "manipulation");
  CHECK(j["cost"] == 7);
  REQUIRE(j["steps"].size() == 16);
  const auto& s0 = j["steps"][0];
  CHECK(s0["action"] == "MOVE");
  CHECK(s0["ee"] == "I");
  CHECK(s0["holding"].is_null());
  CHECK(s0["objects"]["drink1"] == "P1");
  CHECK(s0["dfa_state"] == 0);
  bool held = false;
  for (const auto& s : j["steps"]) held |= s["holding"] == "drink1" && s["objects"]["drink1"] == "gripper";
  CHECK(held);
  for (const char* k : {"dfa_states", "product_nodes", "expanded", "task_time_s", "motion_time_s", "iterations"})
    CHECK(j["stats"].contains(k));
}

TEST_CASE("task-plan: strategies and abstractions agree on the cost", "[cli]") {
  for (const char* a : {"manipulation", "naive"})
    for (const char* s : {"dijkstra", "astar", "wastar", "greedy"}) {
      const std::string json = tmp("task_plan_phi4.json");
      auto r = run(data("baxter.yaml") + " --task phi4 -q --abstraction " + a + " --search " + s + " --json " + json);
      REQUIRE(r.rc == 0);
      std::ifstream in(json);
      auto j = nlohmann::json::parse(in);
      CHECK(j["cost"] == 15);
      CHECK(j["abstraction"] == a);
    }
}

TEST_CASE("task-plan --product-size reports the whole reachable product", "[cli]") {
  auto r = run(data("generated/pr2_2_k2.yaml") + " --task phi3 --product-size");
  REQUIRE(r.rc == 0);
  CHECK(r.out.find("reachable product |P|: 30888 nodes") != std::string::npos);
}

TEST_CASE("task-plan: infeasible exits 1 with status infeasible", "[cli]") {
  const std::string json = tmp("task_plan_inf.json");
  auto r = run(data("baxter.yaml") + " --formula \"F(can@L1 & snack@L1)\" --json " + json);
  CHECK(r.rc == 1);
  CHECK(r.out.find("infeasible") != std::string::npos);
  std::ifstream in(json);
  auto j = nlohmann::json::parse(in);
  CHECK(j["status"] == "infeasible");
  CHECK(j["steps"].empty());
}

TEST_CASE("task-plan: bad input exits 2 with a one-line error", "[cli]") {
  const std::vector<std::pair<std::string, std::string>> cases{
      {data("baxter.yaml") + " --formula \"F(cup@cus1)\"", "unknown object 'cup'"},
      {data("baxter.yaml") + " --formula \"F(can@mars)\"", "unknown label 'mars'"},
      {data("baxter.yaml") + " --task nope", "no such task"},
      {data("baxter.yaml") + " --formula \"F(can@trash\"", "column"},
      {data("baxter.yaml") + " --formula \"G(can@L1)\"", "co-safe"},
      {data("baxter.yaml"), "--task NAME or --formula"},
      {data("baxter.yaml") + " --task phi4 --weight 0.5", "at least 1"},
      {"/nonexistent.yaml --task phi4", "cannot open"},
      {data("baxter.yaml") + " --task phi4 --search bfs", "bfs"},
  };
  for (const auto& [args, what] : cases) {
    auto r = run(args);
    INFO(args << "\n" << r.out);
    CHECK(r.rc == 2);
    CHECK(r.out.find(what) != std::string::npos);
    CHECK(r.out.find("terminate") == std::string::npos);
  }
}

TEST_CASE("task-plan on scenes of realistic size: greedy plans, A* says it is optimal", "[cli]") {
  auto g = run(data("generated/scale_n24_m48.yaml") + " --task deliver --search greedy");
  INFO(g.out);
  CHECK(g.rc == 0);
  CHECK(g.out.find("solved (manipulation abstraction, greedy search)") != std::string::npos);
  const std::string json = tmp("task_plan_scale.json");
  auto a = run(data("generated/scale_n8_m16.yaml") + " --task deliver --search astar --json " + json);
  INFO(a.out);
  CHECK(a.rc == 0);
  CHECK(a.out.find("(optimal)") != std::string::npos);
  std::ifstream in(json);
  auto j = nlohmann::json::parse(in);
  CHECK(j["stats"]["optimal"] == true);
  CHECK(j["stats"]["symmetry"] == true);
  CHECK(j["stats"]["peak_bytes"].get<double>() > 0);
  // the same optimum without symmetry reduction
  auto off = run(data("generated/scale_n8_m16.yaml") + " --task deliver --search astar --symmetry off --json " + json);
  CHECK(off.rc == 0);
  std::ifstream in2(json);
  auto j2 = nlohmann::json::parse(in2);
  CHECK(j2["cost"] == j["cost"]);
  CHECK(j2["stats"]["product_nodes"].get<double>() > j["stats"]["product_nodes"].get<double>());
}

TEST_CASE("task-plan: a search that reaches its memory budget stops, exit 1, and names the budget", "[cli]") {
  const std::string json = tmp("task_plan_stopped.json");
  auto r = run(data("generated/scale_n16_m32.yaml") + " --task deliver --search dijkstra --max-memory 8M --json " + json);
  INFO(r.out);
  CHECK(r.rc == 1);
  CHECK(r.out.find("stopped") != std::string::npos);
  CHECK(r.out.find("memory budget (8.0 MiB, --max-memory)") != std::string::npos);
  CHECK(r.out.find("internal error") == std::string::npos);
  std::ifstream in(json);
  auto j = nlohmann::json::parse(in);
  CHECK(j["status"] == "stopped");
  CHECK(j["cost"].is_null());
  CHECK(j["stats"]["stopped_at"].get<std::string>().find("--max-memory") != std::string::npos);
  auto nodes = run(data("generated/aisle_n16_m32.yaml") + " --task deliver --search astar --max-nodes 20000");
  INFO(nodes.out);
  CHECK(nodes.rc == 1);
  CHECK(nodes.out.find("the budget of 20000 stored nodes (--max-nodes)") != std::string::npos);
  CHECK(nodes.out.find("--search auto (the default) or greedy") != std::string::npos);   // the hint
  auto t = run(data("generated/scale_n16_m32.yaml") + " --task deliver --search dijkstra --time-limit 0.2");
  CHECK(t.rc == 1);
  CHECK(t.out.find("timeout") != std::string::npos);
}

TEST_CASE("task-plan: sizes and scenes it cannot take are bad input", "[cli]") {
  for (const char* m : {"abc", "-1G", "4X", "0"}) {
    auto r = run(data("baxter.yaml") + " --task phi4 --max-memory " + m);
    INFO(m << "\n" << r.out);
    CHECK(r.rc == 2);
    CHECK(r.out.find("--max-memory") != std::string::npos);
  }
  for (const char* m : {"512M", "1.5G", "2GiB", "300"}) CHECK(run(data("baxter.yaml") + " --task phi4 -q --max-memory " + m).rc == 0);
  // 150 objects in 300 locations do not pack into 1024 bits...
  std::string y = "locations:\n";
  for (int i = 0; i < 300; ++i) y += "  - {name: L" + std::to_string(i) + "}\n";
  y += "objects:\n";
  for (int i = 0; i < 150; ++i) y += "  - {name: o" + std::to_string(i) + ", at: L" + std::to_string(i) + "}\n";
  const std::string file = tmp("too_wide.yaml");
  std::ofstream(file) << y;
  auto r = run(file + " --formula \"F(o0@L200)\" --relevance off");
  INFO(r.out);
  CHECK(r.rc == 2);
  CHECK(r.out.find("needs 1370 bits") != std::string::npos);
  CHECK(r.out.find("at most 16 words (1024 bits") != std::string::npos);
  // ... but the task names one of them: the other 149 are left out.
  const std::string json = tmp("too_wide.json");
  auto reduced = run(file + " --formula \"F(o0@L200)\" --json " + json);
  INFO(reduced.out);
  CHECK(reduced.rc == 0);
  CHECK(reduced.out.find("guide: cost 3 under the initial weights (optimal)") != std::string::npos);
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  CHECK(j["stats"]["left_out_objects"] == 149);
  CHECK(j["steps"][0]["objects"].size() == 150);
}

TEST_CASE("task-plan with Boost.Graph's searches: the same optimal cost as ours", "[cli]") {
  for (const char* s : {"astar", "dijkstra", "bgl-astar", "bgl-dijkstra"}) {
    auto r = run(data("generated/pr2_2_k4.yaml") + " --task phi3 --search " + s);
    INFO(s << "\n" << r.out);
    CHECK(r.rc == 0);
    CHECK(r.out.find(std::string(s) + " search") != std::string::npos);
    CHECK(r.out.find("guide: cost 13 under the initial weights (optimal)") != std::string::npos);
  }
}

TEST_CASE("task-plan --automaton: lazy and explicit plan alike, auto goes lazy beyond an explicit DFA", "[cli]") {
  for (const char* a : {"explicit", "lazy", "auto"}) {
    auto r = run(data("generated/pr2_2_k4.yaml") + " --task phi3 --search astar --automaton " + a);
    INFO(a << "\n" << r.out);
    CHECK(r.rc == 0);
    CHECK(r.out.find("guide: cost 13 under the initial weights (optimal)") != std::string::npos);
    CHECK(r.out.find(std::string(a) == "lazy" ? "DFA on the fly" : "DFA 16 states") != std::string::npos);
  }
  const std::string json = tmp("task_plan_lazy.json");
  auto r = run(data("generated/pr2_2_k24.yaml") + " --task phi3 --search astar --json " + json);
  INFO(r.out);
  REQUIRE(r.rc == 0);
  CHECK(r.out.find("DFA on the fly") != std::string::npos);
  CHECK(r.out.find("guide: cost 53 under the initial weights (optimal)") != std::string::npos);
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  CHECK(j["stats"]["automaton"] == "lazy");
  CHECK(j["stats"]["dfa_states"].get<int>() < 1000);
  // validate replays the on-the-fly automaton and checks the plan's state
  // numbers up to a renaming; one number given to two states is an error.
  auto v = ltlmp::test::run_ltlmp("validate " + data("generated/pr2_2_k24.yaml") + " " + json);
  INFO(v.out);
  CHECK(v.rc == 0);
  auto bad = j;
  const auto first = bad["steps"][0]["dfa_state"];
  for (auto& st : bad["steps"])
    if (st["dfa_state"] != first) { st["dfa_state"] = first; break; }
  const std::string bad_json = tmp("task_plan_lazy_bad.json");
  std::ofstream(bad_json) << bad.dump();
  auto vb = ltlmp::test::run_ltlmp("validate " + data("generated/pr2_2_k24.yaml") + " " + bad_json);
  INFO(vb.out);
  CHECK(vb.rc == 1);
  CHECK(vb.out.find("on-the-fly automaton") != std::string::npos);
  auto eager = run(data("generated/pr2_2_k4.yaml") + " --task phi3 --automaton eager");
  CHECK(eager.rc == 2);
}

TEST_CASE("task-plan --dot draws the guide through the product, DFA state changes marked", "[cli]") {
  const std::string dot = tmp("guide_phi4.dot"), json = tmp("guide_phi4.json");
  auto r = run(data("baxter.yaml") + " --task phi4 --search astar -q --dot " + dot + " --json " + json);
  REQUIRE(r.rc == 0);
  const std::string text = slurp(dot);
  std::ifstream jin(json);
  const auto j = nlohmann::json::parse(jin);
  const auto& steps = j["steps"];
  REQUIRE(steps.size() > 2);
  CHECK(text.rfind("digraph guide {", 0) == 0);
  std::size_t changes = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    CHECK(text.find("  n" + std::to_string(i) + " [label=\"" + std::to_string(i) + "  " +
                    steps[i]["action"].get<std::string>()) != std::string::npos);
    if (i > 0) {
      const int a = steps[i - 1]["dfa_state"], b = steps[i]["dfa_state"];
      const std::string edge = "  n" + std::to_string(i - 1) + " -> n" + std::to_string(i) + " [";
      const auto at = text.find(edge);
      REQUIRE(at != std::string::npos);
      const std::string line = text.substr(at, text.find('\n', at) - at);
      CHECK((line.find("color=red") != std::string::npos) == (a != b));
      if (a != b) {
        ++changes;
        CHECK(line.find("q " + std::to_string(a) + " -> " + std::to_string(b)) != std::string::npos);
      }
    }
  }
  CHECK(changes >= 4);   // phi4: can, then snack and tip jar at two customers
  CHECK(text.find("n" + std::to_string(steps.size() - 1) + " [label=") != std::string::npos);
  CHECK(text.find("peripheries=2") != std::string::npos);   // the accepting end
  CHECK(text.find("grasp can at") != std::string::npos);
  // Graphviz renders it (setup-debian.sh installs graphviz).
  if (std::system("command -v dot > /dev/null 2>&1") == 0) {
    const std::string svg = tmp("guide_phi4.svg");
    CHECK(std::system(("dot -Tsvg " + dot + " -o " + svg).c_str()) == 0);
    CHECK(slurp(svg).find("<svg") != std::string::npos);
  } else {
    WARN("dot not found: the rendering is not checked");
  }
  // No guide: a graph that says so.
  auto inf = run(data("baxter.yaml") + " --formula \"F(can@trash & !can@trash)\" -q --dot " + dot);
  CHECK(inf.rc == 1);
  CHECK(slurp(dot).find("no guide") != std::string::npos);
}

TEST_CASE("task-plan with two arms: the multi abstraction by default, a handoff, both arms in the plan file", "[cli][multi]") {
  const std::string json = tmp("task_plan_handoff.json");
  auto r = run(data("two_arms/handoff.yaml") + " --task deliver --json " + json);
  INFO(r.out);
  REQUIRE(r.rc == 0);
  CHECK(r.out.find("(multi abstraction") != std::string::npos);
  CHECK(r.out.find("left: grasp cup at A") != std::string::npos);
  CHECK(r.out.find("left: hand cup to right at H") != std::string::npos);
  CHECK(r.out.find("right: place cup at B") != std::string::npos);
  std::ifstream in(json);
  auto j = nlohmann::json::parse(in);
  CHECK(j["abstraction"] == "multi");
  CHECK(j["cost"] == 7);
  bool handed = false;
  for (const auto& s : j["steps"]) {
    REQUIRE(s["arms"].size() == 2);
    CHECK(s["arms"][0]["name"] == "left");
    // The left arm never stands where only the right one reaches.
    CHECK(s["arms"][0]["ee"] != "B");
    CHECK(s["arms"][1]["ee"] != "A");
    handed |= s["arm"] == "right" && s["arms"][1]["holding"] == "cup" && s["arms"][1]["ee"] == "H";
  }
  CHECK(handed);
  // A one-arm abstraction named on it, and motions for it: exit 2, saying why.
  auto m = run(data("two_arms/handoff.yaml") + " --task deliver --abstraction manipulation");
  CHECK(m.rc == 2);
  CHECK(m.out.find("--abstraction manipulation: the scene has 2 arms") != std::string::npos);
  auto p = ltlmp::test::run_ltlmp("plan " + data("two_arms/handoff.yaml") + " --task deliver");
  CHECK(p.rc == 2);   // a task-level scene: no geometry to plan motions in
  CHECK(p.out.find("the scenario has no `geometry:` key") != std::string::npos);
}

TEST_CASE("task-plan --cost makespan: the guide that ends first, its makespan in the plan file", "[cli][multi][makespan]") {
  const auto [r, j] = plan_json(data("two_arms/pr2_2_k4.yaml") + " --task deliveries --search astar --cost makespan",
                                "task_plan_makespan.json");
  INFO(r.out);
  REQUIRE(r.rc == 0);
  CHECK(r.out.find("guide: makespan 3 (optimal) with the arms acting at once") != std::string::npos);
  CHECK(j["stats"]["minimised"] == "makespan");
  CHECK(j["stats"]["makespan"] == 3);
  CHECK(j["cost"] == 6);   // the tie-break: no more actions than the sum-optimal guide's
  CHECK(j["stats"]["optimal"] == true);
  // One arm: the makespan is the sum of actions (PR2-2 phi3 k=4: 13).
  auto one = run(data("pr2_2_k4.yaml") + " --task phi3 --search astar --cost makespan");
  INFO(one.out);
  CHECK(one.rc == 0);
  CHECK(one.out.find("guide: makespan 13 (optimal)") != std::string::npos);
  // The naive abstraction counts its own coarser moves; the makespan is the
  // explicit steps' (the cost), and validate agrees.
  const auto [n, nj] = plan_json(data("pr2_1.yaml") + " --task phi1 --abstraction naive --cost makespan",
                                 "task_plan_makespan_naive.json");
  INFO(n.out);
  REQUIRE(n.rc == 0);
  CHECK(nj["stats"]["makespan"] == nj["cost"]);
  CHECK(n.out.find("guide: makespan 7 (optimal)") != std::string::npos);
  CHECK(ltlmp::test::run_ltlmp("validate " + data("pr2_1.yaml") + " " + tmp("task_plan_makespan_naive.json")).rc == 0);
  auto bad = run(data("two_arms/pr2_2_k4.yaml") + " --task deliveries --cost time");
  CHECK(bad.rc == 2);
  CHECK(bad.out.find("--cost") != std::string::npos);
}
