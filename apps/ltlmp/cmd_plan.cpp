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
#include <ltlmp/planner/synergistic.hpp>
#include <ltlmp/scene/load.hpp>

#include "command.hpp"
#include "html_output.hpp"
#include "interrupt.hpp"
#include "output.hpp"
#include "task_input.hpp"

namespace ltlmp::cli {
namespace {

struct Options {
  std::string scenario, task, formula, json, html;
  std::string planner = "RRTConnect";
  std::string abstraction;  // empty: multi for a scene with robot.arms, else manipulation
  std::string search = "auto";
  double weight = 2.0;
  double time_limit = 60.0;
  double query_time = 1.0;
  double weight_increase = 10.0;
  std::uint32_t seed = 42;
  double resolution = motion::OmplOptions{}.resolution;
  std::optional<double> padding;
  std::string motion_reuse = "fresh";
  std::string collision;  // empty: the scenario's geometry.collision
  std::vector<std::string> package_paths;
  std::string max_memory;
  std::uint64_t max_nodes = 0;
  std::string symmetry = "on";
  std::string relevance = "on";
  std::string arms_at_once = "on";
  std::string automaton = "auto";
  std::string semantics = "cosafe";
  bool quiet = false;
};

int run(const Options& opt) {
  if (!(opt.time_limit > 0)) throw BadInput(fmt::format("--time-limit {}: must be positive", opt.time_limit));
  if (!(opt.query_time > 0)) throw BadInput(fmt::format("--query-time {}: must be positive", opt.query_time));
  if (opt.padding && !(*opt.padding >= 0.0 && *opt.padding < 1.0))
    throw BadInput(fmt::format("--padding {}: must be a distance in metres, >= 0 and below 1", *opt.padding));
  if (!(opt.weight >= 1.0)) throw BadInput(fmt::format("--weight {}: must be at least 1", opt.weight));
  if (!(opt.weight_increase >= 0)) throw BadInput(fmt::format("--weight-increase {}: must be >= 0", opt.weight_increase));
  check_outputs({{"--json", opt.json}, {"--html", opt.html}});
  motion::MotionReuse reuse{};
  try {
    reuse = motion::parse_motion_reuse(opt.motion_reuse);
  } catch (const std::invalid_argument& e) {
    throw BadInput(fmt::format("--motion-reuse {}: {}", opt.motion_reuse, e.what()));
  }
  auto loaded = scene::load_scenario_file(opt.scenario);
  if (!loaded) throw BadInput(loaded.error);
  const scene::Scenario& s = *loaded.scenario;
  const auto sem = opt.semantics == "ltlf" ? automaton::Semantics::Ltlf : automaton::Semantics::CoSafe;
  const TaskInput task =
      read_task(s, opt.scenario, opt.task, opt.formula, sem, *automaton::parse_tier(opt.automaton));
  const std::string& formula = task.formula;
  const std::string abstraction = !opt.abstraction.empty() ? opt.abstraction : s.declares_arms() ? "multi" : "manipulation";
  if (abstraction != "multi")
    if (const std::string why = s.one_arm_error(); !why.empty())
      throw BadInput(fmt::format("--abstraction {}: {}", abstraction, why));
  if (abstraction == "multi" && !s.declares_arms())
    throw BadInput(fmt::format("--abstraction multi: {} names no arms (robot.arms); its robot has one arm", opt.scenario));
  if (!s.has_geometry())
    throw BadInput(fmt::format("{}: the scenario has no `geometry:` key, so there is nothing to plan motions in "
                               "(docs/geometry.md; `ltlmp task-plan` needs none)",
                               opt.scenario));

  const auto t0 = std::chrono::steady_clock::now();
  std::shared_ptr<const motion::World> world;
  std::unique_ptr<motion::OmplBackend> backend;
  try {
    motion::LoadOptions lo;
    lo.padding = opt.padding;
    if (!opt.collision.empty()) lo.collision = opt.collision == "exact" ? motion::MeshCheck::exact : motion::MeshCheck::convex;
    for (const auto& d : opt.package_paths) lo.package_paths.emplace_back(d);
    world = motion::load_world(opt.scenario, lo);
    motion::OmplOptions oo;
    oo.planner = opt.planner;
    oo.seed = opt.seed;
    oo.resolution = opt.resolution;
    oo.reuse = reuse;
    backend = std::make_unique<motion::OmplBackend>(world, oo);
  } catch (const motion::GeometryError& e) {
    throw BadInput(e.what());
  } catch (const std::invalid_argument& e) {
    throw BadInput(fmt::format("--planner {}: {}", opt.planner, e.what()));
  }
  const double load_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  print_warnings("plan", world->warnings);
  // Not an error (docs/geometry.md): the planner works around these pairs,
  // but a task that needs one becomes infeasible, so say which they are.
  for (const auto& [l, o] : planner::unreachable_pairs(planner::WorldGeometry(world), world->locations.size(),
                                                      world->objects.size()))
    fmt::print(stderr, "plan: no collision-free grasp of '{}' at '{}': GRASP/PLACE of it there are left out of the product\n",
               world->objects[o].name, world->locations[l].name);

  planner::SynergisticOptions so;
  so.abstraction = abstraction;
  so.semantics = sem;
  so.search = parse_strategy(opt.search);
  so.weight = opt.weight;
  so.time_limit_s = opt.time_limit;
  so.query_time_s = opt.query_time;
  so.weight_increase = opt.weight_increase;
  so.max_memory_bytes = opt.max_memory.empty() ? default_memory_budget() : parse_memory(opt.max_memory);
  if (opt.max_nodes > 0) so.max_stored = opt.max_nodes;
  so.symmetry = opt.symmetry == "on";
  so.relevance = opt.relevance == "on";
  so.arms_at_once = opt.arms_at_once == "on";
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
  planner::WorldGeometry geometry(world);
  planner::SynergisticResult r;
  try {
    r = planner::plan(s, task.dfa, formula, geometry, *backend, so);
  } catch (const std::length_error& e) {
    throw BadInput(e.what());
  }
  r.plan.padding = world->padding;  // validate and view load the pre-images with it
  r.plan.collision = motion::to_string(world->collision);
  const auto& pf = r.plan;

  if (!opt.quiet) {
    fmt::print("plan {}: {} ({} abstraction, {} search, {} motion planner, seed {})\n", s.name(), pf.status,
               abstraction, opt.search,
               reuse == motion::MotionReuse::roadmap ? "roadmap+" + opt.planner : opt.planner, opt.seed);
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
               pf.stats.task_time_s, pf.stats.motion_time_s, r.time_s, load_s);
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
      fmt::print("no plan within the time limit ({} s)\n", opt.time_limit);
    else if (pf.status == "stopped")
      fmt::print("no plan: a guide search reached its budget (--max-memory {}{})\n", format_bytes(so.max_memory_bytes),
                 opt.max_nodes > 0 ? fmt::format(", --max-nodes {}", opt.max_nodes) : std::string());
  }
  if (!opt.json.empty()) write_output(opt.json, planner::to_json(pf));
  if (!opt.html.empty()) write_html(opt.html, s, pf, world.get());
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
  app.add_option("--planner", opt->planner, "OMPL planner (default RRTConnect; the thesis used KPIECE1)");
  app.add_option("--time-limit", opt->time_limit, "give up after SECONDS (default 60; status timeout, exit 1)");
  app.add_option("--query-time", opt->query_time, "motion planning budget per segment query, SECONDS (default 1)");
  app.add_option("--weight-increase", opt->weight_increase,
                 "weight added per second of motion planning on a failed segment (default 10)");
  app.add_option("--seed", opt->seed, "seed of the motion planner (default 42)");
  app.add_option("--resolution", opt->resolution,
                 fmt::format("motion-check step as a fraction of the joint space's extent (default {}, the "
                             "library's; finer than OMPL's usual 0.01 so that `ltlmp validate`'s 0.01 rad edge "
                             "check agrees)",
                             motion::OmplOptions{}.resolution));
  app.add_option("--padding", opt->padding,
                 "safety padding in metres: motions keep at least this far from obstacles and resting objects "
                 "(default: the scenario's geometry.padding, else 0.01; docs/geometry.md)");
  app.add_option("--collision", opt->collision,
                 "convex (default: each mesh checked as its convex hull, conservative and fast) or exact (the "
                 "triangle meshes); default: the scenario's geometry.collision. validate always checks exact meshes")
      ->check(CLI::IsMember({"convex", "exact"}));
  app.add_option("--package-path", opt->package_paths,
                 "folder holding ROS packages, for package:// URIs in robot descriptions and meshes (repeatable; "
                 "searched after geometry.packages, before ROS_PACKAGE_PATH)");
  app.add_option("--motion-reuse", opt->motion_reuse,
                 "fresh (default: a new planner per segment query) or roadmap (a LazyPRM roadmap per held "
                 "object kept across queries and re-validated in each query's world state, searched first; "
                 "--planner for the rest of the query; docs/motion.md)");
  app.add_option("--abstraction", opt->abstraction,
                 "manipulation (the default for one arm), naive, or multi (several arms with handoffs: the default "
                 "for a scene with robot.arms; docs/geometry.md \"Arms\")")
      ->check(CLI::IsMember({"manipulation", "naive", "multi"}));
  app.add_option("--search", opt->search,
                 "guide searches: auto (default: greedy's guide, improved for at most a twentieth of the time limit "
                 "per search), dijkstra (the thesis'), astar, wastar, greedy, anytime, bgl-dijkstra or bgl-astar")
      ->check(CLI::IsMember(strategy_choices()));
  app.add_option("--weight", opt->weight, "weight w >= 1 of weighted A* (default 2)");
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
  return [opt]() -> int { return run(*opt); };
}

const Registration reg{"plan", "plan a task and its motions with the synergistic planner (thesis Ch. 4)", setup};

}  // namespace
}  // namespace ltlmp::cli
