// ltlmp task-plan: a guide for a scenario's task on the product of an
// abstraction with the task's DFA (contracts §3, §5; docs/plan-format.md).
#include <CLI/CLI.hpp>
#include <chrono>
#include <fmt/core.h>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include <ltlmp/abstraction/manipulation.hpp>
#include <ltlmp/abstraction/naive.hpp>
#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/ltl/parse.hpp>
#include <ltlmp/planner/guide_dot.hpp>
#include <ltlmp/planner/steps.hpp>
#include <ltlmp/product/dispatch.hpp>
#include <ltlmp/product/guide.hpp>
#include <ltlmp/search/best_first.hpp>
#include <ltlmp/scene/load.hpp>

#include "command.hpp"
#include "html_output.hpp"
#include "task_input.hpp"

namespace ltlmp::cli {
namespace {

struct Options {
  std::string scenario, task, formula, json, dot, html;
  std::string abstraction = "manipulation";
  std::string search = "dijkstra";
  std::string semantics = "cosafe";
  std::string automaton = "auto";
  double weight = 2.0;
  double time_limit = 0;
  std::string max_memory;
  std::uint64_t max_nodes = 0;
  std::string symmetry = "on";
  bool product_size = false;
  bool quiet = false;
};

// One JSON object per explicit step (contracts §5), by name.
nlohmann::json step_json(const scene::Scenario& s, const product::GuideStep& g) {
  const planner::PlanStep p = planner::to_plan_step(s, g);
  nlohmann::json objs = nlohmann::json::object();
  for (const auto& [name, at] : p.objects) objs[name] = at;
  return {{"action", p.action},
          {"ee", p.ee},
          {"holding", p.holding ? nlohmann::json(*p.holding) : nlohmann::json(nullptr)},
          {"objects", objs},
          {"dfa_state", p.dfa_state}};
}

template <class A>
int run_with(const Options& opt, const scene::Scenario& s, const automaton::Dfa& dfa, const std::string& formula) {
  std::optional<A> abs;
  std::optional<product::Product<A>> prod;
  try {
    abs.emplace(s);
    prod.emplace(*abs, dfa, s);
  } catch (const std::length_error& e) {
    throw BadInput(std::string(e.what()));
  }
  const product::Strategy strat = parse_strategy(opt.search);
  product::GuideOptions go;
  go.strategy = strat;
  go.weight = opt.weight;
  if (opt.time_limit > 0) go.stop.time_limit_s = opt.time_limit;
  go.stop.max_memory_bytes = opt.max_memory.empty() ? default_memory_budget() : parse_memory(opt.max_memory);
  if (opt.max_nodes > 0) go.stop.max_stored = opt.max_nodes;
  go.symmetry = opt.symmetry == "on";
  go.progress = progress_printer("task-plan", opt.quiet);
  auto g = product::find_guide(*prod, go);

  std::optional<search::Stats> whole;
  if (opt.product_size) whole = search::explore_all(*prod, search::StopCondition::memory(go.stop.max_memory_bytes));

  const char* status = search::to_string(g.status, g.stats.stop_reason);
  if (!opt.quiet) {
    fmt::print("task-plan {}: {} ({} abstraction, {} search{}), {}\n", s.name(), status, abs->name(), opt.search,
               strat == product::Strategy::WeightedAStar ? fmt::format(" w={}", opt.weight) : "", describe_dfa(dfa));
    if (g) {
      std::string optimal;
      if (g.optimal)
        optimal = g.cost == g.initial_cost ? " (optimal)"
                                           : fmt::format(" (optimal: {} moves of the {} abstraction)", g.cost, abs->name());
      fmt::print("guide: cost {} under the initial weights{}, {} steps\n", g.initial_cost, optimal, g.steps.size());
      int n = 0;
      for (const auto& line : planner::readable_guide(s, g.steps)) fmt::print("  {:3}. {}\n", ++n, line);
      if (g.steps.size() == 1) fmt::print("  (nothing to do: the initial state already satisfies the task)\n");
    } else if (g.status == search::Status::Infeasible) {
      fmt::print("the task cannot be achieved in the {} abstraction (the product was exhausted)\n", abs->name());
    } else {
      fmt::print("no guide: the search stopped at {}\n", search::describe(g.stats.stop_reason, go.stop));
      if (strat == product::Strategy::Dijkstra || strat == product::Strategy::AStar ||
          strat == product::Strategy::WeightedAStar)
        fmt::print("(for a scene this large, --search greedy finds a guide fast, and --search anytime with a "
                   "--time-limit improves it)\n");
    }
    fmt::print("search: {} expanded, {} generated, {} stored ({:.1f} bytes/node, peak {}), {:.3f} s\n",
               g.stats.expanded, g.stats.generated, g.stats.stored, g.stats.bytes_per_node,
               format_bytes(g.stats.peak_bytes), g.stats.time_s);
    if (whole) {
      if (whole->stop_reason != search::StopReason::None)
        fmt::print("reachable product |P|: more than {} nodes (stopped at {})\n", whole->stored,
                   search::describe(whole->stop_reason, go.stop));
      else
        fmt::print("reachable product |P|: {} nodes ({:.3f} s)\n", whole->stored, whole->time_s);
    }
  }

  if (!opt.dot.empty()) {
    std::vector<planner::PlanStep> steps;
    for (const auto& st : g.steps) steps.push_back(planner::to_plan_step(s, st));
    std::ofstream out(opt.dot);
    if (!out) throw BadInput("cannot write '" + opt.dot + "'");
    out << planner::guide_dot(steps, formula, bool(g));
  }

  if (!opt.json.empty() || !opt.html.empty()) {
    nlohmann::json j;
    j["status"] = status;
    j["formula"] = formula;
    j["semantics"] = opt.semantics;
    j["abstraction"] = std::string(abs->name());
    j["search"] = opt.search;
    j["cost"] = g ? nlohmann::json(g.initial_cost) : nlohmann::json(nullptr);
    nlohmann::json steps = nlohmann::json::array();
    for (const auto& st : g.steps) steps.push_back(step_json(s, st));
    j["steps"] = steps;
    nlohmann::json stats = {{"dfa_states", dfa.num_states()},
                            {"automaton", dfa.on_the_fly() ? "lazy" : "explicit"},
                            {"product_nodes", g.stats.stored},
                            {"expanded", g.stats.expanded},
                            {"generated", g.stats.generated},
                            {"bytes_per_node", g.stats.bytes_per_node},
                            {"task_time_s", g.stats.time_s},
                            {"motion_time_s", 0.0},
                            {"iterations", 1}};
    stats["optimal"] = g.optimal;
    stats["peak_bytes"] = g.stats.peak_bytes;
    stats["symmetry"] = go.symmetry;
    if (g.status == search::Status::Stopped) stats["stopped_at"] = search::describe(g.stats.stop_reason, go.stop);
    if (whole && whole->stop_reason == search::StopReason::None) stats["reachable_product_nodes"] = whole->stored;
    j["stats"] = stats;
    if (!opt.json.empty()) {
      std::ofstream out(opt.json);
      if (!out) throw BadInput("cannot write '" + opt.json + "'");
      out << j.dump(2) << "\n";
    }
    if (!opt.html.empty()) {
      const auto plan = planner::parse_plan(j.dump(), "the guide");
      if (!plan) throw std::logic_error("task-plan --html: " + plan.error);  // our own JSON: a bug
      write_html(opt.html, s, *plan.plan, nullptr);
    }
  }
  return g ? kExitOk : kExitNoPlan;
}

Runner setup(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  app.add_option("scenario", opt->scenario, "scenario file (YAML, docs/scenarios.md)")->required();
  app.add_option("--task", opt->task, "name of a formula in the scenario's tasks: map");
  app.add_option("--formula", opt->formula, "task formula (co-safe LTL, docs/ltl.md)");
  app.add_option("--abstraction", opt->abstraction, "manipulation (thesis Sec. 4.1, default) or naive (Sec. 5.5)")
      ->check(CLI::IsMember({"manipulation", "naive"}));
  app.add_option("--search", opt->search,
                 "dijkstra (default), astar, wastar (weighted A*), greedy, anytime (greedy, then improved until optimal), "
                 "or bgl-dijkstra / bgl-astar (Boost.Graph's, for comparison)")
      ->check(CLI::IsMember({"dijkstra", "astar", "wastar", "greedy", "anytime", "bgl-dijkstra", "bgl-astar"}));
  app.add_option("--weight", opt->weight, "weight w >= 1 of weighted A* (default 2)");
  app.add_option("--semantics", opt->semantics, "cosafe (default) or ltlf")->check(CLI::IsMember({"cosafe", "ltlf"}));
  app.add_option("--automaton", opt->automaton,
                 "explicit (the whole minimal DFA), lazy (DFA states built as the search reaches them) or auto "
                 "(default: explicit when small)")
      ->check(CLI::IsMember({"explicit", "lazy", "auto"}));
  app.add_option("--time-limit", opt->time_limit, "give up after SECONDS (status timeout, exit 1)");
  app.add_option("--max-memory", opt->max_memory,
                 "memory budget of the search, e.g. 2G or 512M (default: half of the physical memory; "
                 "status stopped, exit 1)");
  app.add_option("--max-nodes", opt->max_nodes,
                 "budget of stored product nodes (default: none; status stopped, exit 1; unlike memory, the same "
                 "on every machine)");
  app.add_option("--symmetry", opt->symmetry,
                 "on (default): search one state per orbit of the task's symmetries (interchangeable objects "
                 "and locations; exact); off: the plain product")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--json", opt->json, "write the plan JSON (docs/plan-format.md) to FILE");
  app.add_option("--html", opt->html, "write the guide as a self-contained HTML replay to FILE (docs/viewer.md)");
  app.add_option("--dot", opt->dot, "write the guide through the product as Graphviz DOT to FILE (dot -Tsvg renders it)");
  app.add_flag("--product-size", opt->product_size,
               "also explore the whole reachable product and report its size (the thesis' |P|)");
  app.add_flag("-q,--quiet", opt->quiet, "print nothing on stdout");
  return [opt]() -> int {
    if (!(opt->weight >= 1.0)) throw BadInput(fmt::format("--weight {}: must be at least 1", opt->weight));
    auto loaded = scene::load_scenario_file(opt->scenario);
    if (!loaded) throw BadInput(loaded.error);
    const scene::Scenario& s = *loaded.scenario;
    const auto sem = opt->semantics == "ltlf" ? automaton::Semantics::Ltlf : automaton::Semantics::CoSafe;
    const TaskInput task = read_task(s, opt->scenario, opt->task, opt->formula, sem, *automaton::parse_tier(opt->automaton));
    try {
      return product::with_abstraction(opt->abstraction, s, task.dfa, [&]<class A>() {
        return run_with<A>(*opt, s, task.dfa, task.formula);
      });
    } catch (const std::length_error& e) {
      throw BadInput(std::string(e.what()));
    }
  };
}

const Registration reg{"task-plan", "plan a guide for a scenario's task on the abstraction x DFA product", setup};

}  // namespace
}  // namespace ltlmp::cli
