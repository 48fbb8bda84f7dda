// MotionBackend subclasses in Python and the MotionQuery they receive.
#include "backend.hpp"

#include <pybind11/numpy.h>

#include <chrono>
#include <cmath>
#include <fmt/core.h>

#include <ltlmp/motion/collision.hpp>

namespace ltlmp::python {
namespace {

using Clock = std::chrono::steady_clock;

// One segment query as Python sees it; the collision scene (the world's
// padding and mesh check, the query's world state) is made on first use.
struct PyQuery {
  motion::MotionQuery query;
  std::shared_ptr<const motion::World> world;
  std::function<bool()> cancel;
  std::shared_ptr<motion::CollisionScene> scene;

  motion::CollisionScene& collisions() {
    if (!scene) {
      scene = std::make_shared<motion::CollisionScene>(*world);
      scene->set_state(query.state);
    }
    return *scene;
  }
  std::vector<double> config(const py::array_t<double, py::array::c_style | py::array::forcecast>& a) const {
    if (a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != world->robot.dof())
      throw py::value_error(fmt::format("expected a configuration of {} joint values, got an array of {} dimension(s) "
                                        "and {} values",
                                        world->robot.dof(), a.ndim(), a.size()));
    return {a.data(), a.data() + a.shape(0)};
  }
};

py::array_t<double> row(const std::vector<double>& q) {
  py::array_t<double> a(static_cast<py::ssize_t>(q.size()));
  std::copy(q.begin(), q.end(), a.mutable_data());
  return a;
}

std::optional<std::string> name_of(const motion::World& w, const std::optional<std::size_t>& loc) {
  if (!loc || *loc >= w.locations.size()) return std::nullopt;
  return w.locations[*loc].name;
}

// The largest joint change (the short way round for a continuous joint).
double max_diff(const motion::RobotModel& robot, const double* a, const std::vector<double>& b) {
  return robot.max_difference(std::span<const double>(a, b.size()), b);
}

}  // namespace

motion::MotionResult PyMotionBackend::plan(const motion::MotionQuery& q, const motion::StopCondition& stop) {
  const auto t0 = Clock::now();
  motion::MotionResult r;
  py::gil_scoped_acquire gil;
  if (!world) throw std::logic_error("MotionBackend.plan called without a world");
  py::function f = py::get_override(static_cast<const motion::MotionBackend*>(this), "plan");
  if (!f) throw py::type_error("a MotionBackend subclass must define plan(self, query, time_limit)");
  auto pq = std::make_shared<PyQuery>();
  pq->query = q;
  pq->world = world;
  pq->cancel = stop.cancel;
  py::object out = f(py::cast(pq), stop.time_limit_s);
  auto finish = [&](motion::MotionStatus s, std::string msg) {
    r.status = s;
    r.message = std::move(msg);
    r.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    r.total_time_s = r.time_s;
    return r;
  };
  if (out.is_none()) return finish(motion::MotionStatus::timeout, "the Python backend returned no path");
  if (py::isinstance<py::str>(out)) {
    const auto s = out.cast<std::string>();
    if (s == "timeout") return finish(motion::MotionStatus::timeout, "the Python backend timed out");
    if (s == "invalid_start") return finish(motion::MotionStatus::invalid_start, "the Python backend: invalid start");
    if (s == "invalid_goal") return finish(motion::MotionStatus::invalid_goal, "the Python backend: no valid goal");
    throw py::value_error(fmt::format(
        "{}.plan returned '{}': expected a path (waypoints x joints), None, 'timeout', 'invalid_start' or "
        "'invalid_goal'",
        name(), s));
  }
  const auto path = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(out);
  const std::size_t n = world->robot.dof();
  if (!path || path.ndim() != 2 || static_cast<std::size_t>(path.shape(1)) != n || path.shape(0) < 1)
    throw py::value_error(fmt::format("{}.plan returned {}: expected a path, an array of shape (waypoints, {})",
                                      name(), py::str(py::repr(out)).cast<std::string>().substr(0, 80), n));
  const double* data = path.data();
  const std::size_t rows = static_cast<std::size_t>(path.shape(0));
  for (std::size_t i = 0; i < rows * n; ++i)
    if (!std::isfinite(data[i])) throw py::value_error(fmt::format("{}.plan returned a path with a non-finite value", name()));
  constexpr double tol = 1e-6;
  if (max_diff(world->robot, data, q.start) > tol)
    throw py::value_error(fmt::format("{}.plan returned a path that does not begin at query.start", name()));
  const double* last = data + (rows - 1) * n;
  std::size_t goal = q.goals.size();
  for (std::size_t g = 0; g < q.goals.size() && goal == q.goals.size(); ++g)
    if (max_diff(world->robot, last, q.goals[g]) <= tol) goal = g;
  if (goal == q.goals.size())
    throw py::value_error(fmt::format("{}.plan returned a path that ends at none of query.goals", name()));
  for (std::size_t k = 0; k < rows; ++k) r.path.emplace_back(data + k * n, data + (k + 1) * n);
  r.path.front() = q.start;  // the planner joins segments at exactly these
  if (rows == 1) r.path.push_back(q.goals[goal]);
  else r.path.back() = q.goals[goal];
  for (auto& c : r.path) world->robot.wrap(c);  // continuous joints' angles into [-pi, pi), as OMPL's paths
  r.goal_index = goal;
  return finish(motion::MotionStatus::solved, {});
}

std::string PyMotionBackend::name() const {
  py::gil_scoped_acquire gil;
  // A class attribute `name = "..."`, else the class's name.
  const py::handle self = py::detail::get_object_handle(static_cast<const motion::MotionBackend*>(this),
                                                       py::detail::get_type_info(typeid(motion::MotionBackend)));
  if (!self) return "MotionBackend";
  const py::object type = py::reinterpret_borrow<py::object>(py::type::handle_of(self));
  if (py::hasattr(type, "name") && py::isinstance<py::str>(type.attr("name"))) return type.attr("name").cast<std::string>();
  return type.attr("__name__").cast<std::string>();
}

void bind_backend(py::module_& m) {
  py::class_<PyQuery, std::shared_ptr<PyQuery>>(
      m, "MotionQuery",
      "One segment query (thesis Sec. 4.2.2): a joint path from `start` to any row of `goals` in this world "
      "state. is_valid and motion_valid check configurations and straight edges in it (the planner's padding "
      "and mesh check).")
      .def_property_readonly("start", [](const PyQuery& p) { return row(p.query.start); }, "start configuration")
      .def_property_readonly(
          "goals",
          [](const PyQuery& p) {
            const std::size_t n = p.query.start.size();
            py::array_t<double> a({static_cast<py::ssize_t>(p.query.goals.size()), static_cast<py::ssize_t>(n)});
            double* out = a.mutable_data();
            for (const auto& g : p.query.goals) out = std::copy(g.begin(), g.end(), out);
            return a;
          },
          "goal configurations, one per row: the path must end at one of them")
      .def_property_readonly("dof", [](const PyQuery& p) { return p.world->robot.dof(); })
      .def_property_readonly("joint_names",
                             [](const PyQuery& p) {
                               std::vector<std::string> out;
                               for (const auto& j : p.world->robot.joints()) out.push_back(j.name);
                               return out;
                             })
      .def_property_readonly(
          "lower",
          [](const PyQuery& p) {
            std::vector<double> v;
            for (const auto& j : p.world->robot.joints()) v.push_back(j.lower);
            return row(v);
          },
          "joint lower limits")
      .def_property_readonly(
          "upper",
          [](const PyQuery& p) {
            std::vector<double> v;
            for (const auto& j : p.world->robot.joints()) v.push_back(j.upper);
            return row(v);
          },
          "joint upper limits")
      .def_property_readonly(
          "holding",
          [](const PyQuery& p) -> py::object {
            if (!p.query.state.held) return py::none();
            return py::str(p.world->objects.at(*p.query.state.held).name);
          },
          "the object carried (a HOLD segment), or None (MOVE)")
      .def_property_readonly(
          "placement",
          [](const PyQuery& p) {
            py::dict d;
            const auto& pl = p.query.state.placement;
            for (std::size_t i = 0; i < pl.size() && i < p.world->objects.size(); ++i)
              d[py::str(p.world->objects[i].name)] =
                  pl[i] >= 0 ? py::object(py::str(p.world->locations.at(static_cast<std::size_t>(pl[i])).name))
                             : py::object(py::none());
            return d;
          },
          "{object: location, or None when held}")
      .def_property_readonly("from_location", [](const PyQuery& p) { return name_of(*p.world, p.query.segment.from); },
                             "location of the post-image it starts at; None: the robot's start")
      .def_property_readonly("to_location", [](const PyQuery& p) { return name_of(*p.world, p.query.segment.to); },
                             "location of the pre-image it ends at")
      .def_property_readonly("cancelled", [](const PyQuery& p) { return p.cancel && p.cancel(); },
                             "True once the run is interrupted: return None soon")
      .def(
          "is_valid",
          [](PyQuery& p, const py::array_t<double, py::array::c_style | py::array::forcecast>& q) {
            const auto c = p.config(q);
            return p.collisions().valid(c);
          },
          py::arg("q"), "within the joint limits and collision-free in this query's world state")
      .def(
          "first_contact",
          [](PyQuery& p, const py::array_t<double, py::array::c_style | py::array::forcecast>& q) -> py::object {
            const auto c = p.config(q);
            auto contact = p.collisions().first_contact(c);
            if (!contact) return py::none();
            return py::make_tuple(contact->first, contact->second);
          },
          py::arg("q"), "the first pair in contact at q, e.g. ('robot:link', 'obstacle:table'), or None")
      .def(
          "motion_valid",
          [](PyQuery& p, const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& b, double resolution) {
            if (!(resolution > 0)) throw py::value_error("resolution must be positive (rad)");
            const auto qa = p.config(a), qb = p.config(b);
            double span = 0;
            for (std::size_t i = 0; i < qa.size(); ++i) span = std::max(span, std::abs(qb[i] - qa[i]));
            const std::size_t steps = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(span / resolution)));
            std::vector<double> q(qa.size());
            auto& scene = p.collisions();
            for (std::size_t k = 0; k <= steps; ++k) {
              const double t = static_cast<double>(k) / static_cast<double>(steps);
              for (std::size_t i = 0; i < q.size(); ++i) q[i] = qa[i] + t * (qb[i] - qa[i]);
              if (!scene.valid(q)) return false;
            }
            return true;
          },
          py::arg("a"), py::arg("b"), py::arg("resolution") = 0.01,
          "whether the straight joint-space edge a -> b is valid, checked every `resolution` rad");

  py::class_<motion::MotionBackend, PyMotionBackend, std::shared_ptr<motion::MotionBackend>>(
      m, "MotionBackend",
      "Base class of motion planners written in Python (docs/python.md). Subclass it, call "
      "super().__init__(), and define plan(self, query, time_limit) returning a path (array-like, waypoints x "
      "joints, from query.start to one row of query.goals) or None when none was found in time_limit seconds. "
      "Pass an instance as ltlmp.plan(..., backend=...). plan runs on the planner's thread with the GIL held.")
      .def(py::init<>());
}

}  // namespace ltlmp::python
