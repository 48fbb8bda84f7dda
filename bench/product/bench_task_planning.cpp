// Task planning benchmarks: thesis Table 5.1 (PR2-1, PR2-2 phi3 k = 2..8,
// Baxter) and Table 5.2 (Baxter task, 3 objects in 6..12 locations, 4 and 5
// objects in 6), for both abstractions and every search strategy, plus the
// whole reachable product |P|; and the scale family (docs/scenarios.md: 6 to
// 64 objects in 12 to 128 locations) for every strategy, in the node width the
// scene needs, with and without the relevance reduction. Counters: generated / expanded / stored nodes, bytes per
// stored node, peak bytes of the search's tables, generated nodes per
// second, guide cost, whether it is proven optimal, solved.
//
//   bench_task_planning --benchmark_filter='pr2_2_k5/'     one instance
//   bench_task_planning --benchmark_filter='^scale/'       the scale family (~15 min)
//   bench_task_planning --benchmark_filter='^engines/'     ours vs Boost.Graph's A*/Dijkstra
//   bench_task_planning --benchmark_filter='^lazy/'        explicit vs on-the-fly automata (~2 min)
//   LTLMP_BENCH_BIG=1 bench_task_planning                  adds Dijkstra at k = 7, 8
//
// Scale rows give each search 60 s (anytime: 10 s, the improvement window
// the issue asks about); a row that runs out says solved = 0.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include <ltlmp/abstraction/manipulation.hpp>
#include <ltlmp/abstraction/multi_arm.hpp>
#include <ltlmp/abstraction/naive.hpp>
#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/product/dispatch.hpp>
#include <ltlmp/product/guide.hpp>
#include <ltlmp/product/makespan.hpp>
#include <ltlmp/search/best_first.hpp>
#include <ltlmp/scene/load.hpp>
#include <ltlmp/scene/relevance.hpp>

using namespace ltlmp;

namespace {

struct Instance {
  std::string name;
  std::shared_ptr<scene::Scenario> scene;
  std::shared_ptr<automaton::Dfa> dfa;
};

Instance load(const std::string& file, const std::string& task, const std::string& name) {
  auto r = scene::load_scenario_file(std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/" + file);
  if (!r) throw std::runtime_error(r.error);
  auto t = automaton::translate(*r.scenario->task(task));
  if (!t) throw std::runtime_error(t.error);
  return {name, std::make_shared<scene::Scenario>(std::move(*r.scenario)), std::make_shared<automaton::Dfa>(std::move(*t.dfa))};
}

template <class A>
void plan(benchmark::State& state, Instance in, product::Strategy strat) {
  A abs(*in.scene);
  product::Product<A> p(abs, *in.dfa, *in.scene);
  product::Guide<std::uint64_t> g;
  for (auto _ : state) {
    g = product::find_guide(p, strat, 2.0);
    benchmark::DoNotOptimize(g.cost);
  }
  state.counters["generated"] = static_cast<double>(g.stats.generated);
  state.counters["expanded"] = static_cast<double>(g.stats.expanded);
  state.counters["stored"] = static_cast<double>(g.stats.stored);
  state.counters["bytes_per_node"] = g.stats.bytes_per_node;
  state.counters["gen_per_s"] = benchmark::Counter(static_cast<double>(g.stats.generated), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["cost"] = g.initial_cost;
  state.counters["peak_bytes"] = static_cast<double>(g.stats.peak_bytes);
  state.counters["dfa_states"] = static_cast<double>(in.dfa->num_states());
}

// The makespan cost (docs/search.md "Makespan"): the product with the
// round's bits reserved, every strategy minimising the makespan; counters
// as plan()'s, `makespan` the guide's.
template <class A>
void plan_makespan(benchmark::State& state, Instance in, product::Strategy strat) {
  A abs(*in.scene);
  product::Product<A> p(abs, *in.dfa, *in.scene, product::kMaxStateBits, product::makespan_round_bits(abs.num_arms()));
  product::GuideOptions o;
  o.strategy = strat;
  o.cost = product::Cost::Makespan;
  o.stop.time_limit_s = 120;
  product::Guide<typename A::node_type> g;
  for (auto _ : state) {
    g = product::find_guide(p, o);
    benchmark::DoNotOptimize(g.cost);
  }
  state.counters["generated"] = static_cast<double>(g.stats.generated);
  state.counters["expanded"] = static_cast<double>(g.stats.expanded);
  state.counters["stored"] = static_cast<double>(g.stats.stored);
  state.counters["makespan"] = g.cost;
  state.counters["cost"] = g.initial_cost;
  state.counters["optimal"] = g.optimal ? 1 : 0;
}

// Our engine against Boost.Graph's on the same graph (the plain product, no
// symmetry reduction, so that both search the thesis' graph).
void engines(benchmark::State& state, Instance in, product::Strategy strat) {
  abstraction::Manipulation abs(*in.scene);
  product::Product<abstraction::Manipulation> p(abs, *in.dfa, *in.scene);
  product::GuideOptions o;
  o.strategy = strat;
  o.symmetry = false;
  product::Guide<std::uint64_t> g;
  for (auto _ : state) {
    g = product::find_guide(p, o);
    benchmark::DoNotOptimize(g.cost);
  }
  state.counters["cost"] = g.initial_cost;
  state.counters["expanded"] = static_cast<double>(g.stats.expanded);
  state.counters["generated"] = static_cast<double>(g.stats.generated);
  state.counters["stored"] = static_cast<double>(g.stats.stored);
  state.counters["bytes_per_node"] = g.stats.bytes_per_node;
  state.counters["peak_bytes"] = static_cast<double>(g.stats.peak_bytes);
  state.counters["gen_per_s"] =
      benchmark::Counter(static_cast<double>(g.stats.generated), benchmark::Counter::kIsIterationInvariantRate);
}

// A scale-family row: the width the scene needs, a time limit, one or a few
// iterations (rows take up to a minute). With `relevance` (what task-plan
// does by default) on the scene without the objects the task cannot need
// moved (scene/relevance.hpp); `whole/` rows search every object.
void scale_plan(benchmark::State& state, Instance in, product::Strategy strat, double limit, bool relevance) {
  const auto red = relevance ? scene::reduce_irrelevant(*in.scene, in.dfa->aps()) : std::nullopt;
  const scene::Scenario& sc = red ? red->scenario : *in.scene;
  product::with_abstraction("manipulation", sc, *in.dfa, [&]<class A>() {
    A abs(sc);
    product::Product<A> p(abs, *in.dfa, sc);
    product::GuideOptions o;
    o.strategy = strat;
    o.stop.time_limit_s = limit;
    product::Guide<typename product::Product<A>::state_type> g;
    for (auto _ : state) {
      g = product::find_guide(p, o);
      benchmark::DoNotOptimize(g.cost);
    }
    state.counters["objects"] = static_cast<double>(in.scene->num_objects());
    state.counters["locations"] = static_cast<double>(in.scene->num_locations());
    state.counters["left_out"] = red ? static_cast<double>(red->dropped.size()) : 0.0;
    state.counters["words"] = static_cast<double>(A::kWords);
    state.counters["solved"] = g ? 1 : 0;
    state.counters["cost"] = g ? g.initial_cost : -1;
    state.counters["optimal"] = g.optimal ? 1 : 0;
    state.counters["expanded"] = static_cast<double>(g.stats.expanded);
    state.counters["stored"] = static_cast<double>(g.stats.stored);
    state.counters["peak_bytes"] = static_cast<double>(g.stats.peak_bytes);
    state.counters["search_s"] = g.stats.time_s;
  });
}

// A row of the automaton-tier comparison (docs/results.md, "Tasks too large
// for an explicit DFA"): each iteration translates the task in the given
// tier and plans, so that the explicit tier pays for its whole DFA.
void tier_plan(benchmark::State& state, std::string file, std::string task, automaton::Tier tier,
               product::Strategy strat, double limit) {
  auto r = scene::load_scenario_file(std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/" + file);
  if (!r) throw std::runtime_error(r.error);
  const scene::Scenario& sc = *r.scenario;
  const std::string f = *sc.task(task);
  double cost = -1, optimal = 0, solved = 0, expanded = 0, stored = 0, peak = 0, dfa_states = 0, dfa_bytes = 0;
  double search_s = 0;
  for (auto _ : state) {
    auto t = automaton::translate(f, automaton::Semantics::CoSafe, tier);
    if (!t) throw std::runtime_error(t.error);
    const automaton::Dfa& dfa = *t.dfa;
    product::with_abstraction("manipulation", sc, dfa, [&]<class A>() {
      A abs(sc);
      product::Product<A> p(abs, dfa, sc);
      product::GuideOptions o;
      o.strategy = strat;
      o.stop.time_limit_s = limit;
      auto g = product::find_guide(p, o);
      benchmark::DoNotOptimize(g.cost);
      solved = g ? 1 : 0;
      cost = g ? g.initial_cost : -1;
      optimal = g.optimal ? 1 : 0;
      expanded = static_cast<double>(g.stats.expanded);
      stored = static_cast<double>(g.stats.stored);
      peak = static_cast<double>(g.stats.peak_bytes);
      search_s = g.stats.time_s;
    });
    dfa_states = static_cast<double>(dfa.num_states());
    dfa_bytes = static_cast<double>(dfa.bytes());
  }
  state.counters["lazy"] = tier == automaton::Tier::Lazy ? 1 : 0;
  state.counters["dfa_states"] = dfa_states;
  state.counters["dfa_bytes"] = dfa_bytes;
  state.counters["solved"] = solved;
  state.counters["cost"] = cost;
  state.counters["optimal"] = optimal;
  state.counters["expanded"] = expanded;
  state.counters["stored"] = stored;
  state.counters["peak_bytes"] = peak;
  state.counters["search_s"] = search_s;
}

// After synergistic weight changes: the first guide's transitions zeroed
// except its first segment, which is raised by 3.5 (a "failed" segment).
template <class A>
void replan(benchmark::State& state, Instance in, product::Strategy strat) {
  A abs(*in.scene);
  product::Product<A> p(abs, *in.dfa, *in.scene);
  auto first = product::find_guide(p, product::Strategy::AStar);
  for (std::size_t i = 1; i < first.states.size(); ++i) {
    const auto a = p.node(first.states[i - 1]), b = p.node(first.states[i]);
    if (i < 4) p.raise_weight(a, b, 3.5);
    else p.zero_weight(a, b);
  }
  product::Guide<std::uint64_t> g;
  for (auto _ : state) {
    g = product::find_guide(p, strat, 2.0);
    benchmark::DoNotOptimize(g.cost);
  }
  state.counters["generated"] = static_cast<double>(g.stats.generated);
  state.counters["stored"] = static_cast<double>(g.stats.stored);
  state.counters["cost"] = g.cost;
}

template <class A>
void reachable(benchmark::State& state, Instance in) {
  A abs(*in.scene);
  product::Product<A> p(abs, *in.dfa, *in.scene);
  search::Stats st;
  for (auto _ : state) st = search::explore_all(p);
  state.counters["P"] = static_cast<double>(st.stored);
  state.counters["gen_per_s"] = benchmark::Counter(static_cast<double>(st.generated), benchmark::Counter::kIsIterationInvariantRate);
}

const char* strat_name(product::Strategy s) {
  switch (s) {
    case product::Strategy::Dijkstra: return "dijkstra";
    case product::Strategy::AStar: return "astar";
    case product::Strategy::WeightedAStar: return "wastar2";
    case product::Strategy::Greedy: return "greedy";
    case product::Strategy::Anytime: return "anytime";
    case product::Strategy::BglDijkstra: return "bgl_dijkstra";
    case product::Strategy::BglAStar: return "bgl_astar";
    case product::Strategy::Auto: return "auto";
  }
  return "?";
}

void add(const Instance& in, bool dijkstra = true) {
  for (auto s : {product::Strategy::Dijkstra, product::Strategy::AStar, product::Strategy::WeightedAStar,
                 product::Strategy::Greedy, product::Strategy::Anytime}) {
    if (s == product::Strategy::Dijkstra && !dijkstra) continue;
    benchmark::RegisterBenchmark((in.name + "/manipulation/" + strat_name(s)).c_str(),
                                 plan<abstraction::Manipulation>, in, s)
        ->Unit(benchmark::kMillisecond)->MinTime(0.2);
    benchmark::RegisterBenchmark((in.name + "/naive/" + strat_name(s)).c_str(), plan<abstraction::Naive>, in, s)
        ->Unit(benchmark::kMillisecond)->MinTime(0.2);
  }
}

int register_all() {
  const bool big = std::getenv("LTLMP_BENCH_BIG") != nullptr;
  // Table 5.1
  add(load("pr2_1.yaml", "phi1", "table51/pr2_1_phi1"));
  add(load("pr2_1.yaml", "phi2", "table51/pr2_1_phi2"));
  for (int k = 2; k <= 8; ++k)
    add(load("generated/pr2_2_k" + std::to_string(k) + ".yaml", "phi3", "table51/pr2_2_k" + std::to_string(k)),
        k <= 6 || big);
  add(load("baxter.yaml", "phi4", "table51/baxter_phi4"));
  // Table 5.2
  for (const char* v : {"o3_l6", "o3_l8", "o3_l10", "o3_l12", "o4_l6", "o5_l6"})
    add(load(std::string("generated/table52_") + v + ".yaml", "phi4", std::string("table52/") + v));
  // Two arms (issue 21, docs/results.md "Two arms"): PR2-2 k = 4 with both
  // arms at task level (the multi abstraction, sum of actions), the handoff
  // scene; rows two_arms/NAME/multi/STRATEGY.
  for (const auto& [file, task, name] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"two_arms/pr2_2_k4.yaml", "phi3", "two_arms/pr2_2_k4_phi3"},
           {"two_arms/pr2_2_k4.yaml", "phi2", "two_arms/pr2_2_k4_phi2"},
           {"two_arms/handoff.yaml", "there_and_back", "two_arms/handoff"}}) {
    auto in = load(file, task, name);
    for (auto s : {product::Strategy::Dijkstra, product::Strategy::AStar, product::Strategy::Greedy,
                   product::Strategy::Anytime})
      benchmark::RegisterBenchmark((in.name + "/multi/" + strat_name(s)).c_str(), plan<abstraction::MultiArm>, in, s)
          ->Unit(benchmark::kMillisecond)
          ->MinTime(0.2);
  }
  // The two-arm PR2-2 family (two_arms/generate.sh): rows
  // two_arms/family/pr2_2_kK/multi/STRATEGY, Dijkstra up to k = 6.
  for (int k = 2; k <= 8; ++k) {
    auto in = load("two_arms/generated/pr2_2_k" + std::to_string(k) + ".yaml", "phi3",
                   "two_arms/family/pr2_2_k" + std::to_string(k));
    for (auto s : {product::Strategy::Dijkstra, product::Strategy::AStar}) {
      if (s == product::Strategy::Dijkstra && k > 6 && !big) continue;
      benchmark::RegisterBenchmark((in.name + "/multi/" + strat_name(s)).c_str(), plan<abstraction::MultiArm>, in, s)
          ->Unit(benchmark::kMillisecond)
          ->MinTime(0.2);
    }
  }
  // The makespan (rows two_arms/makespan/NAME/multi/STRATEGY): the PR2-2
  // tasks with both arms and the family's mix at k = 4 (independent
  // deliveries; on the whole scene: task-plan's relevance reduction makes
  // k = 6 and 8 fast, docs/results.md).
  for (const auto& [file, task, name] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"two_arms/pr2_2_k4.yaml", "phi3", "pr2_2_k4_phi3"},
           {"two_arms/pr2_2_k4.yaml", "deliveries", "pr2_2_k4_deliveries"},
           {"two_arms/baxter.yaml", "phi4", "baxter_phi4"},
           {"two_arms/generated/pr2_2_k4.yaml", "mix", "family_k4_mix"}}) {
    auto in = load(file, task, "two_arms/makespan/" + name);
    for (auto s : {product::Strategy::Dijkstra, product::Strategy::AStar}) {
      if (s == product::Strategy::Dijkstra && name.find("family") != std::string::npos) continue;
      benchmark::RegisterBenchmark((in.name + "/multi/" + strat_name(s)).c_str(), plan_makespan<abstraction::MultiArm>,
                                   in, s)
          ->Unit(benchmark::kMillisecond)
          ->MinTime(0.2);
    }
  }
  // Replanning under changed weights (heap open list: fractional weights)
  for (int k : {4, 5}) {
    auto in = load("generated/pr2_2_k" + std::to_string(k) + ".yaml", "phi3", "replan/pr2_2_k" + std::to_string(k));
    for (auto s : {product::Strategy::Dijkstra, product::Strategy::AStar, product::Strategy::WeightedAStar,
                   product::Strategy::Greedy})
      benchmark::RegisterBenchmark((in.name + "/manipulation/" + strat_name(s)).c_str(),
                                   replan<abstraction::Manipulation>, in, s)
          ->Unit(benchmark::kMillisecond)->MinTime(0.2);
  }
  // Our engine vs Boost.Graph's (docs/results.md, "Boost.Graph").
  for (int k = 3; k <= 6; ++k) {
    auto in = load("generated/pr2_2_k" + std::to_string(k) + ".yaml", "phi3", "engines/pr2_2_k" + std::to_string(k));
    for (auto s : {product::Strategy::Dijkstra, product::Strategy::BglDijkstra, product::Strategy::AStar,
                   product::Strategy::BglAStar})
      benchmark::RegisterBenchmark((in.name + "/" + strat_name(s)).c_str(), engines, in, s)
          ->Unit(benchmark::kMillisecond)
          ->MinTime(0.2);
  }
  // The scale family: every strategy; Dijkstra where it finishes. Rows
  // `scale/` leave out what the task cannot need (task-plan's default);
  // `whole/` rows search every object, on the scenes where that differs.
  for (const char* name : {"scale_n6_m12", "scale_n8_m16", "aisle_n8_m16", "scale_n9_m16", "scale_n10_m20",
                           "scale_n12_m24", "aisle_n12_m24", "scale_n14_m28", "scale_n16_m32", "aisle_n16_m32",
                           "scale_n20_m40", "scale_n24_m48", "aisle_n24_m48", "scale_n32_m64", "aisle_n32_m64",
                           "scale_n48_m96", "aisle_n48_m96", "scale_n64_m128", "aisle_n64_m128"}) {
    for (bool relevance : {true, false}) {
      auto in = load(std::string("generated/") + name + ".yaml", "deliver",
                     std::string(relevance ? "scale/" : "whole/") + name);
      if (!relevance && !scene::reduce_irrelevant(*in.scene, in.dfa->aps())) continue;
      for (auto s : {product::Strategy::Dijkstra, product::Strategy::AStar, product::Strategy::WeightedAStar,
                     product::Strategy::Greedy, product::Strategy::Anytime}) {
        if (s == product::Strategy::Dijkstra && in.scene->num_objects() > 10) continue;
        const bool slow = s == product::Strategy::Dijkstra || s == product::Strategy::AStar ||
                          s == product::Strategy::Anytime;
        auto* b = benchmark::RegisterBenchmark((in.name + "/" + strat_name(s)).c_str(), scale_plan, in, s,
                                               s == product::Strategy::Anytime ? 10.0 : 60.0, relevance)
                      ->Unit(benchmark::kMillisecond);
        if (slow) b->Iterations(1);
        else b->MinTime(0.2);
      }
    }
  }
  // Explicit vs on-the-fly automata: where both work (PR2-2 k <= 10, Table
  // 5.2, Baxter phi4), then the families beyond any explicit DFA.
  auto tiers = [](const std::string& file, const std::string& task, const std::string& name, bool expl,
                  std::initializer_list<product::Strategy> strats, double limit = 60.0) {
    for (auto tier : {automaton::Tier::Explicit, automaton::Tier::Lazy}) {
      if (tier == automaton::Tier::Explicit && !expl) continue;
      for (auto s : strats) {
        const std::string row =
            "lazy/" + name + "/" + (tier == automaton::Tier::Lazy ? "lazy" : "explicit") + "/" + strat_name(s);
        auto* b = benchmark::RegisterBenchmark(row.c_str(), tier_plan, file, task, tier, s, limit)
                      ->Unit(benchmark::kMillisecond);
        if (limit > 5) b->MinTime(0.2);
        else b->Iterations(1);
      }
    }
  };
  using product::Strategy;
  for (int k : {4, 6, 8, 10, 12})
    tiers("generated/pr2_2_k" + std::to_string(k) + ".yaml", "phi3", "phi3_k" + std::to_string(k), true,
          {Strategy::AStar, Strategy::Greedy});
  for (int k : {4, 5, 6})
    tiers("generated/pr2_2_k" + std::to_string(k) + ".yaml", "phi3", "phi3_k" + std::to_string(k), true,
          {Strategy::Dijkstra});
  for (int k : {14, 16, 20, 24})
    tiers("generated/pr2_2_k" + std::to_string(k) + ".yaml", "phi3", "phi3_k" + std::to_string(k), false,
          {Strategy::AStar, Strategy::Greedy, Strategy::Anytime});
  tiers("baxter.yaml", "phi4", "baxter_phi4", true, {Strategy::Dijkstra, Strategy::AStar, Strategy::Greedy});
  for (const char* v : {"o3_l6", "o3_l8", "o3_l10", "o3_l12", "o4_l6", "o5_l6"})
    tiers(std::string("generated/table52_") + v + ".yaml", "phi4", std::string("table52_") + v, true,
          {Strategy::Dijkstra, Strategy::AStar, Strategy::Greedy});
  for (int k : {3, 4, 6, 8, 12, 16, 20, 24})
    tiers("generated/pr2_2_k" + std::to_string(k) + ".yaml", "phi2", "phi2_k" + std::to_string(k), k <= 4,
          {Strategy::AStar, Strategy::Greedy});
  for (int k : {4, 6, 8, 12, 16, 24})
    tiers("generated/pr2_2_k" + std::to_string(k) + ".yaml", "mix", "mix_k" + std::to_string(k), k <= 6,
          {Strategy::AStar, Strategy::Greedy}, k <= 6 ? 60.0 : 5.0);
  // Whole reachable product (the anchor of Table 5.1's |P|)
  for (int k = 2; k <= 4; ++k) {
    auto in = load("generated/pr2_2_k" + std::to_string(k) + ".yaml", "phi3", "reachable/pr2_2_k" + std::to_string(k));
    benchmark::RegisterBenchmark((in.name + "/manipulation").c_str(), reachable<abstraction::Manipulation>, in)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((in.name + "/naive").c_str(), reachable<abstraction::Naive>, in)
        ->Unit(benchmark::kMillisecond);
  }
  return 0;
}
const int registered = register_all();

}  // namespace
