// ltlmp task-plan: a guide for a scenario's task on the product of an
// abstraction with the task's DFA (contracts §3, §5; docs/plan-format.md).
#include <CLI/CLI.hpp>
#include <limits>
#include <csignal>
#include <fmt/core.h>
#include <memory>
#include <stdexcept>

#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/ltl/parse.hpp>
#include <ltlmp/planner/guide_dot.hpp>
#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/planner/task_plan.hpp>
#include <ltlmp/scene/load.hpp>

#include "command.hpp"
#include "html_output.hpp"
#include "interrupt.hpp"
#include "output.hpp"
#include "task_input.hpp"

// Its own namespace: unity batches (LTLMP_UNITY) put commands in one file.
namespace ltlmp::cli::cmd_task_plan {
namespace {

// The defaults are the library's (planner::TaskPlanOptions{}), which are
// `ltlmp task-plan`'s by definition: tests/planner/front_door_test.cpp.
struct Options {
  std::string scenario, task, formula, json, dot, html;
  std::string abstraction = planner::TaskPlanOptions{}.abstraction;   // empty: the scene's default
  std::string search = std::string(product::to_string(planner::TaskPlanOptions{}.guide.strategy));
  std::string cost = std::string(product::to_string(planner::TaskPlanOptions{}.guide.cost));
  std::string semantics = "cosafe";
  std::string automaton = "auto";
  double weight = planner::TaskPlanOptions{}.guide.weight;
  double time_limit = planner::TaskPlanOptions{}.guide.stop.time_limit_s;  // 0: none
  std::string max_memory;
  std::uint64_t max_nodes = 0;
  std::string symmetry = "on";
  std::string relevance = "on";
  bool product_size = false;
  bool quiet = false;
};

int run(const Options& opt, const scene::Scenario& s, const automaton::Dfa& dfa, const std::string& formula) {
  const product::Strategy strat = parse_strategy(opt.search);
  const InterruptScope interrupt;
  planner::TaskPlanOptions to;
  to.abstraction = opt.abstraction;
  to.semantics = opt.semantics == "ltlf" ? automaton::Semantics::Ltlf : automaton::Semantics::CoSafe;
  to.product_size = opt.product_size;
  to.relevance = opt.relevance == "on";
  product::GuideOptions& go = to.guide;
  go.strategy = strat;
  go.cost = opt.cost == "makespan" ? product::Cost::Makespan : product::Cost::Sum;
  go.weight = opt.weight;
  if (!(opt.time_limit >= 0)) throw BadInput(fmt::format("--time-limit {}: must be >= 0 (0: no limit)", opt.time_limit));
  go.stop.time_limit_s = opt.time_limit > 0 ? opt.time_limit : std::numeric_limits<double>::infinity();
  go.stop.max_memory_bytes = opt.max_memory.empty() ? default_memory_budget() : parse_memory(opt.max_memory);
  if (opt.max_nodes > 0) go.stop.max_stored = opt.max_nodes;
  go.symmetry = opt.symmetry == "on";
  go.progress = progress_printer("task-plan", opt.quiet);
  go.stop.cancel = interrupt.flag();
  planner::TaskPlanResult r;
  if (opt.abstraction == "manipulation" || opt.abstraction == "naive")
    if (const std::string why = s.one_arm_error(); !why.empty())
      throw BadInput(fmt::format("--abstraction {}: {}", opt.abstraction, why));
  try {
    r = planner::task_plan(s, dfa, formula, to);
  } catch (const std::length_error& e) {
    throw BadInput(std::string(e.what()));
  }
  const planner::PlanFile& pf = r.plan;
  const search::Stats& st = r.search;

  if (!opt.quiet) {
    fmt::print("task-plan {}: {} ({} abstraction, {} search{}), {}\n", s.name(), pf.status, r.abstraction, opt.search,
               strat == product::Strategy::WeightedAStar ? fmt::format(" w={}", opt.weight) : "", describe_dfa(dfa));
    if (interrupt.signal() != 0)
      fmt::print("interrupted ({}): {}\n", interrupt.signal() == SIGINT ? "SIGINT" : "SIGTERM",
                 pf.cost ? "the best guide so far, not proven optimal" : "no guide yet");
    if (pf.cost) {  // solved, or an anytime search stopped with its best guide
      const bool by_makespan = go.cost == product::Cost::Makespan;
      std::string optimal;
      if (by_makespan)
        fmt::print("guide: makespan {}{} with the arms acting at once, cost {} under the initial weights, {} steps\n",
                   pf.stats.makespan.value_or(r.cost), r.optimal ? " (optimal)" : "", *pf.cost, pf.steps.size());
      else {
        if (r.optimal)
          optimal = r.cost == *pf.cost ? " (optimal)"
                                       : fmt::format(" (optimal: {} moves of the {} abstraction)", r.cost, r.abstraction);
        fmt::print("guide: cost {} under the initial weights{}, {} steps\n", *pf.cost, optimal, pf.steps.size());
      }
      int n = 0;
      for (const auto& line : r.guide) fmt::print("  {:3}. {}\n", ++n, line);
      if (pf.steps.size() == 1) fmt::print("  (nothing to do: the initial state already satisfies the task)\n");
      if (pf.stats.makespan && !by_makespan)
        fmt::print("makespan: {} with the arms acting at once (this guide's schedule; the search minimised the sum "
                   "of actions: --cost makespan minimises it)\n",
                   *pf.stats.makespan);
    } else if (pf.status == "infeasible") {
      fmt::print("the task cannot be achieved in the {} abstraction (the product was exhausted)\n", r.abstraction);
      if (pf.explanation) fmt::print("why: {}\n", pf.explanation->text);
    } else if (interrupt.signal() == 0) {
      fmt::print("no guide: the search stopped at {}\n", r.stopped_at);
      if (strat == product::Strategy::Dijkstra || strat == product::Strategy::AStar ||
          strat == product::Strategy::WeightedAStar)
        fmt::print("(for a scene this large, --search auto (the default) or greedy finds a guide fast)\n");
    }
    fmt::print("search: {} expanded, {} generated, {} stored ({:.1f} bytes/node, peak {}), {:.3f} s\n", st.expanded,
               st.generated, st.stored, st.bytes_per_node, format_bytes(st.peak_bytes), st.time_s);
    if (r.reachable) {
      if (r.reachable->stop_reason != search::StopReason::None)
        fmt::print("reachable product |P|: more than {} nodes (stopped at {})\n", r.reachable->stored,
                   search::describe(r.reachable->stop_reason, go.stop));
      else
        fmt::print("reachable product |P|: {} nodes ({:.3f} s)\n", r.reachable->stored, r.reachable->time_s);
    }
  }

  if (!opt.dot.empty()) write_output(opt.dot, planner::guide_dot(pf.steps, formula, r.solved()));
  if (!opt.json.empty()) write_output(opt.json, planner::to_json(pf));
  if (!opt.html.empty()) write_html(opt.html, s, pf, nullptr);
  return interrupt.exit_code(r.solved() ? kExitOk : kExitNoPlan);
}

Runner setup(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  app.add_option("scenario", opt->scenario, "scenario file (YAML, docs/scenarios.md)")->required();
  app.add_option("--task", opt->task, "name of a formula in the scenario's tasks: map");
  app.add_option("--formula", opt->formula, "task formula (co-safe LTL, docs/ltl.md)");
  app.add_option("--abstraction", opt->abstraction, "manipulation (thesis Sec. 4.1, the default), naive (Sec. 5.5) or multi (several "
                 "arms with handoffs: the default for a scene with robot.arms, docs/abstractions.md)")
      ->check(CLI::IsMember({"manipulation", "naive", "multi"}));
  app.add_option("--search", opt->search,
                 "auto (default: a guide fast by greedy search, then improved and proven optimal within the time "
                 "limit, as anytime), dijkstra (the thesis'), astar, wastar (weighted A*), greedy, anytime, or "
                 "bgl-dijkstra / bgl-astar (Boost.Graph's, for comparison)")
      ->check(CLI::IsMember(strategy_choices()));
  app.add_option("--cost", opt->cost,
                 "sum (default: the number of moves, the thesis') or makespan (the arms acting at once: the guide "
                 "that ends first; docs/search.md \"Makespan\")")
      ->check(CLI::IsMember({"sum", "makespan"}));
  app.add_option("--weight", opt->weight, "weight w >= 1 of weighted A* (default 2)");
  app.add_option("--semantics", opt->semantics, "cosafe (default) or ltlf")->check(CLI::IsMember({"cosafe", "ltlf"}));
  app.add_option("--automaton", opt->automaton,
                 "explicit (the whole minimal DFA), lazy (DFA states built as the search reaches them) or auto "
                 "(default: explicit when small)")
      ->check(CLI::IsMember({"explicit", "lazy", "auto"}));
  app.add_option("--time-limit", opt->time_limit,
                 "give up after SECONDS (default 60, 0: no limit; status timeout, exit 1, or for auto and anytime "
                 "the best guide so far, not proven optimal)");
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
  app.add_option("--relevance", opt->relevance,
                 "on (default): leave out the objects the task cannot need moved, with the spots they stand on "
                 "(exact: the same optimal cost; docs/search.md); off: search with every object")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--json", opt->json, "write the plan JSON (docs/plan-format.md) to FILE");
  app.add_option("--html", opt->html, "write the guide as a self-contained HTML replay to FILE (docs/viewer.md)");
  app.add_option("--dot", opt->dot, "write the guide through the product as Graphviz DOT to FILE (dot -Tsvg renders it)");
  app.add_flag("--product-size", opt->product_size,
               "also explore the whole reachable product and report its size (the thesis' |P|)");
  app.add_flag("-q,--quiet", opt->quiet, "print nothing on stdout");
  return [opt]() -> int {
    if (!(opt->weight >= 1.0)) throw BadInput(fmt::format("--weight {}: must be at least 1", opt->weight));
    check_outputs({{"--json", opt->json}, {"--html", opt->html}, {"--dot", opt->dot}});
    auto loaded = scene::load_scenario_file(opt->scenario);
    if (!loaded) throw BadInput(loaded.error);
    const scene::Scenario& s = *loaded.scenario;
    const auto sem = opt->semantics == "ltlf" ? automaton::Semantics::Ltlf : automaton::Semantics::CoSafe;
    const TaskInput task = read_task(s, opt->scenario, opt->task, opt->formula, sem, *automaton::parse_tier(opt->automaton));
    return run(*opt, s, task.dfa, task.formula);
  };
}

const Registration reg{"task-plan", "plan a guide for a scenario's task on the abstraction x DFA product", setup};

}  // namespace
}  // namespace ltlmp::cli::cmd_task_plan
