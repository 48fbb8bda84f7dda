// ltlmp.task_plan, ltlmp.plan, ltlmp.validate, ltlmp.view and the Plan they
// return (docs/python.md; contracts §5 for the plan file).
#include <pybind11/functional.h>
#include <pybind11/numpy.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/core.h>
#include <fstream>
#include <limits>

#include <ltlmp/ltl/parse.hpp>
#include <ltlmp/motion/errors.hpp>
#include <ltlmp/motion/ompl_backend.hpp>
#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/guide_dot.hpp>
#include <ltlmp/product/dispatch.hpp>
#include <ltlmp/planner/output_file.hpp>
#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/planner/request.hpp>
#include <ltlmp/planner/synergistic.hpp>
#include <ltlmp/planner/task_plan.hpp>
#include <ltlmp/planner/validate.hpp>
#if LTLMP_HAVE_VIEWER
#include <ltlmp/viewer/page.hpp>
#endif

#include "backend.hpp"
#include "common.hpp"

namespace ltlmp::python {
namespace {

// A motion's path, contiguous (waypoints x joints), shared by every numpy
// array handed out for it: plan.motions[i].path is a read-only view, no copy.
struct PathBuffer {
  std::vector<double> data;
  std::size_t rows = 0, cols = 0;
};

struct PyMotion {
  std::size_t first_step = 0, last_step = 0;
  std::optional<std::string> holding;
  std::shared_ptr<const PathBuffer> path;
  std::string arm;  // several arms: the arm that moves
  bool with_previous = false;
};

struct PyPlan {
  planner::PlanFile file;
  std::vector<PyMotion> motions;
  std::vector<std::string> guide;
  bool optimal = false;
  // plan(): motion-planner figures not in the plan file.
  std::optional<planner::SynergisticResult> run;
  std::optional<ScenarioHandle> scenario;         // for _repr_html_
  std::shared_ptr<const motion::World> world;     // the world it was planned in
};

// abstraction=: None is the scene's default (multi when it declares
// robot.arms); a one-arm abstraction must be able to represent the scene.
std::string abstraction_of(const ScenarioHandle& h, const std::optional<std::string>& arg) {
  const std::string a = arg.value_or(std::string(product::default_abstraction(*h.scenario)));
  if (a != "manipulation" && a != "naive" && a != "multi")
    throw py::value_error(fmt::format("abstraction='{}': expected 'manipulation', 'naive' or 'multi'", a));
  if (a != "multi")
    if (const std::string why = h.scenario->one_arm_error(); !why.empty())
      throw py::value_error(fmt::format("abstraction='{}': {}", a, why));
  return a;
}

std::shared_ptr<PyPlan> make_plan(planner::PlanFile file) {
  auto p = std::make_shared<PyPlan>();
  for (const auto& m : file.motions) {
    auto buf = std::make_shared<PathBuffer>();
    buf->rows = m.path.size();
    buf->cols = m.path.empty() ? file.joints.size() : m.path.front().size();
    buf->data.reserve(buf->rows * buf->cols);
    for (const auto& q : m.path) buf->data.insert(buf->data.end(), q.begin(), q.end());
    p->motions.push_back({m.first_step, m.last_step, m.holding, std::move(buf), m.arm, m.with_previous});
  }
  p->optimal = file.stats.optimal.value_or(false);
  p->file = std::move(file);
  return p;
}

py::array path_array(const std::shared_ptr<const PathBuffer>& buf) {
  // The capsule keeps the buffer alive as long as any array views it.
  auto* keep = new std::shared_ptr<const PathBuffer>(buf);
  py::capsule owner(keep, [](void* p) { delete static_cast<std::shared_ptr<const PathBuffer>*>(p); });
  py::array_t<double> a({static_cast<py::ssize_t>(buf->rows), static_cast<py::ssize_t>(buf->cols)},
                        buf->data.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// Writes whole or not at all (planner/output_file.hpp); OSError otherwise.
void write_whole(const std::string& path, const std::string& text) {
  try {
    py::gil_scoped_release release;
    planner::write_file_whole(path, text);
  } catch (const std::runtime_error& e) {
    PyErr_SetString(PyExc_OSError, e.what());
    throw py::error_already_set();
  }
}

py::dict stats_dict(const PyPlan& p) {
  py::dict st = py::module_::import("json").attr("loads")(planner::to_json(p.file))["stats"];
  if (p.run) {
    st["queries"] = p.run->queries;
    st["segments_solved"] = p.run->segments_solved;
    st["segments_failed"] = p.run->segments_failed;
    st["segments_dead"] = p.run->segments_dead;
    st["relevance_probes"] = p.run->relevance_probes;
    st["segments_recalled"] = p.run->segments_recalled;
    st["time_s"] = p.run->time_s;
  }
  return st;
}

// The task of a call: task= (a name in the scenario's tasks) or formula=.
planner::TaskDfa task_of(const ScenarioHandle& h, const std::optional<std::string>& task,
                         const std::optional<std::string>& formula, automaton::Semantics sem, automaton::Tier tier) {
  if (task.has_value() == formula.has_value())
    throw py::type_error(task ? "give task= or formula=, not both" : "give task=NAME or formula=TEXT");
  std::string text;
  if (task) {
    auto t = h.scenario->task(*task);
    if (!t) {
      std::string names;
      for (const auto& [n, f] : h.scenario->tasks()) names += (names.empty() ? "" : ", ") + n;
      raise(exceptions().scenario_error, fmt::format("task='{}': no such task in {} (tasks: {})", *task, h.source(),
                                                     names.empty() ? "none" : names));
    }
    text = *t;
  } else {
    text = *formula;
  }
  try {
    return planner::task_dfa(*h.scenario, h.source(), "", text, sem, tier);
  } catch (const std::invalid_argument& e) {
    // Only now: where a syntax error is (the caret report).
    const auto parsed = ltl::parse(text);
    py::dict attrs;
    attrs["formula"] = text;
    attrs["position"] = parsed || parsed.diagnostics.empty() ? py::object(py::none())
                                                             : py::object(py::int_(parsed.diagnostics[0].column));
    attrs["report"] = parsed ? std::string() : parsed.error_report();
    raise(exceptions().formula_error, e.what(), attrs);
  }
}

// One guide search's options from the keyword arguments (the CLI's names).
product::GuideOptions guide_options(const std::string& search, double weight, const std::optional<double>& time_limit,
                                    const py::object& max_memory, const py::object& max_nodes,
                                    const py::object& symmetry) {
  product::GuideOptions go;
  go.strategy = strategy_arg(search);
  if (!(weight >= 1.0)) throw py::value_error(fmt::format("weight={}: must be at least 1", weight));
  go.weight = weight;
  if (time_limit) {
    if (!(*time_limit > 0)) throw py::value_error(fmt::format("time_limit={}: must be positive", *time_limit));
    go.stop.time_limit_s = *time_limit;
  }
  go.stop.max_memory_bytes = memory_arg(max_memory);
  if (!max_nodes.is_none()) go.stop.max_stored = count_arg(max_nodes, "max_nodes", 0);
  go.symmetry = symmetry_arg(symmetry);
  return go;
}

// The node a Python heuristic receives (names, made when asked for).
struct PyNode {
  std::shared_ptr<const scene::Scenario> scenario;
  std::vector<std::uint32_t> objects;
  std::uint32_t ee = 0;
  std::optional<std::uint32_t> holding;
  automaton::State dfa_state = 0;
  std::string where(std::uint32_t n) const { return n == abstraction::kGripper ? "gripper" : scenario->node_name(n); }
};

// A Python callable as a NodeHeuristic: takes the GIL per call; an exception
// it raises (or a bad value) is kept, and the search is stopped.
struct HeuristicCall {
  py::object fn;
  std::shared_ptr<const scene::Scenario> scenario;
  std::atomic<bool>* cancel = nullptr;
  std::shared_ptr<std::optional<py::error_already_set>> error = std::make_shared<std::optional<py::error_already_set>>();
  std::shared_ptr<std::string> bad = std::make_shared<std::string>();

  double operator()(const product::NodeView& v) const {
    py::gil_scoped_acquire gil;
    if (*error || !bad->empty()) return 0.0;
    try {
      auto node = std::make_shared<PyNode>();
      node->scenario = scenario;
      node->objects.assign(v.objects.begin(), v.objects.end());
      node->ee = v.ee;
      node->holding = v.holding;
      node->dfa_state = v.dfa_state;
      const double h = fn(node).cast<double>();
      if (std::isnan(h) || h < 0) {
        *bad = fmt::format("heuristic returned {} : expected a number >= 0 (or math.inf for a dead end)", h);
        cancel->store(true);
        return 0.0;
      }
      return h;
    } catch (py::error_already_set& e) {
      error->emplace(std::move(e));
    } catch (const py::cast_error&) {
      *bad = "heuristic returned something that is not a number";
    }
    cancel->store(true);
    return 0.0;
  }
  void rethrow() const {
    if (*error) throw **error;
    if (!bad->empty()) throw py::value_error(*bad);
  }
};


std::vector<std::filesystem::path> package_paths(const std::vector<std::string>& dirs) {
  return {dirs.begin(), dirs.end()};
}

std::shared_ptr<PyPlan> task_plan(const ScenarioHandle& h, const std::optional<std::string>& task,
                                  const std::optional<std::string>& formula, const std::string& search,
                                  const std::optional<std::string>& abstraction_arg, double weight,
                                  const std::string& semantics, const std::string& automaton,
                                  const std::optional<double>& time_limit,
                                  const py::object& max_memory, const py::object& max_nodes,
                                  const py::object& symmetry, bool product_size, const py::object& heuristic,
                                  bool admissible, const py::object& relevance, const std::string& cost) {
  if (cost != "sum" && cost != "makespan")
    throw py::value_error(fmt::format("cost='{}': expected 'sum' or 'makespan'", cost));
  const std::string abstraction = abstraction_of(h, abstraction_arg);
  const auto sem = semantics_arg(semantics);
  const auto t = task_of(h, task, formula, sem, tier_arg(automaton));
  planner::TaskPlanOptions o;
  o.abstraction = abstraction;
  o.semantics = sem;
  o.product_size = product_size;
  o.relevance = symmetry_arg(relevance, "relevance");
  o.guide = guide_options(search, weight, time_limit, max_memory, max_nodes, symmetry);
  o.guide.cost = cost == "makespan" ? product::Cost::Makespan : product::Cost::Sum;
  std::atomic<bool> cancel{false};
  o.guide.stop.cancel = &cancel;
  std::optional<HeuristicCall> hc;
  if (!heuristic.is_none()) {
    if (!PyCallable_Check(heuristic.ptr())) throw py::type_error("heuristic: expected a callable node -> float");
    hc.emplace(HeuristicCall{heuristic, h.scenario, &cancel});
    o.guide.heuristic = *hc;
    o.guide.heuristic_admissible = admissible;
    if (o.guide.strategy != product::Strategy::AStar && o.guide.strategy != product::Strategy::Greedy)
      throw py::value_error(fmt::format("heuristic= is used by search='astar' and 'greedy', not '{}'", search));
  }
  auto to_plan = [&](planner::TaskPlanResult& r) {
    auto p = make_plan(std::move(r.plan));
    p->optimal = r.optimal;
    p->guide = std::move(r.guide);
    p->scenario = h;
    return p;
  };
  auto result = run_released<planner::TaskPlanResult>(
      [&] { return planner::task_plan(*h.scenario, t.dfa, t.formula, o); }, cancel,
      [&](planner::TaskPlanResult& r) { return py::cast(to_plan(r)); });
  if (hc) hc->rethrow();
  return to_plan(result);
}

struct PlanRun {
  planner::SynergisticResult result;
  std::shared_ptr<const motion::World> world;
};

std::shared_ptr<PyPlan> plan(const ScenarioHandle& h, const std::optional<std::string>& task,
                             const std::optional<std::string>& formula, const std::string& planner_name,
                             const py::object& backend, std::uint32_t seed, double time_limit, double query_time,
                             double weight_increase, double resolution, const std::optional<double>& padding,
                             const std::string& motion_reuse, const std::optional<std::string>& collision,
                             const std::vector<std::string>& package_path,
                             const std::optional<std::string>& abstraction_arg, const std::string& search,
                             double weight, const py::object& max_memory,
                             const py::object& max_nodes, const py::object& symmetry,
                             const std::string& automaton, const std::string& semantics, const py::object& heuristic,
                             bool admissible, const py::object& relevance, bool arms_at_once) {
  if (!(time_limit > 0)) throw py::value_error(fmt::format("time_limit={}: must be positive", time_limit));
  if (!(query_time > 0)) throw py::value_error(fmt::format("query_time={}: must be positive", query_time));
  if (padding && !(*padding >= 0.0 && *padding < 1.0))
    throw py::value_error(fmt::format("padding={}: must be a distance in metres, >= 0 and below 1", *padding));
  if (!(weight_increase >= 0)) throw py::value_error(fmt::format("weight_increase={}: must be >= 0", weight_increase));
  if (!(resolution > 0)) throw py::value_error(fmt::format("resolution={}: must be positive", resolution));
  if (collision && !motion::parse_mesh_check(*collision))
    throw py::value_error(fmt::format("collision='{}': expected 'convex', 'exact' or 'spheres'", *collision));
  const std::string abstraction = abstraction_of(h, abstraction_arg);
  motion::MotionReuse reuse{};
  try {
    reuse = motion::parse_motion_reuse(motion_reuse);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(fmt::format("motion_reuse='{}': {}", motion_reuse, e.what()));
  }
  PyMotionBackend* py_backend = nullptr;
  if (!backend.is_none()) {
    if (!py::isinstance<motion::MotionBackend>(backend))
      throw py::type_error("backend: expected an ltlmp.MotionBackend instance");
    py_backend = dynamic_cast<PyMotionBackend*>(backend.cast<motion::MotionBackend*>());
    if (!py_backend) throw py::type_error("backend: expected a Python subclass of ltlmp.MotionBackend");
  }
  const auto sem = semantics_arg(semantics);
  const auto t = task_of(h, task, formula, sem, tier_arg(automaton));
  if (!h.scenario->has_geometry()) load_world_for(h, {});  // raises with the message

  // The front door's request (planner::PlanRequest: `ltlmp plan`'s
  // defaults) with this call's arguments.
  planner::PlanRequest rq;
  planner::SynergisticOptions& so = rq.options;
  so.abstraction = abstraction;
  so.semantics = sem;
  const auto go = guide_options(search, weight, std::nullopt, max_memory, max_nodes, symmetry);
  so.search = go.strategy;
  so.weight = go.weight;
  so.max_memory_bytes = go.stop.max_memory_bytes;
  so.max_stored = go.stop.max_stored;
  so.symmetry = go.symmetry;
  so.relevance = symmetry_arg(relevance, "relevance");
  so.arms_at_once = arms_at_once;
  so.time_limit_s = time_limit;
  so.query_time_s = query_time;
  so.weight_increase = weight_increase;
  std::atomic<bool> cancel{false};
  so.cancel = &cancel;
  std::optional<HeuristicCall> hc;
  if (!heuristic.is_none()) {
    if (!PyCallable_Check(heuristic.ptr())) throw py::type_error("heuristic: expected a callable node -> float");
    if (so.search != product::Strategy::AStar && so.search != product::Strategy::Greedy)
      throw py::value_error(fmt::format("heuristic= is used by search='astar' and 'greedy', not '{}'", search));
    hc.emplace(HeuristicCall{heuristic, h.scenario, &cancel});
    so.heuristic = *hc;
    so.heuristic_admissible = admissible;
  }
  rq.load.padding = padding;
  if (collision) rq.load.collision = motion::parse_mesh_check(*collision);
  rq.load.package_paths = package_paths(package_path);
  rq.motion.planner = planner_name;
  rq.motion.seed = seed;
  rq.motion.resolution = resolution;
  rq.motion.reuse = reuse;

  auto work = [&]() -> PlanRun {
    PlanRun run;
    const auto t0 = std::chrono::steady_clock::now();
    run.world = load_world_for(h, rq.load);
    const planner::PlanWorld pw =
        planner::plan_world(run.world, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (py_backend) {
      if (!run.world->arms.empty())
        throw std::invalid_argument("backend=: a Python motion backend plans for one arm; this robot has " +
                                    std::to_string(run.world->arms.size()) + " (use planner=)");
      py_backend->world = run.world;
    }
    try {
      run.result = planner::plan_request(*h.scenario, t, pw, rq, py_backend);
    } catch (const planner::RequestError& e) {
      throw std::invalid_argument(fmt::format("{}='{}': {}", e.option, e.value, e.why));
    }
    return run;
  };
  auto to_plan = [&](PlanRun& run) {
    auto p = make_plan(run.result.plan);
    p->guide = run.result.guide;
    p->run = std::move(run.result);
    p->scenario = h;
    p->world = run.world;
    return p;
  };
  auto run = run_released<PlanRun>(work, cancel, [&](PlanRun& r) { return py::cast(to_plan(r)); });
  if (py_backend) py_backend->world.reset();
  if (hc) hc->rethrow();
  return to_plan(run);
}

// The world a plan's motions are checked or shown in: the one it was planned
// in, else the scenario's, loaded as the planner did (padding, mesh check).
std::shared_ptr<const motion::World> world_of(const ScenarioHandle& h, const PyPlan& p,
                                              const std::vector<std::string>& package_path) {
  if (p.file.motions.empty() && p.file.joints.empty()) return nullptr;
  if (p.world && p.scenario && p.scenario->scenario == h.scenario) return p.world;
  if (!h.scenario->has_geometry())
    raise(exceptions().geometry_error,
          fmt::format("{}: the plan has motions but the scenario has no geometry: key", h.source()));
  motion::LoadOptions lo;
  lo.padding = p.file.padding.value_or(0.0);
  lo.collision = motion::parse_mesh_check(p.file.collision.value_or("convex")).value_or(motion::MeshCheck::convex);
  lo.package_paths = package_paths(package_path);
  py::gil_scoped_release release;
  return load_world_for(h, lo);
}

py::object validate(const ScenarioHandle& h, const PyPlan& p, double resolution,
                    const std::optional<double>& min_clearance, const std::vector<std::string>& package_path) {
  if (!(resolution > 0)) throw py::value_error(fmt::format("resolution={}: must be positive", resolution));
  planner::ValidateOptions vo;
  vo.resolution = resolution;
  if (min_clearance) {
    if (!(*min_clearance >= 0.0))
      throw py::value_error(fmt::format("min_clearance={}: must be a distance >= 0 (m)", *min_clearance));
    vo.min_clearance = *min_clearance;
    vo.clearance_horizon = std::max(vo.clearance_horizon, *min_clearance);
  }
  const auto world = world_of(h, p, package_path);
  planner::ValidationReport r;
  {
    py::gil_scoped_release release;
    r = planner::validate(*h.scenario, p.file, world.get(), vo);
  }
  return py::cast(std::move(r));
}

std::string view(const ScenarioHandle& h, const PyPlan& p, const std::optional<std::string>& title, bool schematic,
                 double speed, const std::vector<std::string>& package_path) {
#if LTLMP_HAVE_VIEWER
  if (!(speed > 0)) throw py::value_error(fmt::format("speed={}: must be positive", speed));
  const auto world = schematic ? nullptr : world_of(h, p, package_path);
  viewer::PageOptions po;
  if (title) po.title = *title;
  po.schematic = schematic;
  po.joint_speed = speed;
  try {
    py::gil_scoped_release release;
    return viewer::page_html(*h.scenario, p.file, world.get(), po);
  } catch (const viewer::PlanMismatch& e) {
    raise(exceptions().plan_error, e.what());
  }
#else
  (void)h, (void)p, (void)title, (void)schematic, (void)speed, (void)package_path;
  throw py::value_error("this ltlmp was built without the plan viewer (-DLTLMP_BUILD_VIEWER=OFF; docs/viewer.md)");
#endif
}

std::shared_ptr<PyPlan> parse_plan_text(const std::string& text, const std::string& source) {
  auto r = planner::parse_plan(text, source);
  if (!r) raise(exceptions().plan_error, r.error);
  return make_plan(std::move(*r.plan));
}

}  // namespace

std::shared_ptr<const motion::World> load_world_for(const ScenarioHandle& h, const motion::LoadOptions& lo) {
  if (!h.scenario->has_geometry())
    raise(exceptions().geometry_error,
          fmt::format("{}: the scenario has no `geometry:` key, so there is nothing to plan motions in "
                      "(docs/geometry.md; task_plan needs none)",
                      h.source()));
  if (!h.path.empty()) return motion::load_world(h.path, lo);
  return motion::load_world_string(h.yaml, std::filesystem::path(h.base_dir) / "<dict>", lo);
}

void bind_plan(py::module_& m) {
  // Errors of the C++ layers as ltlmp's exceptions, with their messages.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const motion::GeometryError& e) {
      PyErr_SetString(exceptions().geometry_error.ptr(), e.what());
    } catch (const std::length_error& e) {
      PyErr_SetString(exceptions().error.ptr(), e.what());
    }
  });

  py::class_<planner::PlanStep>(m, "Step", "One explicit step of a guide (contracts §5).")
      .def_readonly("action", &planner::PlanStep::action, "MOVE, GRASP, HOLD or PLACE")
      .def_readonly("ee", &planner::PlanStep::ee, "the end effector's node")
      .def_readonly("holding", &planner::PlanStep::holding, "the object in the gripper, or None")
      .def_property_readonly(
          "objects",
          [](const planner::PlanStep& s) {
            py::dict d;
            for (const auto& [o, at] : s.objects) d[py::str(o)] = at;
            return d;
          },
          "{object: location or 'gripper'}")
      .def_readonly("dfa_state", &planner::PlanStep::dfa_state, "the DFA state after this step")
      .def_readonly("arm", &planner::PlanStep::arm,
                    "several arms (the multi abstraction): the arm that acted to reach this step; '' for one arm")
      .def_property_readonly(
          "arms",
          [](const planner::PlanStep& s) {
            py::list l;
            for (const auto& a : s.arms) {
              py::dict d;
              d["name"] = a.name;
              d["action"] = a.action;
              d["ee"] = a.ee;
              d["holding"] = a.holding ? py::object(py::str(*a.holding)) : py::object(py::none());
              l.append(d);
            }
            return l;
          },
          "several arms: every arm's {name, action, ee, holding}; [] for one arm")
      .def("__repr__", [](const planner::PlanStep& s) {
        return fmt::format("<Step {} ee={} holding={} q={}>", s.action, s.ee, s.holding.value_or("None"), s.dfa_state);
      });

  py::class_<PyMotion>(m, "Motion", "One segment's joint path (a run of MOVE or HOLD steps).")
      .def_readonly("first_step", &PyMotion::first_step)
      .def_readonly("last_step", &PyMotion::last_step)
      .def_readonly("holding", &PyMotion::holding, "the object carried, or None")
      .def_readonly("arm", &PyMotion::arm, "several arms: the arm that moves (its joints: Plan.arm_joints); '' for one arm")
      .def_readonly("with_previous", &PyMotion::with_previous,
                    "several arms: runs at once with the motion before it, waypoint for waypoint")
      .def_property_readonly("path", [](const PyMotion& mo) { return path_array(mo.path); },
                             "numpy.ndarray (waypoints x joints), read-only, viewing the plan's own buffer")
      .def("__repr__", [](const PyMotion& mo) {
        return fmt::format("<Motion steps {}..{}, {} waypoints{}>", mo.first_step, mo.last_step, mo.path->rows,
                           mo.holding ? ", holding " + *mo.holding : "");
      });

  py::class_<PyNode, std::shared_ptr<PyNode>>(m, "Node", "A product node as a heuristic sees it.")
      .def_property_readonly(
          "objects",
          [](const PyNode& n) {
            py::dict d;
            const auto objs = n.scenario->objects();
            for (std::size_t i = 0; i < n.objects.size(); ++i) d[py::str(objs[i].name)] = n.where(n.objects[i]);
            return d;
          },
          "{object: node or 'gripper'}")
      .def_property_readonly("ee", [](const PyNode& n) { return n.where(n.ee); })
      .def_property_readonly("holding", [](const PyNode& n) -> py::object {
        if (!n.holding) return py::none();
        return py::str(n.scenario->objects()[*n.holding].name);
      })
      .def_readonly("dfa_state", &PyNode::dfa_state);

  py::class_<PyPlan, std::shared_ptr<PyPlan>>(
      m, "Plan",
      "A plan (contracts §5): a guide's steps and, from ltlmp.plan, the motions of its segments. In Jupyter it "
      "shows as the replay (_repr_html_).")
      .def_property_readonly("status", [](const PyPlan& p) { return p.file.status; },
                             "'solved', 'infeasible', 'timeout' or 'stopped' (a budget, or an interrupt)")
      .def_property_readonly("solved", [](const PyPlan& p) { return p.file.status == "solved"; })
      .def("__bool__", [](const PyPlan& p) { return p.file.status == "solved"; })
      .def_property_readonly("cost", [](const PyPlan& p) { return p.file.cost; },
                             "under the thesis' initial weights; None without a plan")
      .def_property_readonly("optimal", [](const PyPlan& p) { return p.optimal; },
                             "proven optimal in the abstraction (task_plan with an optimal or finished search)")
      .def_property_readonly("formula", [](const PyPlan& p) { return p.file.formula; })
      .def_property_readonly("semantics", [](const PyPlan& p) { return p.file.semantics; })
      .def_property_readonly("abstraction", [](const PyPlan& p) { return p.file.abstraction; })
      .def_property_readonly("search", [](const PyPlan& p) { return p.file.search; })
      .def_property_readonly("steps", [](const PyPlan& p) { return p.file.steps; }, "list of Step")
      .def_property_readonly(
          "motions",
          [](const py::object& self) {
            const auto& p = self.cast<const PyPlan&>();
            py::list out;
            for (const auto& mo : p.motions) out.append(py::cast(mo));
            return out;
          },
          "list of Motion, one per segment (ltlmp.plan only)")
      .def_property_readonly("joints", [](const PyPlan& p) { return p.file.joints; }, "joint names of the paths' columns")
      .def_property_readonly(
          "arm_joints",
          [](const PyPlan& p) {
            py::dict d;
            for (const auto& [name, joints] : p.file.arm_joints) d[py::str(name)] = joints;
            return d;
          },
          "several arms: {arm: its joint names, the columns of its motions' paths}; {} for one arm")
      .def_property_readonly("padding", [](const PyPlan& p) { return p.file.padding; })
      .def_property_readonly("collision", [](const PyPlan& p) { return p.file.collision; })
      .def_property_readonly("guide", [](const PyPlan& p) { return p.guide; }, "the guide's actions, readable")
      .def_property_readonly(
          "explanation",
          [](const PyPlan& p) -> py::object {
            if (!p.file.explanation) return py::none();
            py::dict d;
            d["text"] = p.file.explanation->text;
            d["conjuncts"] = p.file.explanation->conjuncts;
            d["facts"] = p.file.explanation->facts;
            d["minimal"] = p.file.explanation->minimal;
            d["causes"] = p.file.explanation->causes;
            return d;
          },
          "status 'infeasible': why ({text, conjuncts, facts, minimal, causes}; docs/planner.md), else None")
      .def_property_readonly("stats", &stats_dict,
                             "the plan file's stats, and for ltlmp.plan the motion queries and wall time")
      .def("to_json", [](const PyPlan& p) { return planner::to_json(p.file); }, "the plan file (docs/plan-format.md)")
      .def(
          "to_dot", [](const PyPlan& p) { return planner::guide_dot(p.file.steps, p.file.formula, p.file.status == "solved"); },
          "the guide through the product as Graphviz DOT")
      .def(
          "save", [](const PyPlan& p, const py::object& path) { write_whole(path_arg(path, "Plan.save"), planner::to_json(p.file)); },
          py::arg("path"), "writes the plan file, whole or not at all")
      .def_static(
          "from_json", [](const std::string& text) { return parse_plan_text(text, "<string>"); }, py::arg("text"),
          "a plan from plan-file JSON; raises PlanError naming the key")
      .def_static(
          "load",
          [](const py::object& path) {
            auto r = planner::read_plan_file(path_arg(path, "Plan.load"));
            if (!r) raise(exceptions().plan_error, r.error);
            return make_plan(std::move(*r.plan));
          },
          py::arg("path"), "a plan file; raises PlanError")
      .def("_repr_html_",
           [](const PyPlan& p) -> py::object {
             if (!p.scenario) return py::none();
             const std::string page = view(*p.scenario, p, std::nullopt, false, 1.0, {});
#if LTLMP_HAVE_VIEWER
             return py::str("<iframe style=\"width:100%;height:560px;border:0\" srcdoc=\"" +
                            viewer::escape_html(page) + "\"></iframe>");
#else
             return py::none();  // not reached: view() raises without the viewer
#endif
           })
      .def("__repr__", [](const PyPlan& p) {
        return fmt::format("<ltlmp.Plan {}{}, {} steps, {} motions>", p.file.status,
                           p.file.cost ? fmt::format(" cost {:g}", *p.file.cost) : "", p.file.steps.size(),
                           p.file.motions.size());
      });

  py::class_<planner::ValidationReport>(m, "ValidationReport", "What ltlmp.validate found (docs/validate.md).")
      .def_property_readonly("valid", &planner::ValidationReport::valid)
      .def("__bool__", &planner::ValidationReport::valid)
      .def_property_readonly("problems", &planner::ValidationReport::lines, "one line per problem, as the CLI prints")
      .def_readonly("steps", &planner::ValidationReport::steps)
      .def_readonly("motions", &planner::ValidationReport::motions)
      .def_readonly("motions_checked", &planner::ValidationReport::motions_checked)
      .def_property_readonly(
          "clearance",
          [](const planner::ValidationReport& r) -> py::object {
            if (!r.clearance) return py::none();
            py::dict d;
            d["distance"] = r.clearance->distance;
            d["motion"] = r.clearance->motion;
            d["where"] = r.clearance->where;
            d["first"] = r.clearance->first;
            d["second"] = r.clearance->second;
            return d;
          },
          "the nearest approach to obstacles and resting objects, or None")
      .def("__repr__", [](const planner::ValidationReport& r) {
        return r.valid() ? fmt::format("<ValidationReport valid: {} steps, {} motions>", r.steps, r.motions)
                         : fmt::format("<ValidationReport invalid: {} problems>", r.problems.size());
      });

  // `ltlmp task-plan`'s defaults, which are the library's (TaskPlanOptions{}).
  const planner::TaskPlanOptions td;
  m.def("task_plan", &task_plan, py::arg("scenario"), py::arg("task") = py::none(), py::arg("formula") = py::none(),
        py::kw_only(), py::arg("search") = std::string(product::to_string(td.guide.strategy)),
        py::arg("abstraction") = py::none(), py::arg("weight") = td.guide.weight, py::arg("semantics") = "cosafe",
        py::arg("automaton") = "auto", py::arg("time_limit") = td.guide.stop.time_limit_s,
        py::arg("max_memory") = py::none(), py::arg("max_nodes") = py::none(),
        py::arg("symmetry") = true, py::arg("product_size") = false, py::arg("heuristic") = py::none(),
        py::arg("admissible") = false, py::arg("relevance") = true, py::arg("cost") = "sum",
        "task_plan(scenario, task=None, formula=None, *, search='auto', abstraction=None, ...) -> Plan\n\n"
        "A guide on the abstraction x DFA product (`ltlmp task-plan`). search: auto (greedy's guide, improved and "
        "proven optimal within time_limit), dijkstra (the thesis'), astar, wastar (weight), greedy, anytime, "
        "bgl-dijkstra, bgl-astar. time_limit (s, default 60; None: no limit), max_memory (bytes or '2G'), max_nodes: budgets "
        "(status 'timeout'/'stopped'). heuristic: a callable Node -> float for astar/greedy (slow; the plan is "
        "marked optimal only with admissible=True). relevance: leave out the objects the task cannot need moved "
        "(exact; docs/search.md). cost: 'sum' (the number of moves) or 'makespan' (several arms acting at once: "
        "the guide that ends first, its makespan in .stats['makespan']). The GIL is released; Ctrl-C raises "
        "KeyboardInterrupt with the plan so far as its .plan.");
  // The defaults are the front door's (planner::PlanRequest{}), which are
  // `ltlmp plan`'s.
  const planner::PlanRequest d;
  m.def("plan", &plan, py::arg("scenario"), py::arg("task") = py::none(), py::arg("formula") = py::none(), py::kw_only(),
        py::arg("planner") = d.motion.planner, py::arg("backend") = py::none(), py::arg("seed") = d.motion.seed,
        py::arg("time_limit") = d.options.time_limit_s, py::arg("query_time") = d.options.query_time_s,
        py::arg("weight_increase") = d.options.weight_increase, py::arg("resolution") = d.motion.resolution,
        py::arg("padding") = py::none(), py::arg("motion_reuse") = std::string(motion::to_string(d.motion.reuse)),
        py::arg("collision") = py::none(), py::arg("package_path") = std::vector<std::string>{},
        py::arg("abstraction") = py::none(), py::arg("search") = std::string(product::to_string(d.options.search)),
        py::arg("weight") = d.options.weight, py::arg("max_memory") = py::none(), py::arg("max_nodes") = py::none(),
        py::arg("symmetry") = d.options.symmetry, py::arg("automaton") = "auto", py::arg("semantics") = "cosafe",
        py::arg("heuristic") = py::none(), py::arg("admissible") = d.options.heuristic_admissible,
        py::arg("relevance") = d.options.relevance, py::arg("arms_at_once") = d.options.arms_at_once,
        "plan(scenario, task=None, formula=None, *, planner='RRTConnect', backend=None, seed=42, time_limit=60, "
        "...) -> Plan\n\nThe synergistic planner (`ltlmp plan`): a guide whose every segment has a "
        "collision-free joint path. backend: an ltlmp.MotionBackend subclass instance instead of OMPL's `planner`. "
        "relevance: guide searches leave out the objects the task cannot need moved and take back those a motion "
        "finds in the way (docs/planner.md). abstraction: None (the scene's default: multi with robot.arms, "
        "each arm's motions planned with the others where they stand, Motion.arm naming it; arms_at_once: two "
        "arms' motions in their joint space where they can, Motion.with_previous). "
        "Each motion's path is a numpy array (waypoints x joints). The GIL is released; Ctrl-C raises "
        "KeyboardInterrupt.");
  m.def("validate", &validate, py::arg("scenario"), py::arg("plan"), py::kw_only(), py::arg("resolution") = 0.01,
        py::arg("min_clearance") = py::none(), py::arg("package_path") = std::vector<std::string>{},
        "validate(scenario, plan, *, resolution=0.01, min_clearance=None) -> ValidationReport\n\n"
        "`ltlmp validate`: the steps against the abstraction's rules, the word against the formula, and the "
        "motions (exact meshes) against the geometry.");
  m.def("view", &view, py::arg("scenario"), py::arg("plan"), py::kw_only(), py::arg("title") = py::none(),
        py::arg("schematic") = false, py::arg("speed") = 1.0, py::arg("package_path") = std::vector<std::string>{},
        "view(scenario, plan, *, title=None, schematic=False, speed=1.0) -> str\n\n"
        "The self-contained HTML replay (`ltlmp view`): 3D for plans with motions, else a schematic.");
}

}  // namespace ltlmp::python
