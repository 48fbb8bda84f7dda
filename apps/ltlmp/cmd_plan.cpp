// ltlmp plan: the synergistic planner (thesis Sec. 4.2, docs/planner.md): a
// guide on the abstraction x DFA product whose every MOVE/HOLD segment has a
// collision-free joint path from OMPL (contracts §3, §5).
#include <CLI/CLI.hpp>
#include <csignal>
#include <chrono>
#include <fmt/core.h>
#include <memory>
#include <optional>
#include <stdexcept>

#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/ltl/parse.hpp>
#include <ltlmp/motion/errors.hpp>
#include <ltlmp/motion/ompl_backend.hpp>
#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/request.hpp>
#include <ltlmp/scene/load.hpp>

#include "command.hpp"
#include "html_output.hpp"
#include "interrupt.hpp"
#include "output.hpp"
#include "task_input.hpp"

// Its own namespace: unity batches (LTLMP_UNITY) put commands in one file.
namespace ltlmp::cli::cmd_plan {
namespace {

std::string on_off(bool b) { return b ? "on" : "off"; }

// Every default is the library's (planner::PlanRequest{}), which is
// `ltlmp plan`'s by definition: tests/planner/defaults_test.cpp.
struct Options {
  std::string scenario, task, formula, json, html;
  planner::PlanRequest rq;
  std::string search = std::string(product::to_string(planner::PlanRequest{}.options.search));
  std::optional<double> padding;
  std::string motion_reuse = std::string(motion::to_string(planner::PlanRequest{}.motion.reuse));
  std::string collision;  // empty: the scenario's geometry.collision
  std::vector<std::string> package_paths;
  std::string max_memory;
  std::uint64_t max_nodes = 0;
  std::string symmetry = on_off(planner::PlanRequest{}.options.symmetry);
  std::string relevance = on_off(planner::PlanRequest{}.options.relevance);
  std::string arms_at_once = on_off(planner::PlanRequest{}.options.arms_at_once);
  std::string automaton = "auto";
  std::string semantics = "cosafe";
  bool quiet = false;
};

int run(Options opt) {
  planner::PlanRequest& rq = opt.rq;
  planner::SynergisticOptions& so = rq.options;
  if (!(so.time_limit_s > 0)) throw BadInput(fmt::format("--time-limit {}: must be positive", so.time_limit_s));
  if (!(so.query_time_s > 0)) throw BadInput(fmt::format("--query-time {}: must be positive", so.query_time_s));
  if (opt.padding && !(*opt.padding >= 0.0 && *opt.padding < 1.0))
    throw BadInput(fmt::format("--padding {}: must be a distance in metres, >= 0 and below 1", *opt.padding));
  if (!(so.weight >= 1.0)) throw BadInput(fmt::format("--weight {}: must be at least 1", so.weight));
  if (!(so.weight_increase >= 0))
    throw BadInput(fmt::format("--weight-increase {}: must be >= 0", so.weight_increase));
  if (!(rq.motion.resolution > 0)) throw BadInput(fmt::format("--resolution {}: must be positive", rq.motion.resolution));
  check_outputs({{"--json", opt.json}, {"--html", opt.html}});
  try {
    rq.motion.reuse = motion::parse_motion_reuse(opt.motion_reuse);
  } catch (const std::invalid_argument& e) {
    throw BadInput(fmt::format("--motion-reuse {}: {}", opt.motion_reuse, e.what()));
  }
  auto loaded = scene::load_scenario_file(opt.scenario);
  if (!loaded) throw BadInput(loaded.error);
  const scene::Scenario& s = *loaded.scenario;
  so.semantics = opt.semantics == "ltlf" ? automaton::Semantics::Ltlf : automaton::Semantics::CoSafe;
  const TaskInput task =
      read_task(s, opt.scenario, opt.task, opt.formula, so.semantics, *automaton::parse_tier(opt.automaton));
  so.search = parse_strategy(opt.search);
  so.max_memory_bytes = opt.max_memory.empty() ? default_memory_budget() : parse_memory(opt.max_memory);
  if (opt.max_nodes > 0) so.max_stored = opt.max_nodes;
  so.symmetry = opt.symmetry == "on";
  so.relevance = opt.relevance == "on";
  so.arms_at_once = opt.arms_at_once == "on";
  rq.load.padding = opt.padding;
  if (!opt.collision.empty()) rq.load.collision = motion::parse_mesh_check(opt.collision);
  for (const auto& d : opt.package_paths) rq.load.package_paths.emplace_back(d);
  // The option's own spelling in messages: --abstraction X, --planner X.
  auto bad = [](const planner::RequestError& e) {
    return BadInput(e.option == "geometry" ? fmt::format("{}: {}", e.value, e.why)
                                           : fmt::format("--{} {}: {}", e.option, e.value, e.why));
  };
  std::string abstraction;
  planner::PlanWorld world;
  try {
    abstraction = planner::request_abstraction(s, rq);
    world = planner::load_plan_world(s, opt.scenario, rq.load);
  } catch (const planner::RequestError& e) {
    throw bad(e);
  } catch (const motion::GeometryError& e) {
    throw BadInput(e.what());
  }
  print_warnings("plan", world.world->warnings);
  for (const auto& n : world.notes) fmt::print(stderr, "plan: {}\n", n);

  // Progress on stderr about once a second, from the first second on.
  auto last = std::chrono::steady_clock::now();
  so.progress = [&](std::string_view line) {
    const auto now = std::chrono::steady_clock::now();
    if (opt.quiet || now - last < std::chrono::seconds(1)) return;
    last = now;
    fmt::print(stderr, "plan: {}\n", line);
  };
  const InterruptScope interrupt;
  so.cancel = interrupt.flag();
  planner::SynergisticResult r;
  try {
    r = planner::plan_request(s, task, world, rq);
  } catch (const planner::RequestError& e) {
    throw bad(e);
  } catch (const std::length_error& e) {
    throw BadInput(e.what());
  }
  const auto& pf = r.plan;

  if (!opt.quiet) {
    fmt::print("plan {}: {} ({} abstraction, {} search, {} motion planner, seed {})\n", s.name(), pf.status,
               abstraction, opt.search,
               rq.motion.reuse == motion::MotionReuse::roadmap ? "roadmap+" + rq.motion.planner : rq.motion.planner,
               rq.motion.seed);
    // Segments found dead without a query (no goal in this world state, or
    // dead before) are no failed queries: counted apart, so the numbers add up.
    fmt::print("iterations {}; segment queries {} ({} solved, {} failed{}), {} dead without a query, {} recalled\n",
               pf.stats.iterations, r.queries, r.segments_solved, r.segments_failed,
               r.relevance_probes ? fmt::format(", {} relevance probes", r.relevance_probes) : std::string(),
               r.segments_dead, r.segments_recalled);
    if (pf.stats.left_out_objects || !pf.stats.readded_objects.empty()) {
      std::string taken;
      for (const auto& o : pf.stats.readded_objects) taken += (taken.empty() ? "" : ", ") + o;
      if (pf.stats.left_out_objects)
        fmt::print("relevance: {} objects left out of the guide searches{}\n", *pf.stats.left_out_objects,
                   taken.empty() ? std::string() : "; found in the way and taken back: " + taken);
      else
        fmt::print("relevance: found in the way and taken back: {} (the last guide search had every object)\n",
                   taken);
    }
    fmt::print("time: task {:.3f} s, motion {:.3f} s, total {:.3f} s (+ {:.3f} s loading the geometry and images)\n",
               pf.stats.task_time_s, pf.stats.motion_time_s, r.time_s, world.load_s);
    if (!r.guide.empty()) {
      fmt::print("{}:\n", pf.status == "solved" ? fmt::format("guide (cost {:g}, {} steps, {} motions)", *pf.cost,
                                                             pf.steps.size(), pf.motions.size())
                                                : std::string("last guide tried"));
      int n = 0;
      for (const auto& line : r.guide) fmt::print("  {:3}. {}\n", ++n, line);
    }
    if (interrupt.signal() != 0)
      fmt::print("interrupted ({}): no plan with motions yet\n", interrupt.signal() == SIGINT ? "SIGINT" : "SIGTERM");
    else if (pf.status == "infeasible") {
      fmt::print("infeasible: {}\n", pf.explanation ? pf.explanation->text : "the product was exhausted");
      if (pf.explanation) {
        for (const auto& c : pf.explanation->causes) fmt::print("  root cause: {}\n", c);
        for (const auto& f : pf.explanation->facts) fmt::print("  because {}\n", f);
      }
    }
    else if (pf.status == "timeout")
      fmt::print("no plan within the time limit ({} s)\n", so.time_limit_s);
    else if (pf.status == "stopped")
      fmt::print("no plan: a guide search reached its budget (--max-memory {}{})\n", format_bytes(so.max_memory_bytes),
                 opt.max_nodes > 0 ? fmt::format(", --max-nodes {}", opt.max_nodes) : std::string());
  }
  if (!opt.json.empty()) write_output(opt.json, planner::to_json(pf));
  if (!opt.html.empty()) write_html(opt.html, s, pf, world.world.get());
  return interrupt.exit_code(r.solved() ? kExitOk : kExitNoPlan);
}

Runner setup(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  app.add_option("scenario", opt->scenario, "scenario file with a geometry: key (docs/scenarios.md, docs/geometry.md)")
      ->required();
  app.add_option("--task", opt->task, "name of a formula in the scenario's tasks: map");
  app.add_option("--formula", opt->formula, "task formula (co-safe LTL, or LTLf with --semantics ltlf; docs/ltl.md)");
  app.add_option("--semantics", opt->semantics,
                 "cosafe (default: good prefixes of the infinite-word reading) or ltlf (finite traces: G works)")
      ->check(CLI::IsMember({"cosafe", "ltlf"}));
  const planner::PlanRequest d;   // the defaults, for the help
  app.add_option("--planner", opt->rq.motion.planner,
                 fmt::format("OMPL planner (default {}; the thesis used KPIECE1)", d.motion.planner));
  app.add_option("--time-limit", opt->rq.options.time_limit_s,
                 fmt::format("give up after SECONDS (default {:g}; status timeout, exit 1)", d.options.time_limit_s));
  app.add_option("--query-time", opt->rq.options.query_time_s,
                 fmt::format("motion planning budget per segment query, SECONDS (default {:g})", d.options.query_time_s));
  app.add_option("--weight-increase", opt->rq.options.weight_increase,
                 fmt::format("weight added per second of motion planning on a failed segment (default {:g})",
                             d.options.weight_increase));
  app.add_option("--seed", opt->rq.motion.seed, fmt::format("seed of the motion planner (default {})", d.motion.seed));
  app.add_option("--resolution", opt->rq.motion.resolution,
                 fmt::format("motion-check step as a fraction of the joint space's extent (default {}, the "
                             "library's; finer than OMPL's usual 0.01 so that `ltlmp validate`'s 0.01 rad edge "
                             "check agrees)",
                             d.motion.resolution));
  app.add_option("--padding", opt->padding,
                 "safety padding in metres: motions keep at least this far from obstacles and resting objects "
                 "(default: the scenario's geometry.padding, else 0.01; docs/geometry.md)");
  app.add_option("--collision", opt->collision,
                 "convex (default: each mesh checked as its convex hull, conservative and fast), exact (the "
                 "triangle meshes) or spheres (the robot as conservative sphere sets, the fastest; docs/spheres.md); "
                 "default: the scenario's geometry.collision. validate always checks exact meshes")
      ->check(CLI::IsMember({"convex", "exact", "spheres"}));
  app.add_option("--package-path", opt->package_paths,
                 "folder holding ROS packages, for package:// URIs in robot descriptions and meshes (repeatable; "
                 "searched after geometry.packages, before ROS_PACKAGE_PATH)");
  app.add_option("--motion-reuse", opt->motion_reuse,
                 "fresh (default: a new planner per segment query) or roadmap (a LazyPRM roadmap per held "
                 "object kept across queries and re-validated in each query's world state, searched first; "
                 "--planner for the rest of the query; docs/motion.md)");
  app.add_option("--abstraction", opt->rq.options.abstraction,
                 "manipulation (the default for one arm), naive, or multi (several arms with handoffs: the default "
                 "for a scene with robot.arms; docs/geometry.md \"Arms\")")
      ->check(CLI::IsMember({"manipulation", "naive", "multi"}));
  app.add_option("--search", opt->search,
                 "guide searches: auto (default: greedy's guide, improved for at most a twentieth of the time limit "
                 "per search), dijkstra (the thesis'), astar, wastar, greedy, anytime, bgl-dijkstra or bgl-astar")
      ->check(CLI::IsMember(strategy_choices()));
  app.add_option("--weight", opt->rq.options.weight,
                 fmt::format("weight w >= 1 of weighted A* (default {:g})", d.options.weight));
  app.add_option("--max-memory", opt->max_memory,
                 "memory budget of each guide search, e.g. 2G (default: half of the physical memory; status "
                 "stopped, exit 1)");
  app.add_option("--max-nodes", opt->max_nodes, "budget of stored product nodes of each guide search (default: none)");
  app.add_option("--automaton", opt->automaton,
                 "explicit (the whole minimal DFA), lazy (DFA states built as the search reaches them) or auto "
                 "(default: explicit when small)")
      ->check(CLI::IsMember({"explicit", "lazy", "auto"}));
  app.add_option("--symmetry", opt->symmetry, "on (default) or off: guide searches on the task's symmetry quotient")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--arms-at-once", opt->arms_at_once,
                 "on (default): with several arms, two consecutive GRASPs/PLACEs of different arms on other objects "
                 "at other locations move both arms at once (one path in their joint space, docs/planner.md "
                 "\"Several arms\"); off: one motion at a time")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--relevance", opt->relevance,
                 "on (default): guide searches leave out the objects the task cannot need moved (they stay "
                 "where they stand, obstacles to every motion) and take back those a motion finds in the way; "
                 "off: search with every object (docs/planner.md)")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--json", opt->json, "write the plan JSON (docs/plan-format.md) to FILE");
  app.add_option("--html", opt->html, "write the plan as a self-contained HTML replay to FILE (docs/viewer.md)");
  app.add_flag("-q,--quiet", opt->quiet, "print nothing on stdout");
  return [opt]() -> int { return run(*opt); };   // a copy: run() fills in the request
}

const Registration reg{"plan", "plan a task and its motions with the synergistic planner (thesis Ch. 4)", setup};

}  // namespace
}  // namespace ltlmp::cli::cmd_plan
