// ltlmp.Robot: a robot description loaded and asked things — its joints
// and limits, its end effector, forward and inverse kinematics, whether a
// configuration is in self-collision (docs/python.md "Robots").
//
// The robot is the arm `ltlmp scene init` would take (sceneinit::robot_draft:
// the same choice of arm, tool frame, fingers and home), loaded as the World
// of that draft: one location far away, no obstacles, no objects. So its
// checks are the planner's: the URDF's collision geometry (meshes as convex
// hulls by default), adjacent links and the SRDF's disabled pairs skipped.
#include <pybind11/numpy.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/core.h>
#include <limits>
#include <mutex>

#include <ltlmp/motion/collision.hpp>
#include <ltlmp/motion/effector.hpp>
#include <ltlmp/motion/errors.hpp>
#include <ltlmp/motion/ik.hpp>
#include <ltlmp/motion/world.hpp>
#include <ltlmp/sceneinit/scene_init.hpp>

#include "common.hpp"

namespace ltlmp::python {
namespace {

namespace fs = std::filesystem;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

py::array_t<double> vector_array(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

py::array_t<double> pose_array(const Eigen::Isometry3d& pose) {
  py::array_t<double> a({py::ssize_t{4}, py::ssize_t{4}});
  auto m = a.mutable_unchecked<2>();
  const Eigen::Matrix4d& t = pose.matrix();
  for (py::ssize_t i = 0; i < 4; ++i)
    for (py::ssize_t j = 0; j < 4; ++j) m(i, j) = t(i, j);
  return a;
}

// A 4x4 homogeneous transform: a rotation (orthonormal, det +1) and a
// translation, last row [0, 0, 0, 1].
Eigen::Isometry3d pose_arg(const Array& a, const char* what) {
  if (a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
    throw py::value_error(fmt::format("{}: expected a 4x4 homogeneous transform, got an array of shape {}", what,
                                      std::string(py::str(a.attr("shape")))));
  const auto m = a.unchecked<2>();
  Eigen::Matrix4d t;
  for (py::ssize_t i = 0; i < 4; ++i)
    for (py::ssize_t j = 0; j < 4; ++j) t(i, j) = m(i, j);
  if (!t.allFinite()) throw py::value_error(fmt::format("{}: not finite", what));
  if ((t.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9)
    throw py::value_error(fmt::format("{}: the last row must be [0, 0, 0, 1]", what));
  const Eigen::Matrix3d r = t.topLeftCorner<3, 3>();
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 || r.determinant() < 0)
    throw py::value_error(fmt::format("{}: the upper-left 3x3 block is not a rotation (orthonormal, determinant +1)", what));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = r;
  pose.translation() = t.topRightCorner<3, 1>();
  return pose;
}

struct PyRobot {
  std::shared_ptr<const motion::World> world;
  motion::ArmFound arm;
  std::string urdf, srdf;
  motion::MeshCheck meshes = motion::MeshCheck::convex;
  std::vector<std::string> notes;
  std::string state;  // the SRDF group_state of the home, or empty
  // One CollisionScene (not thread-safe), made on first use; the mutex
  // guards it while the GIL is released.
  std::mutex mutex;
  std::unique_ptr<motion::CollisionScene> scene;

  const motion::RobotModel& robot() const { return world->robot; }
  motion::CollisionScene& collisions() {
    if (!scene) scene = std::make_unique<motion::CollisionScene>(*world, 0.0, meshes);
    return *scene;
  }
  // A configuration of dof finite values.
  std::vector<double> config(const Array& a, const char* what = "q") const {
    if (a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != robot().dof())
      throw py::value_error(fmt::format("{}: expected {} joint values ({}), got an array of {} dimension(s) and {} values",
                                        what, robot().dof(), joint_list(), a.ndim(), a.size()));
    std::vector<double> q(a.data(), a.data() + a.shape(0));
    for (std::size_t i = 0; i < q.size(); ++i)
      if (!std::isfinite(q[i]))
        throw py::value_error(fmt::format("{}: joint '{}' is not finite", what, robot().joints()[i].name));
    return q;
  }
  std::string joint_list() const {
    std::string s;
    for (const auto& j : robot().joints()) s += (s.empty() ? "" : ", ") + j.name;
    return s;
  }
};

std::shared_ptr<PyRobot> make_robot(const py::object& urdf, const py::object& srdf, const std::optional<std::string>& group,
                                    const std::optional<std::string>& base_link,
                                    const std::optional<std::string>& tool_link,
                                    const std::vector<std::string>& package_path, const std::optional<std::string>& state,
                                    const std::string& collision) {
  if (group && tool_link) throw py::value_error("give group= or tool_link= (with base_link=), not both");
  if (base_link && !tool_link) throw py::value_error("base_link= needs tool_link= (the chain from one to the other)");
  if (!motion::parse_mesh_check(collision))
    throw py::value_error(fmt::format("collision='{}': expected 'convex', 'exact' or 'spheres'", collision));
  auto r = std::make_shared<PyRobot>();
  r->urdf = py::str(urdf);
  if (!srdf.is_none()) r->srdf = py::str(srdf);
  r->meshes = *motion::parse_mesh_check(collision);
  sceneinit::Options o;
  o.urdf = r->urdf;
  if (!r->srdf.empty()) o.srdf = r->srdf;
  if (group) o.groups = {*group};
  o.base_link = base_link;
  o.tool_link = tool_link;
  for (const auto& d : package_path) o.package_paths.emplace_back(d);
  // The draft's paths are written relative to this folder and read back from it.
  o.output = fs::current_path() / "<ltlmp.Robot>";
  {
    py::gil_scoped_release release;  // meshes and hulls: a second or so
    const sceneinit::RobotDraft d = sceneinit::robot_draft(o, state.value_or(""));
    motion::LoadOptions lo;
    lo.compute_images = false;
    lo.check_home = false;  // a home in collision is something to ask about, not an error
    lo.package_paths = o.package_paths;
    r->world = motion::load_world_string(d.yaml, o.output, lo);
    if (d.arms.size() != 1 || !r->world->arms.empty())
      throw motion::GeometryError(fmt::format("{}: {} arms found; ltlmp.Robot takes one (group=)", r->urdf, d.arms.size()));
    r->arm = d.arms.front();
    r->notes = d.notes;
    r->state = state.value_or(r->arm.state);
  }
  return r;
}

py::dict effector_dict(const PyRobot& r) {
  const motion::Effector& e = r.arm.effector;
  py::dict d;
  d["kind"] = motion::to_string(e.kind);
  d["palm"] = e.palm;
  py::list fingers;
  if (e.kind == motion::Effector::Kind::fingers)
    for (const auto& f : e.fingers) fingers.append(py::cast(f));
  d["fingers"] = fingers;
  d["links"] = e.links;
  d["joints"] = e.joints;
  // The tool frame as loaded (scene init writes it to 0.1 mm and 1e-4 rad):
  // fk(q) is fk(q, link=palm) @ tool.
  const motion::RobotModel& m = r.robot();
  const auto palm = m.link_frame(m.tool_link());
  d["tool"] = pose_array(palm ? palm->pose.inverse() * m.tool_offset() : e.tool);
  d["opening"] = e.opening;
  d["max_opening"] = e.max_opening;
  d["driving_joints"] = e.driving;
  d["reach"] = e.reach;
  d["why"] = e.why;
  return d;
}

py::object opening_of(const PyRobot& r) {
  if (r.world->fingers) return py::float_(r.world->fingers->max_opening);
  if (r.arm.effector.kind == motion::Effector::Kind::jaws) return py::float_(r.arm.effector.opening);
  return py::none();
}

py::array_t<double> fk(const PyRobot& r, const Array& qa, const std::optional<std::string>& link) {
  const auto q = r.config(qa);
  const motion::RobotModel& m = r.robot();
  if (!link) return pose_array(m.tool_pose(q));
  const auto lf = m.link_frame(*link);
  if (!lf) {
    std::string names;
    for (const auto& n : m.link_names()) names += (names.empty() ? "" : ", ") + n;
    throw py::value_error(fmt::format("link '{}' is not a link of {} (links: {})", *link, r.urdf, names));
  }
  std::vector<Eigen::Isometry3d> frames(m.dof() + 1);
  m.forward(q, frames);
  return pose_array(frames[lf->frame] * lf->pose);
}

py::object ik(PyRobot& r, const Array& pose_a, const std::optional<Array>& seed_a, int restarts, bool collision_free,
              bool orientation) {
  const Eigen::Isometry3d target = pose_arg(pose_a, "pose");
  if (restarts < 0) throw py::value_error(fmt::format("restarts={}: must be >= 0", restarts));
  std::vector<double> seed = seed_a ? r.config(*seed_a, "seed") : r.world->home;
  motion::IkOptions io;
  io.restarts = restarts;
  io.orientation = orientation;
  std::vector<motion::Configuration> found;
  {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(r.mutex);
    std::function<bool(std::span<const double>)> accept;
    if (collision_free) {
      motion::CollisionScene& scene = r.collisions();
      accept = [&scene](std::span<const double> q) { return !scene.in_collision(q); };
    }
    found = motion::solve_ik(r.robot(), target, io, seed, accept);
  }
  if (found.empty()) return py::none();
  return vector_array(found.front());
}

}  // namespace

void bind_robot(py::module_& m) {
  py::class_<PyRobot, std::shared_ptr<PyRobot>>(
      m, "Robot",
      "Robot(urdf, srdf=None, *, group=None, base_link=None, tool_link=None, package_path=(), state=None, "
      "collision='convex')\n\n"
      "A robot description (URDF, optionally its MoveIt SRDF) loaded as the planner loads it, to ask things: "
      "joints, limits, home, end effector, fk, ik, self-collision (docs/python.md \"Robots\"). The arm is the one "
      "`ltlmp scene init` takes: without group/tool_link the one found (the right one of several), its tool frame "
      "from the end effector found (z the approach, y the closing axis, at the grasp point). group: an SRDF group, "
      "or an arm found in the URDF ('left', 'right', 'arm', or its tip link); base_link/tool_link: the chain "
      "between two links. state: an SRDF group_state for the home. package_path: folders holding ROS packages "
      "(package:// URIs). collision: meshes as their convex hulls (what the planner checks), 'exact', or 'spheres' "
      "(the conservative sphere sets of docs/spheres.md). Poses are "
      "4x4 numpy arrays in the base link's frame. Raises GeometryError (a ValueError) with the loader's message.")
      .def(py::init(&make_robot), py::arg("urdf"), py::arg("srdf") = py::none(), py::kw_only(),
           py::arg("group") = py::none(), py::arg("base_link") = py::none(), py::arg("tool_link") = py::none(),
           py::arg("package_path") = std::vector<std::string>{}, py::arg("state") = py::none(),
           py::arg("collision") = "convex")
      .def_property_readonly("name", [](const PyRobot& r) { return r.arm.name; },
                             "the arm's name (its SRDF group, or 'arm', 'left', 'right' from the URDF)")
      .def_property_readonly("group", [](const PyRobot& r) -> py::object {
        return r.arm.group.empty() ? py::object(py::none()) : py::object(py::str(r.arm.group));
      }, "the SRDF group that plans, or None (a chain found in the URDF, or base_link/tool_link)")
      .def_property_readonly("robot_name", [](const PyRobot& r) { return r.robot().name(); }, "the URDF's robot name")
      .def_property_readonly("urdf", [](const PyRobot& r) { return r.urdf; })
      .def_property_readonly("srdf", [](const PyRobot& r) -> py::object {
        return r.srdf.empty() ? py::object(py::none()) : py::object(py::str(r.srdf));
      })
      .def_property_readonly("base_link", [](const PyRobot& r) { return r.robot().base_link(); },
                             "the chain's base: poses are in its frame")
      .def_property_readonly("tool_link", [](const PyRobot& r) { return r.robot().tool_link(); },
                             "the link the tool frame is given in (the end effector's palm)")
      .def_property_readonly("state", [](const PyRobot& r) -> py::object {
        return r.state.empty() ? py::object(py::none()) : py::object(py::str(r.state));
      }, "the SRDF group_state of the home, or None (then the home is 0 clamped into the limits)")
      .def_property_readonly("dof", [](const PyRobot& r) { return r.robot().dof(); })
      .def_property_readonly(
          "joints",
          [](const PyRobot& r) {
            std::vector<std::string> out;
            for (const auto& j : r.robot().joints()) out.push_back(j.name);
            return out;
          },
          "the moving joints' names, base to tool: the order of every configuration")
      .def_property_readonly(
          "limits",
          [](const PyRobot& r) {
            const auto& js = r.robot().joints();
            py::array_t<double> a({static_cast<py::ssize_t>(js.size()), py::ssize_t{2}});
            auto cells = a.mutable_unchecked<2>();
            const double inf = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i < js.size(); ++i) {
              cells(static_cast<py::ssize_t>(i), 0) = js[i].wraps() ? -inf : js[i].lower;
              cells(static_cast<py::ssize_t>(i), 1) = js[i].wraps() ? inf : js[i].upper;
            }
            return a;
          },
          "numpy array (dof x 2): each joint's [lower, upper] (rad or m); a continuous joint's are -inf, inf")
      .def_property_readonly("home", [](const PyRobot& r) { return vector_array(r.world->home); },
                             "the home configuration (numpy), from the SRDF state")
      .def_property_readonly(
          "links",
          [](const PyRobot& r) {
            std::vector<std::string> out;
            for (const auto& b : r.robot().bodies()) out.push_back(b.link);
            return out;
          },
          "the links with collision geometry (what contacts() names), sorted")
      .def_property_readonly(
          "disabled_pairs",
          [](const PyRobot& r) {
            std::vector<std::pair<std::string, std::string>> out;
            const auto& b = r.robot().bodies();
            for (auto [i, j] : r.world->disabled_pairs) out.emplace_back(b[i].link, b[j].link);
            return out;
          },
          "the link pairs never checked (the SRDF's disable_collisions on this chain); adjacent links are not "
          "checked either")
      .def_property_readonly("warnings", [](const PyRobot& r) { return r.world->warnings; },
                             "what the URDF and SRDF readers read leniently or skipped, one line each")
      .def_property_readonly("notes", [](const PyRobot& r) { return r.notes; }, "what was found and chosen")
      .def_property_readonly("effector", &effector_dict,
                             "the end effector found: {kind: 'fingers' | 'jaws' | 'rigid', palm, fingers (each "
                             "finger's links), links, joints, tool (4x4 in the palm's frame), opening, max_opening, "
                             "driving_joints, reach, why}; tool as loaded (to 0.1 mm and 1e-4 rad, as scene init writes it)")
      .def_property_readonly("opening", &opening_of,
                             "the widest finger opening (m) as measured at the fingertips, the jaws' slot, or None "
                             "for a rigid effector")
      .def("fk", &fk, py::arg("q"), py::arg("link") = py::none(),
           "fk(q, link=None) -> numpy 4x4\n\nThe tool pose at configuration q in the base link's frame, or the pose "
           "of any link of the URDF (joints off the chain held where the home holds them).")
      .def("ik", &ik, py::arg("pose"), py::kw_only(), py::arg("seed") = py::none(), py::arg("restarts") = 20,
           py::arg("collision_free") = true, py::arg("orientation") = true,
           "ik(pose, *, seed=None, restarts=20, collision_free=True, orientation=True) -> numpy array or None\n\n"
           "A configuration whose tool pose is `pose` (4x4, base frame) within 1e-4 m and 1e-3 rad, inside the "
           "joint limits: damped least squares from `seed` (default: the home), then from `restarts` random "
           "configurations (the same ones every call). collision_free: only a configuration not in "
           "self-collision. orientation=False: the position alone. None when none was found.")
      .def(
          "in_collision",
          [](PyRobot& r, const Array& qa) {
            const auto q = r.config(qa);
            py::gil_scoped_release release;  // while another thread's ik holds the scene
            std::lock_guard<std::mutex> lock(r.mutex);
            return r.collisions().in_collision(q);
          },
          py::arg("q"),
          "in_collision(q) -> bool\n\nWhether two of the robot's links that are checked (not adjacent, not a "
          "disabled pair) touch at q, moving links or the static ones. Limits are not looked at (within_limits).")
      .def(
          "contacts",
          [](PyRobot& r, const Array& qa) {
            const auto q = r.config(qa);
            std::vector<std::pair<std::string, std::string>> out;
            py::gil_scoped_release release;
            std::lock_guard<std::mutex> lock(r.mutex);
            // One entry per pair of links (a link of several shapes touches with more than one).
            for (const auto& c : r.collisions().self_contacts(q))
              if (std::none_of(out.begin(), out.end(), [&](const auto& p) {
                    return (p.first == c.first && p.second == c.second) || (p.first == c.second && p.second == c.first);
                  }))
                out.emplace_back(c.first, c.second);
            return out;
          },
          py::arg("q"),
          "contacts(q) -> list of (a, b)\n\nEvery checked pair of links in contact at q, once each, as "
          "('robot:panda_hand', 'robot:panda_link1') (the moving link first); [] when q is collision-free.")
      .def(
          "within_limits", [](const PyRobot& r, const Array& qa) { return r.robot().within_limits(r.config(qa)); },
          py::arg("q"), "within_limits(q) -> bool: every joint inside its limits")
      .def("__repr__", [](const PyRobot& r) {
        const auto& e = r.arm.effector;
        const py::object open = opening_of(r);
        return fmt::format("<ltlmp.Robot '{}' arm '{}': {} joints, {} -> {}, {}{}>", r.robot().name(), r.arm.name,
                           r.robot().dof(), r.robot().base_link(), r.robot().tool_link(), motion::to_string(e.kind),
                           open.is_none() ? std::string() : fmt::format(" opening {:.3f} m", open.cast<double>()));
      });
}

}  // namespace ltlmp::python
