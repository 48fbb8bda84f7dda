// The C++ side of the Python overhead bench (bench/python/overhead.py): one
// whole planner::task_plan call as ltlmp.task_plan makes it — the formula
// parsed, checked and translated, the product built, the guide searched, the
// plan file filled in — on a scenario loaded once.
//
//   bench_task_plan_call --benchmark_format=json
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <stdexcept>
#include <string>

#include <ltlmp/planner/task_plan.hpp>
#include <ltlmp/scene/load.hpp>

using namespace ltlmp;

namespace {

// The Python interpreter's heap keeps the pages a call frees (its own
// objects sit above them), so ltlmp.task_plan in a loop pays no page faults
// for the search's tables; a C++ loop whose heap glibc trims after every
// call pays about 180 faults per call here (PR2-2 k = 8: 13.9 ms instead of
// 9.1). For a like-for-like baseline this loop keeps its pages too.
const bool kKeepPages = [] {
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  return true;
}();

void task_plan_call(benchmark::State& state, const std::string& file, const std::string& task,
                    product::Strategy strategy) {
  auto loaded = scene::load_scenario_file(std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/" + file);
  if (!loaded) throw std::runtime_error(loaded.error);
  const scene::Scenario& s = *loaded.scenario;
  const std::string formula = *s.task(task);
  planner::TaskPlanOptions o;
  o.guide.strategy = strategy;
  double cost = 0;
  for (auto _ : state) {
    const auto t = planner::task_dfa(s, file, "", formula, automaton::Semantics::CoSafe, automaton::Tier::Auto);
    const auto r = planner::task_plan(s, t.dfa, t.formula, o);
    cost = r.plan.cost.value_or(-1);
    benchmark::DoNotOptimize(r.plan.steps.data());
  }
  state.counters["cost"] = cost;
}

}  // namespace

BENCHMARK_CAPTURE(task_plan_call, pr2_2_k4_phi3_astar, "pr2_2_k4.yaml", "phi3", product::Strategy::AStar)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(task_plan_call, pr2_2_k8_phi3_astar, "pr2_2_k8.yaml", "phi3", product::Strategy::AStar)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(task_plan_call, baxter_phi4_dijkstra, "baxter.yaml", "phi4", product::Strategy::Dijkstra)
    ->Unit(benchmark::kMicrosecond);
