#include <ltlmp/sweep/runner.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <ctime>
#include <fmt/core.h>
#include <fstream>
#include <optional>
#include <system_error>
#include <sys/utsname.h>
#include <thread>
#include <unistd.h>

#include <ltlmp/motion/errors.hpp>
#include <ltlmp/motion/ompl_backend.hpp>
#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/output_file.hpp>
#include <ltlmp/planner/request.hpp>
#include <ltlmp/planner/task_plan.hpp>
#include <ltlmp/planner/validate.hpp>
#include <ltlmp/scene/load.hpp>
#include <ltlmp/sweep/isolate.hpp>
#include <ltlmp/sweep/provenance.hpp>

namespace ltlmp::sweep {
namespace {

product::Strategy strategy(const std::string& name) {
  if (auto s = product::parse_strategy(name)) return *s;
  throw SweepError(fmt::format("unknown search '{}'", name));  // load_sweep_file checked it: not reached
}

struct Lengths {
  double joint = 0, tool = 0;
};

// Joint-space length (sum of Euclidean joint steps over every motion, the
// short way round for continuous joints) and
// the tool point's travel along the motions (edges cut at 0.01 rad).
Lengths lengths(const motion::World& w, const planner::PlanFile& p) {
  Lengths out;
  for (const auto& m : p.motions) {
    // Several arms: the motion's arm's tool.
    const auto arm = m.arm.empty() ? std::nullopt : w.arm_index_of(m.arm);
    const motion::RobotModel& robot = arm ? w.arms[*arm]->robot : w.robot;
    for (std::size_t i = 1; i < m.path.size(); ++i) {
      const auto& a = m.path[i - 1];
      const auto& b = m.path[i];
      // The short way round for a continuous joint, as the arm moves.
      out.joint += robot.distance(a, b);
      const double mx = robot.max_difference(a, b);
      const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(mx / 0.01)));
      std::vector<double> q(a.size());
      Eigen::Vector3d prev = robot.tool_pose(a).translation();
      for (std::size_t k = 1; k <= n; ++k) {
        const double s = static_cast<double>(k) / static_cast<double>(n);
        robot.interpolate(a, b, s, q);
        const Eigen::Vector3d x = robot.tool_pose(q).translation();
        out.tool += (x - prev).norm();
        prev = x;
      }
    }
  }
  return out;
}

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  return "unknown";
}

}  // namespace

nlohmann::json machine_info() {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) std::snprintf(host, sizeof host, "unknown");
  utsname u{};
  const std::string kernel = ::uname(&u) == 0 ? fmt::format("{} {} {}", u.sysname, u.release, u.machine) : "unknown";
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  nlohmann::json m{{"host", host},
                   {"cpu", cpu_model()},
                   {"cores", std::thread::hardware_concurrency()},
                   {"memory_mib", pages > 0 && page > 0 ? (static_cast<long long>(pages) * page) >> 20 : 0},
                   {"kernel", kernel}};
  if (const char* job = std::getenv("SLURM_JOB_ID")) m["slurm_job"] = job;
  if (const char* task = std::getenv("SLURM_ARRAY_TASK_ID")) m["slurm_array_task"] = task;
  // The array's own id (SLURM_JOB_ID is each task's): what sacct and scancel name.
  if (const char* array = std::getenv("SLURM_ARRAY_JOB_ID")) m["slurm_array_job"] = array;
  return m;
}

struct Runner::Loaded {
  scene::Scenario scenario;
  std::optional<planner::PlanWorld> world;  // loaded at the first motion run (a request's default load options)
  std::map<std::string, planner::TaskDfa> dfas;  // by task name
};

Runner::Runner() = default;
Runner::~Runner() = default;

Runner::Loaded& Runner::load(const Run& run) {
  auto& slot = loaded_[run.scenario.string()];
  if (!slot) {
    auto l = scene::load_scenario_file(run.scenario);
    if (!l) throw SweepError(l.error);
    slot = std::make_unique<Loaded>(Loaded{std::move(*l.scenario), std::nullopt, {}});
  }
  if (run.motions() && !slot->world) {
    try {
      slot->world = planner::load_plan_world(slot->scenario, run.scenario, planner::PlanRequest{}.load);
    } catch (const motion::GeometryError& e) {
      throw SweepError(e.what());
    } catch (const planner::RequestError& e) {
      throw SweepError(e.what());
    }
  }
  return *slot;
}

const planner::TaskDfa& Runner::dfa(Loaded& l, const Run& run) {
  auto it = l.dfas.find(run.task);
  if (it == l.dfas.end()) {
    try {
      it = l.dfas
               .emplace(run.task, planner::task_dfa(l.scenario, run.scenario.string(), run.task, "",
                                                    automaton::Semantics::CoSafe))
               .first;
    } catch (const std::invalid_argument& e) {
      throw SweepError(e.what());
    }
  }
  return it->second;
}

void Runner::prepare(const Run& run) { dfa(load(run), run); }

// The run's parameters and where its inputs came from: every record has
// them, whatever ended the run.
nlohmann::json Runner::parameters(const Sweep& sweep, const Run& run) {
  Loaded& l = load(run);
  return {{"sweep", sweep.name},
          {"run", run.index},
          {"id", run.id},
          {"scene", run.scene},
          {"scenario", run.scenario.filename().string()},
          {"task", run.task},
          {"formula", dfa(l, run).formula},
          {"abstraction", run.abstraction},
          {"search", run.search},
          {"planner", run.planner},
          {"reuse", run.reuse},
          {"query_time", run.budget.query_time_s},
          {"time_limit", run.budget.time_limit_s},
          {"seed", run.seed}};
}

nlohmann::json Runner::run(const Sweep& sweep, const Run& run, const std::atomic<bool>* cancel) {
  Loaded& l = load(run);
  const scene::Scenario& s = l.scenario;
  const planner::TaskDfa& task = dfa(l, run);
  const std::string started = now_utc();
  reset_peak_rss();

  planner::PlanFile plan;
  std::size_t queries = 0;
  const auto t0 = std::chrono::steady_clock::now();
  if (run.motions()) {
    // `ltlmp plan`'s request (planner::PlanRequest's defaults) with the
    // run's parameters.
    planner::PlanRequest rq;
    rq.motion.planner = run.planner;
    rq.motion.reuse = motion::parse_motion_reuse(run.reuse);
    rq.motion.seed = run.seed;
    rq.options.abstraction = run.abstraction;
    rq.options.search = strategy(run.search);
    rq.options.query_time_s = run.budget.query_time_s;
    rq.options.time_limit_s = run.budget.time_limit_s;
    rq.options.cancel = cancel;
    planner::SynergisticResult r;
    try {
      r = planner::plan_request(s, task, *l.world, rq);
    } catch (const planner::RequestError& e) {
      throw SweepError(fmt::format("run '{}': {}", run.id, e.what()));
    }
    plan = std::move(r.plan);
    queries = r.queries;
  } else {
    planner::TaskPlanOptions to;
    to.abstraction = run.abstraction;
    to.guide.strategy = strategy(run.search);
    to.guide.stop.time_limit_s = run.budget.time_limit_s;
    to.guide.stop.cancel = cancel;
    plan = planner::task_plan(s, task.dfa, task.formula, to).plan;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const bool solved = plan.status == "solved";
  const motion::World* world = run.motions() ? l.world->world.get() : nullptr;
  const auto report = planner::validate(s, plan, world);
  const Lengths len = solved && world ? lengths(*world, plan) : Lengths{};
  nlohmann::json j = parameters(sweep, run);
  j.update({{"status", plan.status},
            {"valid", solved && report.valid()},
            {"t_task", plan.stats.task_time_s},
            {"t_motion", plan.stats.motion_time_s},
            {"wall", wall},
            {"iterations", plan.stats.iterations},
            {"queries", queries},
            {"cost", plan.cost ? nlohmann::json(*plan.cost) : nlohmann::json(nullptr)},
            {"steps", plan.steps.size()},
            {"product_nodes", plan.stats.product_nodes},
            {"expanded", plan.stats.expanded},
            {"joint_length", run.motions() && solved ? nlohmann::json(len.joint) : nlohmann::json(nullptr)},
            {"tool_distance", run.motions() && solved ? nlohmann::json(len.tool) : nlohmann::json(nullptr)},
            {"peak_rss_mib", std::round(peak_rss_mib() * 10) / 10},
            {"started", started},
            {"provenance", provenance(run, world)}});
  if (solved && !report.valid()) j["problems"] = report.lines();
  if (!plans_.empty()) {
    const std::string name = plan_file_name(run);
    try {
      planner::write_file_whole(plans_ / name, planner::to_json(plan));
    } catch (const std::runtime_error& e) {
      throw SweepError(fmt::format("run '{}': {}", run.id, e.what()));
    }
    j["plan_file"] = name;
  }
  return j;
}

std::string Runner::plan_file_name(const Run& run) {
  std::string id = run.id;
  for (char& c : id)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
  return fmt::format("{}_{}.json", run.index, id);
}

nlohmann::json Runner::run_isolated(const Sweep& sweep, const Run& run, const IsolationLimits& limits,
                                    const std::atomic<bool>* cancel) {
  // Everything the runs share is loaded here, before the fork: each child
  // inherits it instead of loading it again.
  prepare(run);
  const std::string started = now_utc();
  ChildResult c;
  try {
    c = run_in_child(
        [&] {
          try {
            return this->run(sweep, run, cancel);
          } catch (const SweepError& e) {
            throw Rejected(e.what());
          } catch (const std::length_error& e) {  // a product state wider than any node type
            throw Rejected(fmt::format("run '{}': {}", run.id, e.what()));
          }
        },
        limits, cancel);
  } catch (const std::system_error& e) {
    throw SweepError(fmt::format("run '{}': cannot start its process: {}", run.id, e.what()));
  }
  if (c.rejected) throw SweepError(c.error);
  nlohmann::json j;
  if (c.record) {
    j = std::move(*c.record);
  } else {
    // What ended the run, in place of its outcome: no plan, not valid.
    Loaded& l = load(run);
    j = parameters(sweep, run);
    j.update({{"status", c.status},
              {"valid", false},
              {"wall", c.wall_s},
              {"peak_rss_mib", std::round(c.peak_rss_mib * 10) / 10},
              {"started", started},
              {"provenance", provenance(run, run.motions() && l.world ? l.world->world.get() : nullptr)}});
    if (c.signal != 0) j["signal"] = signal_name(c.signal);
    if (c.signal == 0 && c.exit_code != 0) j["exit_code"] = c.exit_code;
    if (!c.error.empty()) j["error"] = c.error;
    if (c.status == "out_of_memory" && c.error.empty())
      j["error"] = limits.memory_mib > 0
                       ? fmt::format("an allocation failed: past its memory limit ({} MiB of address space)",
                                     limits.memory_mib)
                       : std::string("an allocation failed");
    if (c.signal == SIGXCPU) j["error"] = fmt::format("its CPU time limit ({:g} s)", limits.cpu_s);
  }
  j["cpu"] = std::round(c.cpu_s * 1000) / 1000;
  nlohmann::json lim = nlohmann::json::object();
  if (limits.memory_mib > 0) lim["memory_mib"] = limits.memory_mib;
  if (limits.cpu_s > 0) lim["cpu_s"] = limits.cpu_s;
  j["isolated"] = lim;
  return j;
}

}  // namespace ltlmp::sweep
