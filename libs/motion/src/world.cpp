#include "ltlmp/motion/world.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>

#include <ltlmp/detail/yaml_keys.hpp>

#include "ltlmp/motion/collision.hpp"
#include "ltlmp/motion/errors.hpp"
#include "ltlmp/motion/mesh.hpp"
#include "ltlmp/motion/planning_group.hpp"
#include "ltlmp/motion/srdf.hpp"
#include "gripper.hpp"
#include "preimages.hpp"

namespace ltlmp::motion {

std::optional<std::size_t> World::location_index(const std::string& name) const {
  for (std::size_t i = 0; i < locations.size(); ++i)
    if (locations[i].name == name) return i;
  return std::nullopt;
}

std::optional<std::size_t> World::object_index(const std::string& name) const {
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i].name == name) return i;
  return std::nullopt;
}

std::optional<std::size_t> World::arm_index_of(const std::string& name) const {
  for (std::size_t i = 0; i < arms.size(); ++i)
    if (arms[i]->arm_name == name) return i;
  return std::nullopt;
}

std::optional<std::size_t> World::handoff_site(const std::string& node) const {
  for (std::size_t i = 0; i < handoff_sites.size(); ++i)
    if (handoff_sites[i].name == node) return i;
  return std::nullopt;
}

const HandoffImages* World::handoff(std::size_t site, std::size_t object, std::size_t giver,
                                    std::size_t receiver) const {
  const std::size_t k = std::max<std::size_t>(arms.size(), peers.size());
  if (site >= handoffs.size() || object >= handoffs[site].size() || giver >= k || receiver >= k) return nullptr;
  const auto& h = handoffs[site][object][giver * k + receiver];
  return h.giver.empty() ? nullptr : &h;
}

Eigen::Isometry3d World::handoff_pose(std::size_t site, std::size_t object, double yaw) const {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = handoff_sites.at(site).pose.translation() +
                    Eigen::Vector3d(0, 0, grasp.clearance + 0.5 * objects.at(object).shape.height());
  p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return p;
}

std::shared_ptr<const World> arm_world(const std::shared_ptr<const World>& world, std::size_t k) {
  if (!world || k >= world->arms.size()) throw std::out_of_range("arm_world: no arm " + std::to_string(k));
  return std::shared_ptr<const World>(world, world->arms[k].get());
}

Eigen::Isometry3d World::resting_pose(std::size_t location, std::size_t object) const {
  Eigen::Isometry3d p = locations.at(location).pose;
  p.translate(Eigen::Vector3d(0, 0, grasp.clearance + 0.5 * objects.at(object).shape.height()));
  return p;
}

Eigen::Vector3d World::grasp_point(std::size_t object) const {
  const ObjectModel& m = objects.at(object);
  const double h = m.shape.height();
  return {0.0, 0.0, (m.grasp_height ? *m.grasp_height - 0.5 * h : 0.0) + grasp_shift};
}

Eigen::Isometry3d World::held_offset(std::size_t object, std::size_t g) const {
  return objects.at(object).grasps.at(g).held;
}

double World::object_width(std::size_t object, std::size_t g) const {
  return objects.at(object).grasps.at(g).width;
}

double World::holding_opening(std::size_t object, std::size_t g) const { return object_width(object, g); }

double World::approach_opening(std::size_t object, std::size_t g) const {
  const double want = object_width(object, g) + 2.0 * (fingers ? fingers->approach_margin : 0.0);
  return fingers ? std::min(want, fingers->max_opening) : want;
}

bool World::fits(std::size_t object, std::size_t g) const {
  return !fingers || object_width(object, g) <= fingers->max_opening + 1e-12;
}

std::optional<std::size_t> World::side_grasp(std::size_t object) const {
  const auto& gs = objects.at(object).grasps;
  for (std::size_t g = 0; g < gs.size(); ++g)
    if (gs[g].kind == GraspKind::side) return g;
  return std::nullopt;
}

std::size_t World::image_grasp(std::size_t location, std::size_t object, std::size_t image) const {
  const auto& im = images.at(location).at(object);
  return image < im.grasp.size() ? im.grasp[image].grasp : 0;
}

const std::vector<Configuration>& World::pre_images(Action a, std::size_t location,
                                                    std::size_t object) const {
  const auto& im = images.at(location).at(object);
  return a == Action::grasp ? im.grasp_pre : im.grasp_post;
}

const std::vector<Configuration>& World::post_images(Action a, std::size_t location,
                                                     std::size_t object) const {
  const auto& im = images.at(location).at(object);
  return a == Action::grasp ? im.grasp_post : im.grasp_pre;
}

// ---------------------------------------------------------------- loading

namespace {

std::string number_text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// Slack on joint limits for the values a scenario or SRDF gives (home,
// group_state): rounding, not a way round the limits.
constexpr double kLimitTolerance = 1e-9;

struct Reader {
  std::string file;  // for messages
  // For mesh: keys: the file they are written in and where packages are.
  std::filesystem::path referrer;
  const PackagePaths* packages = nullptr;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw GeometryError(file + ": " + key + ": " + what);
  }

  void only_keys(const YAML::Node& n, const std::string& key, std::initializer_list<const char*> allowed) const {
    if (!n.IsMap()) fail(key, "expected a mapping");
    for (const auto& kv : n) {
      const auto k = kv.first.as<std::string>();
      bool ok = false;
      std::string list;
      for (const char* a : allowed) {
        ok = ok || k == a;
        list += (list.empty() ? "" : ", ") + std::string(a);
      }
      if (!ok) fail(key, "unknown key '" + k + "' (expected one of: " + list + ")");
    }
  }

  double number(const YAML::Node& n, const std::string& key) const {
    if (!n || !n.IsScalar()) fail(key, "expected a number");
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "expected a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail(key, "expected a finite number");
    return v;
  }

  double positive(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key);
    if (!(v > 0.0)) fail(key, "expected a positive number, got " + n.Scalar());
    return v;
  }

  std::string string(const YAML::Node& n, const std::string& key) const {
    if (!n || !n.IsScalar() || n.Scalar().empty()) fail(key, "expected a non-empty string");
    return n.Scalar();
  }

  std::vector<double> numbers(const YAML::Node& n, const std::string& key, std::size_t size) const {
    if (!n || !n.IsSequence()) fail(key, "expected a list of " + std::to_string(size) + " numbers");
    if (size != 0 && n.size() != size)
      fail(key, "expected " + std::to_string(size) + " numbers, got " + std::to_string(n.size()));
    std::vector<double> out;
    for (std::size_t i = 0; i < n.size(); ++i) out.push_back(number(n[i], key + "[" + std::to_string(i) + "]"));
    return out;
  }

  Eigen::Vector3d vec3(const YAML::Node& n, const std::string& key) const {
    auto v = numbers(n, key, 3);
    return {v[0], v[1], v[2]};
  }

  // A shape from one of the keys box: [x,y,z], cylinder: [r, length], sphere:
  // r, mesh: FILE (a path or package:// URI, with scale: s or [x, y, z]).
  Shape shape(const YAML::Node& n, const std::string& key) const {
    int kinds = 0;
    Shape s;
    if (n["mesh"]) {
      ++kinds;
      Eigen::Vector3d scale = Eigen::Vector3d::Ones();
      if (const auto sc = n["scale"]) {
        if (sc.IsScalar()) scale.setConstant(positive(sc, key + ".scale"));
        else {
          scale = vec3(sc, key + ".scale");
          for (std::size_t i = 0; i < 3; ++i) positive(sc[i], key + ".scale");
        }
      }
      const auto uri = string(n["mesh"], key + ".mesh");
      try {
        s = Shape::from_mesh(load_mesh(resolve_resource(uri, referrer, packages ? *packages : PackagePaths{}), scale));
      } catch (const GeometryError& e) {
        fail(key + ".mesh", e.what());
      }
    } else if (n["scale"]) {
      fail(key + ".scale", "only a mesh has a scale");
    }
    if (n["box"]) {
      ++kinds;
      auto v = numbers(n["box"], key + ".box", 3);
      for (std::size_t i = 0; i < 3; ++i) positive(n["box"][i], key + ".box");
      s = Shape::box(v[0], v[1], v[2]);
    }
    if (n["cylinder"]) {
      ++kinds;
      numbers(n["cylinder"], key + ".cylinder", 2);
      s = Shape::cylinder(positive(n["cylinder"][0], key + ".cylinder radius"),
                          positive(n["cylinder"][1], key + ".cylinder length"));
    }
    if (n["sphere"]) {
      ++kinds;
      s = Shape::sphere(positive(n["sphere"], key + ".sphere"));
    }
    if (kinds != 1)
      fail(key, "expected exactly one of box: [x, y, z], cylinder: [radius, length], sphere: radius, mesh: FILE");
    return s;
  }

  int axis(const YAML::Node& n, const std::string& key) const {
    const auto v = string(n, key);
    if (v == "x") return 0;
    if (v == "y") return 1;
    if (v == "z") return 2;
    fail(key, "expected x, y or z, got '" + v + "'");
  }
};

YAML::Node load_yaml(const std::filesystem::path& path, const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw GeometryError(what + " '" + path.string() + "' not found");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::Exception& e) {
    throw GeometryError(path.string() + ": YAML error at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (const auto d = ::ltlmp::detail::find_duplicate_key(root)) throw GeometryError(path.string() + ": " + d->message());
  return root;
}

std::filesystem::path relative_to(const std::filesystem::path& file, const std::string& p) {
  const std::filesystem::path q(p);
  return q.is_absolute() ? q : file.parent_path() / q;
}

void read_skip_list(const Reader& r, const YAML::Node& list, const std::string& key, const RobotModel& robot,
                    std::vector<std::pair<std::size_t, std::size_t>>& out) {
  if (!list.IsSequence()) r.fail(key, "expected a list of [link, link] pairs");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    if (!list[i].IsSequence() || list[i].size() != 2) r.fail(k, "expected a pair [link, link]");
    const auto a = r.string(list[i][0], k), b = r.string(list[i][1], k);
    const auto ia = robot.body_index(a), ib = robot.body_index(b);
    // Links without collision geometry are accepted and ignored.
    if (ia == robot.bodies().size() || ib == robot.bodies().size()) continue;
    out.emplace_back(ia, ib);
  }
}

// `approach: side | top | any` and `grasps: {side: {angle_step_deg},
// top: {angle_step_deg, depth}}` of geometry.grasp or of one object, over
// `spec` (docs/geometry.md "Grasps").
void read_grasp_spec(const Reader& r, const YAML::Node& n, const std::string& key, GraspSpec& spec) {
  if (const auto a = n["approach"]) {
    const auto v = r.string(a, key + ".approach");
    if (v == "side") spec.approach = Approach::side;
    else if (v == "top") spec.approach = Approach::top;
    else if (v == "any") spec.approach = Approach::any;
    else r.fail(key + ".approach", "expected side, top or any, got '" + v + "'");
  }
  const auto gs = n["grasps"];
  if (!gs) return;
  const std::string k = key + ".grasps";
  r.only_keys(gs, k, {"side", "top"});
  auto step = [&](const YAML::Node& node, const std::string& kk) {
    const double d = r.positive(node, kk);
    if (d > 360.0) r.fail(kk, "expected an angle in (0, 360] degrees");
    return d * std::numbers::pi / 180.0;
  };
  if (const auto sd = gs["side"]) {
    r.only_keys(sd, k + ".side", {"angle_step_deg"});
    if (sd["angle_step_deg"]) {
      spec.side_step = step(sd["angle_step_deg"], k + ".side.angle_step_deg");
      spec.side_offsets.clear();
    }
  }
  if (const auto tp = gs["top"]) {
    r.only_keys(tp, k + ".top", {"angle_step_deg", "depth"});
    if (tp["angle_step_deg"]) spec.top_step = step(tp["angle_step_deg"], k + ".top.angle_step_deg");
    if (tp["depth"]) spec.top_depth = r.positive(tp["depth"], k + ".top.depth");
  }
}

// geometry.robot.fingers: {links: [a, b], max_opening: m, approach_margin: d}.
// A finger may be several links ([[finger, tip], [finger, tip]]). Without
// max_opening, it is read from the fingers' prismatic joints. Needs the grasp
// convention (the closing axis), so it runs after it.
void read_fingers(const Reader& r, const YAML::Node& fn, const std::string& key, World& w,
                  const std::filesystem::path& urdf, const RobotLoadOptions& ro) {
  const std::string k = key + ".fingers";
  r.only_keys(fn, k, {"links", "max_opening", "approach_margin"});
  Fingers f;
  const auto links = fn["links"];
  if (!links || !links.IsSequence() || links.size() != 2) r.fail(k + ".links", "expected two finger links (a link, or a list of links, each)");
  if (fn["max_opening"]) f.max_opening = r.positive(fn["max_opening"], k + ".max_opening");
  if (fn["approach_margin"]) {
    f.approach_margin = r.number(fn["approach_margin"], k + ".approach_margin");
    if (f.approach_margin < 0.0) r.fail(k + ".approach_margin", "expected a distance >= 0 (m)");
  }
  const Eigen::Vector3d c = Eigen::Vector3d::Unit(w.grasp.closing_axis);
  const Eigen::Vector3d ax = Eigen::Vector3d::Unit(w.grasp.approach_axis);
  const Eigen::Isometry3d tool_inv = w.robot.tool_offset().inverse();
  double gap = 0.0;
  int sides[2] = {0, 0};
  std::array<std::string, 2> tips;
  for (std::size_t i = 0; i < 2; ++i) {
    std::vector<std::string> names;
    if (links[i].IsSequence()) {
      for (std::size_t n = 0; n < links[i].size(); ++n) names.push_back(r.string(links[i][n], k + ".links"));
      if (names.empty()) r.fail(k + ".links", "a finger needs at least one link");
    } else {
      names.push_back(r.string(links[i], k + ".links"));
    }
    // Each finger lies on one side of the closing axis; its inner face (the
    // innermost of its links' shapes) is the gap's edge on that side.
    int side = 0;
    double inner = std::numeric_limits<double>::infinity();
    for (const auto& name : names) {
      const auto b = w.robot.body_index(name);
      if (b == w.robot.bodies().size()) r.fail(k + ".links", "'" + name + "' is not a link with collision geometry on the robot");
      const Body& body = w.robot.bodies()[b];
      if (body.frame != w.robot.dof())
        r.fail(k + ".links", "finger '" + name + "' does not move with the tool (it is on another chain frame)");
      for (const Shape& s : body.shapes) {
        const Eigen::Isometry3d t = tool_inv * s.pose;
        double lo = 0.0, hi = 0.0;
        detail::extent_along(s, t, c, lo, hi);
        const double centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
        // How far behind the tool point the finger reaches (a top grasp's depth).
        double alo = 0.0, ahi = 0.0;
        detail::extent_along(s, t, ax, alo, ahi);
        f.reach = std::max(f.reach, -alo);
        const int sd = centre > 0.0 ? 1 : -1;
        if (side != 0 && sd != side) r.fail(k + ".links", "finger '" + name + "' has shapes on both sides of the closing axis");
        side = sd;
        inner = std::min(inner, sd * centre - half);
      }
      f.bodies.push_back(b);
      w.gripper_body[b] = true;  // the fingers touch the held object by design
    }
    if (inner <= 0.0) r.fail(k + ".links", "finger '" + names.front() + "' crosses the closing axis: no gap between the fingers");
    while (f.side.size() < f.bodies.size()) f.side.push_back(side);
    sides[i] = side;
    gap += inner;
    tips[i] = names.back();  // the gripping link: the last one listed (a finger's tip)
  }
  if (sides[0] == sides[1]) r.fail(k + ".links", "both fingers are on the same side of the closing axis");
  f.rest_opening = gap;
  if (!fn["max_opening"]) {
    // Measured at the tips' shapes, at the limits of the joints that drive
    // them: how much wider than now they open.
    try {
      const auto m = detail::measure_opening(urdf, ro, w.robot.tool_link(), tips, {sides[0], sides[1]}, c);
      f.max_opening = gap + std::max(0.0, m.open - m.rest);
      f.driving_joints = m.joints;
    } catch (const GeometryError& e) {
      r.fail(k + ".max_opening", std::string("missing, and ") + e.what());
    }
  }
  if (!(f.max_opening > 0.0)) r.fail(k + ".max_opening", "the fingers cannot open");
  w.fingers = f;
}

}  // namespace

namespace {
// geometry.robot, or one arm of it (the arm's keys over the robot's): the
// chain, its bodies' checks and its home into w.
struct RobotRead {
  RobotLoadOptions ro;
  std::filesystem::path urdf;
};
// `inherited`: the keys an arm takes from geometry.robot (read_arm_specs),
// named there in errors; the others under `key`.
RobotRead read_robot(const Reader& r, const YAML::Node& rb, const std::string& key, const std::filesystem::path& gfile,
                     const PackagePaths& packages, World& w, const std::set<std::string>& inherited = {}) {
  RobotLoadOptions ro;
  ro.packages = packages;
  const auto at = [&](const std::string& sub) {
    return (inherited.count(sub) ? std::string("geometry.robot") : key) + "." + sub;
  };
  const auto urdf_path = relative_to(gfile, r.string(rb["urdf"], at("urdf")));
  w.inputs.push_back(urdf_path);
  // SRDF: read against the URDF (what it lacks is skipped, with a warning
  // on the World), then the planning group gives the chain, its end
  // effector the tool, a group_state the frozen joints.
  std::optional<Srdf> srdf;
  std::optional<UrdfInfo> info;
  std::map<std::string, double> state_values;
  std::string state_name;
  std::string base_link, tool_link;
  try {
    info = RobotModel::inspect(urdf_path);
  } catch (const GeometryError& e) {
    r.fail(key, e.what());
  }
  w.warnings = info->warnings;
  if (const auto sf = rb["srdf"]) {
    try {
      w.inputs.push_back(relative_to(gfile, r.string(sf, at("srdf"))));
      srdf = read_srdf(w.inputs.back());
      (void)check_srdf(*srdf, *info);
    } catch (const GeometryError& e) {
      r.fail(at("srdf"), e.what());
    }
    w.warnings.insert(w.warnings.end(), srdf->warnings.begin(), srdf->warnings.end());
    base_link = info->root;
    if (const auto gn = rb["group"]) {
      const auto name = r.string(gn, at("group"));
      if (!srdf->group(name)) {
        if (const SrdfSkipped* sk = srdf->skipped_element(SrdfSkipped::Kind::group, name))
          r.fail(at("group"), "'" + name + "' was skipped: " + sk->reason);
        std::string names;
        for (const auto& gr : srdf->groups) names += (names.empty() ? "" : ", ") + gr.name;
        r.fail(at("group"), "'" + name + "' is not a group of " + srdf->file.string() + " (groups: " + names + ")");
      }
      PlanningChain chain;
      try {
        chain = planning_chain(*srdf, *info, name);
      } catch (const GeometryError& e) {
        r.fail(at("group"), e.what());
      }
      ro.group_joints = chain.joints;
      tool_link = chain.tool;
    }
    if (const auto st = rb["state"]) {
      state_name = r.string(st, at("state"));
      const auto* gs = srdf->group_state(state_name);
      if (!gs) {
        if (const SrdfSkipped* sk = srdf->skipped_element(SrdfSkipped::Kind::group_state, state_name))
          r.fail(at("state"), "'" + state_name + "' was skipped: " + sk->reason);
        r.fail(at("state"), "'" + state_name + "' is not a group_state of " + srdf->file.string());
      }
      state_values = gs->joints;
    }
  } else {
    for (const char* k : {"group", "state"})
      if (rb[k]) r.fail(key + "." + k, "needs " + key + ".srdf (a group or state of an SRDF)");
  }
  if (const auto fj = rb["fixed_joints"]) {
    if (!fj.IsMap()) r.fail(at("fixed_joints"), "expected a mapping joint: value");
    for (const auto& kv : fj)
      ro.fixed_joints[kv.first.as<std::string>()] =
          r.number(kv.second, at("fixed_joints") + "." + kv.first.as<std::string>());
  }
  // A group joint keeps moving even when the state gives it a value (that
  // value is its home, below).
  if (ro.group_joints)
    for (const auto& j : *ro.group_joints)
      if (!(rb["fixed_joints"] && rb["fixed_joints"][j])) ro.fixed_joints.erase(j);
  if (rb["base_link"] || base_link.empty()) base_link = r.string(rb["base_link"], at("base_link"));
  if (rb["tool_link"] || tool_link.empty()) tool_link = r.string(rb["tool_link"], at("tool_link"));
  // The state freezes the joints that do not move (the other arm, the head,
  // the torso); those of the moving chain start at its values instead. A
  // value outside the joint's limits is an error, never clamped.
  if (!state_values.empty()) {
    std::set<std::string> moving;
    if (ro.group_joints) {
      moving.insert(ro.group_joints->begin(), ro.group_joints->end());
    } else {
      for (const auto& j : info->path(base_link, tool_link).value_or(std::vector<std::string>{}))
        moving.insert(j);
    }
    for (const auto& [j, v] : state_values) {
      const UrdfJointInfo* ji = info->joint(j);
      // A virtual joint of the SRDF (the PR2's world_joint) is no joint of
      // the chain's model; the robot's base pose stands for it.
      if (ji == nullptr || moving.contains(j) || ro.fixed_joints.contains(j)) continue;
      const bool bounded = ji->has_limits && (ji->type == "revolute" || ji->type == "prismatic");
      if (bounded && !(v >= ji->lower - kLimitTolerance && v <= ji->upper + kLimitTolerance))
        r.fail(at("state"), "group_state '" + state_name + "' puts joint '" + j + "' at " + number_text(v) +
                                   ", outside its limits [" + number_text(ji->lower) + ", " + number_text(ji->upper) + "]");
      ro.fixed_joints[j] = bounded ? std::clamp(v, ji->lower, ji->upper) : v;  // by at most the tolerance
    }
  }
  if (const auto to = rb["tool_offset"]) {
    r.only_keys(to, at("tool_offset"), {"xyz", "rpy"});
    ro.tool_offset = pose_from_xyz_rpy(
        to["xyz"] ? r.vec3(to["xyz"], at("tool_offset") + ".xyz") : Eigen::Vector3d::Zero(),
        to["rpy"] ? r.vec3(to["rpy"], at("tool_offset") + ".rpy") : Eigen::Vector3d::Zero());
  }
  if (const auto rl = rb["rail"]) {
    // A prismatic joint the whole robot slides on (a mobile base on a rail),
    // before the URDF's first joint.
    const std::string k = at("rail");
    r.only_keys(rl, k, {"name", "axis", "limits"});
    Joint j;
    j.name = rl["name"] ? r.string(rl["name"], k + ".name") : std::string("rail");
    j.type = Joint::Type::prismatic;
    j.axis = r.vec3(rl["axis"], k + ".axis");
    if (j.axis.norm() < 1e-9) r.fail(k + ".axis", "must not be zero");
    j.axis.normalize();
    const auto lim = r.numbers(rl["limits"], k + ".limits", 2);
    j.lower = lim[0];
    j.upper = lim[1];
    if (!(j.lower < j.upper)) r.fail(k + ".limits", "expected [lower, upper] with lower < upper");
    ro.base_joints.push_back(j);
  }
  try {
    w.robot = RobotModel::load(urdf_path, base_link, tool_link, ro);
  } catch (const GeometryError& e) {
    r.fail(key, e.what());
  }
  if (w.robot.dof() == 0) r.fail(key, "the chain from base_link to tool_link has no movable joint");
  if (const auto bp = rb["base_pose"]) {
    r.only_keys(bp, at("base_pose"), {"xyz", "rpy"});
    w.base_pose = pose_from_xyz_rpy(bp["xyz"] ? r.vec3(bp["xyz"], at("base_pose") + ".xyz") : Eigen::Vector3d::Zero(),
                                    bp["rpy"] ? r.vec3(bp["rpy"], at("base_pose") + ".rpy") : Eigen::Vector3d::Zero());
  }
  w.gripper_body.assign(w.robot.bodies().size(), false);
  if (const auto gl = rb["gripper_links"]) {
    if (!gl.IsSequence()) r.fail(at("gripper_links"), "expected a list of link names");
    for (std::size_t i = 0; i < gl.size(); ++i) {
      const auto name = r.string(gl[i], at("gripper_links"));
      const auto b = w.robot.body_index(name);
      if (b == w.robot.bodies().size())
        r.fail(at("gripper_links"), "'" + name + "' is not a link with collision geometry on the robot");
      w.gripper_body[b] = true;
    }
  }
  if (srdf)
    for (const auto& p : srdf->disabled) {
      const auto ia = w.robot.body_index(p.link1), ib = w.robot.body_index(p.link2);
      if (ia < w.robot.bodies().size() && ib < w.robot.bodies().size()) w.disabled_pairs.emplace_back(ia, ib);
    }
  if (const auto dc = rb["disable_collisions"]) read_skip_list(r, dc, at("disable_collisions"), w.robot, w.disabled_pairs);
  if (const auto cs = rb["collision_skip"]) {
    const auto path = relative_to(gfile, r.string(cs, at("collision_skip")));
    YAML::Node skip = load_yaml(path, "collision skip file");
    Reader sr{path.string(), path, nullptr};
    if (!skip.IsMap() || !skip["disable_collisions"]) sr.fail("disable_collisions", "missing");
    read_skip_list(sr, skip["disable_collisions"], "disable_collisions", w.robot, w.disabled_pairs);
  }
  if (const auto cp = rb["capsules"]) {
    if (!cp.IsScalar() || (cp.Scalar() != "true" && cp.Scalar() != "false"))
      r.fail(at("capsules"), "expected true or false");
    w.capsules = cp.Scalar() == "true";
  }
  // The home: every value inside its joint's limits (a continuous joint's
  // angle wrapped into [-pi, pi)), or an error naming the joint.
  auto home_value = [&](const Joint& j, double v, const std::string& k, const std::string& said) {
    if (j.wraps()) return wrap_angle(v);
    if (!(v >= j.lower - kLimitTolerance && v <= j.upper + kLimitTolerance))
      r.fail(k, said + "joint '" + j.name + "' at " + number_text(v) + ", outside its limits [" + number_text(j.lower) +
                    ", " + number_text(j.upper) + "]");
    return std::clamp(v, j.lower, j.upper);  // by at most the tolerance
  };
  if (const auto h = rb["home"]; h && h.IsScalar()) {
    // The name of an SRDF group_state that gives every moving joint.
    const auto name = r.string(h, at("home"));
    const SrdfGroupState* gs = srdf ? srdf->group_state(name) : nullptr;
    if (!gs) {
      if (!srdf) r.fail(at("home"), "a list of joint values, or a group_state name with " + at("srdf"));
      if (const SrdfSkipped* sk = srdf->skipped_element(SrdfSkipped::Kind::group_state, name))
        r.fail(at("home"), "'" + name + "' was skipped: " + sk->reason);
      r.fail(at("home"), "'" + name + "' is not a group_state of " + srdf->file.string());
    }
    for (const auto& j : w.robot.joints()) {
      auto it = gs->joints.find(j.name);
      if (it == gs->joints.end()) r.fail(at("home"), "group_state '" + name + "' gives no value for joint '" + j.name + "'");
      w.home.push_back(home_value(j, it->second, at("home"), "group_state '" + name + "' puts "));
    }
  } else if (h) {
    const auto values = r.numbers(h, at("home"), w.robot.dof());
    for (std::size_t i = 0; i < values.size(); ++i)
      w.home.push_back(home_value(w.robot.joints()[i], values[i], at("home"), ""));
  } else {
    // A moving joint the state names starts there, the others at 0 (clamped
    // into their limits: no value was given).
    for (const auto& j : w.robot.joints()) {
      auto it = state_values.find(j.name);
      if (it != state_values.end())
        w.home.push_back(home_value(j, it->second, at("state"), "group_state '" + state_name + "' puts "));
      else
        w.home.push_back(j.clamp(0.0));
    }
  }
  return {ro, urdf_path};
}

// One arm of geometry.robot.arms: its name, the robot's keys with the
// arm's over them (fixed_joints merged), and what only an arm has.
struct ArmSpec {
  std::string name, key;
  YAML::Node merged;
  std::set<std::string> inherited;  // merged's keys that only geometry.robot gives
  std::optional<Eigen::Vector2d> approach_from;
  double grasp_shift = 0.0;
};

std::vector<ArmSpec> read_arm_specs(const Reader& r, const YAML::Node& rb, const YAML::Node& root) {
  const auto list = rb["arms"];
  std::vector<std::string> scene_arms;
  if (const auto ra = root["robot"]; ra && ra.IsMap() && ra["arms"] && ra["arms"].IsSequence())
    for (const auto& a : ra["arms"])
      if (a.IsMap() && a["name"] && a["name"].IsScalar()) scene_arms.push_back(a["name"].Scalar());
  if (!list) {
    if (!scene_arms.empty())
      r.fail("geometry.robot", "the scenario's robot has arms (robot.arms) but the geometry one chain: give each arm in "
                               "geometry.robot.arms (docs/geometry.md, \"Arms\")");
    return {};
  }
  const std::string k = "geometry.robot.arms";
  if (!list.IsSequence() || list.size() < 2 || list.size() > 4) r.fail(k, "expected a list of 2 to 4 arms");
  std::vector<ArmSpec> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node a = list[i];
    const std::string ki = k + "[" + std::to_string(i) + "]";
    r.only_keys(a, ki, {"name", "urdf", "srdf", "group", "state", "base_link", "tool_link", "tool_offset", "base_pose",
                        "fixed_joints", "gripper_links", "disable_collisions", "home", "fingers", "approach_from",
                        "grasp_shift"});
    ArmSpec spec;
    spec.name = r.string(a["name"], ki + ".name");
    for (const auto& o : out)
      if (o.name == spec.name) r.fail(ki + ".name", "duplicate arm '" + spec.name + "'");
    spec.key = k + "." + spec.name;
    spec.merged = YAML::Clone(rb);
    spec.merged.remove("arms");
    for (const auto& kv : spec.merged) spec.inherited.insert(kv.first.as<std::string>());
    for (const auto& kv : a) {
      const auto key = kv.first.as<std::string>();
      if (key == "name" || key == "approach_from" || key == "grasp_shift") continue;
      spec.inherited.erase(key);
      if (key == "fixed_joints" && rb["fixed_joints"] && rb["fixed_joints"].IsMap() && kv.second.IsMap()) {
        YAML::Node fj = YAML::Clone(rb["fixed_joints"]);
        for (const auto& j : kv.second) fj[j.first.as<std::string>()] = j.second;
        spec.merged["fixed_joints"] = fj;
      } else {
        spec.merged[key] = YAML::Clone(kv.second);
      }
    }
    if (a["approach_from"]) {
      const auto v = r.numbers(a["approach_from"], spec.key + ".approach_from", 2);
      spec.approach_from = Eigen::Vector2d(v[0], v[1]);
    }
    if (a["grasp_shift"]) spec.grasp_shift = r.number(a["grasp_shift"], spec.key + ".grasp_shift");
    out.push_back(std::move(spec));
  }
  std::vector<std::string> names;
  for (const auto& o : out) names.push_back(o.name);
  if (names != scene_arms) {
    auto text = [](const std::vector<std::string>& v) {
      std::string t;
      for (const auto& n : v) t += (t.empty() ? "" : ", ") + n;
      return "[" + t + "]";
    };
    r.fail(k, "arms " + text(names) + " are not the scenario's robot.arms " + text(scene_arms) +
                  " (the same names, in the same order)");
  }
  return out;
}

// Arms of one robot: no joint moves in two of them; each arm's bodies that
// another arm moves are foreign to it (that arm is checked where it stands).
void link_arms(const Reader& r, const std::vector<std::shared_ptr<World>>& arms) {
  for (std::size_t a = 0; a < arms.size(); ++a)
    for (std::size_t b = a + 1; b < arms.size(); ++b)
      for (const auto& ja : arms[a]->robot.joints())
        for (const auto& jb : arms[b]->robot.joints())
          if (ja.name == jb.name && arms[a]->robot.name() == arms[b]->robot.name())
            r.fail("geometry.robot.arms", "arms '" + arms[a]->arm_name + "' and '" + arms[b]->arm_name +
                                              "' both move joint '" + ja.name + "' (an arm's chain is its own)");
  std::vector<const World*> peers;
  for (const auto& aw : arms) peers.push_back(aw.get());
  for (const auto& aw : arms) {
    aw->peers = peers;
    const auto& bodies = aw->robot.bodies();
    aw->foreign_body.assign(bodies.size(), false);
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      if (bodies[i].frame != 0) continue;
      for (const auto& other : arms) {
        if (other == aw || other->robot.name() != aw->robot.name()) continue;
        const auto j = other->robot.body_index(bodies[i].link);
        if (j < other->robot.bodies().size() && other->robot.bodies()[j].frame != 0) aw->foreign_body[i] = true;
      }
    }
  }
}

// geometry.handoffs: {NODE: {xyz}} (where a handed object's bottom is), NODE a location or an intermediate
// node of the scenario's location graph.
void read_handoff_sites(const Reader& r, const YAML::Node& hs, const YAML::Node& root, std::vector<Location>& out) {
  if (!hs) return;
  const std::string k = "geometry.handoffs";
  if (!hs.IsMap()) r.fail(k, "expected a mapping from node name to {xyz}");
  std::set<std::string> nodes;
  if (const auto ls = root["locations"]; ls && ls.IsSequence())
    for (const auto& l : ls)
      if (l.IsMap() && l["name"] && l["name"].IsScalar()) nodes.insert(l["name"].Scalar());
  if (const auto lg = root["location_graph"]; lg && lg.IsMap() && lg["intermediate"] && lg["intermediate"].IsSequence())
    for (const auto& n : lg["intermediate"])
      if (n.IsScalar()) nodes.insert(n.Scalar());
  if (!root["location_graph"]) nodes.insert("I");  // the default graph's one intermediate node (docs/scenarios.md)
  for (const auto& kv : hs) {
    const auto name = kv.first.as<std::string>();
    const std::string kn = k + "." + name;
    if (!nodes.contains(name)) r.fail(kn, "not a node of the scenario (a location or an intermediate node)");
    r.only_keys(kv.second, kn, {"xyz"});
    Location l;
    l.name = name;
    l.pose = pose_from_xyz_rpy(r.vec3(kv.second["xyz"], kn + ".xyz"), Eigen::Vector3d::Zero());
    out.push_back(l);
  }
}
}  // namespace

namespace {
std::shared_ptr<const World> load_world_unchecked(const YAML::Node& root, const std::filesystem::path& scenario_file,
                                                  const LoadOptions& options) {
  auto world = std::make_shared<World>();
  World& w = *world;
  w.source = scenario_file;
  Reader r{scenario_file.string(), scenario_file, nullptr};
  if (!root.IsMap()) r.fail("(top level)", "expected a mapping");
  if (root["name"] && root["name"].IsScalar()) w.scenario_name = root["name"].Scalar();

  // Task-level names (ltlmp::scene owns their full validation).
  const YAML::Node locs = root["locations"];
  if (!locs || !locs.IsSequence() || locs.size() == 0) r.fail("locations", "expected a non-empty list of locations");
  std::vector<std::string> location_names;
  for (std::size_t i = 0; i < locs.size(); ++i) {
    const std::string k = "locations[" + std::to_string(i) + "]";
    if (!locs[i].IsMap()) r.fail(k, "expected a mapping with a name");
    location_names.push_back(r.string(locs[i]["name"], k + ".name"));
  }
  std::vector<std::pair<std::string, std::string>> object_at;
  if (const YAML::Node objs = root["objects"]) {
    if (!objs.IsSequence()) r.fail("objects", "expected a list");
    for (std::size_t i = 0; i < objs.size(); ++i) {
      const std::string k = "objects[" + std::to_string(i) + "]";
      if (!objs[i].IsMap()) r.fail(k, "expected a mapping with name and at");
      object_at.emplace_back(r.string(objs[i]["name"], k + ".name"), r.string(objs[i]["at"], k + ".at"));
    }
  }

  YAML::Node g = root["geometry"];
  if (!g) r.fail("geometry", "missing: this scenario has no geometry (task-level only)");
  std::filesystem::path gfile = scenario_file;  // relative paths resolve against the file they are written in
  if (g.IsMap() && g["include"]) {
    if (g.size() != 1) r.fail("geometry.include", "include must be the only key of geometry");
    gfile = relative_to(scenario_file, r.string(g["include"], "geometry.include"));
    g = load_yaml(gfile, "geometry include file");
    if (g.IsMap() && g["geometry"]) g = g["geometry"];
    r.file = gfile.string();
    if (g.IsMap() && g["include"]) r.fail("geometry.include", "nested includes are not supported");
  }
  r.only_keys(g, "geometry", {"robot", "obstacles", "locations", "objects", "grasp", "padding", "collision", "packages", "handoffs"});
  r.referrer = gfile;
  PackagePaths packages;
  if (const auto pk = g["packages"]) {
    if (!pk.IsMap()) r.fail("geometry.packages", "expected a mapping NAME: folder");
    for (const auto& kv : pk)
      packages.packages[kv.first.as<std::string>()] = std::filesystem::absolute(
          relative_to(gfile, r.string(kv.second, "geometry.packages." + kv.first.as<std::string>())));
  }
  for (const auto& d : options.package_paths) packages.search.push_back(d);
  packages.add_ros_package_path();
  r.packages = &packages;
  if (const auto cm = g["collision"]) {
    const auto v = r.string(cm, "geometry.collision");
    if (v != "convex" && v != "exact") r.fail("geometry.collision", "expected convex or exact, got '" + v + "'");
    w.collision = v == "exact" ? MeshCheck::exact : MeshCheck::convex;
  }
  if (options.collision) w.collision = *options.collision;
  if (const auto pd = g["padding"]) {
    w.padding = r.number(pd, "geometry.padding");
    if (w.padding < 0.0) r.fail("geometry.padding", "expected a distance >= 0 (m), got " + pd.Scalar());
  }
  if (options.padding) {
    if (!(*options.padding >= 0.0) || !std::isfinite(*options.padding))
      throw GeometryError("padding must be a distance >= 0 (m), got " + number_text(*options.padding));
    w.padding = *options.padding;
  }

  // Robot: one chain, or one per arm (robot.arms).
  const YAML::Node rb = g["robot"];
  if (!rb) r.fail("geometry.robot", "missing");
  r.only_keys(rb, "geometry.robot",
              {"urdf", "srdf", "group", "state", "rail", "base_link", "tool_link", "tool_offset", "base_pose", "fixed_joints",
               "gripper_links", "disable_collisions", "collision_skip", "home", "capsules", "fingers", "arms"});
  std::vector<ArmSpec> specs = read_arm_specs(r, rb, root);
  std::vector<RobotRead> reads;
  std::vector<World> arm_robots(specs.empty() ? 1 : specs.size());
  for (std::size_t a = 0; a < arm_robots.size(); ++a)
    reads.push_back(specs.empty() ? read_robot(r, rb, "geometry.robot", gfile, packages, arm_robots[a])
                                  : read_robot(r, specs[a].merged, specs[a].key, gfile, packages, arm_robots[a],
                                               specs[a].inherited));

  // The files read, once each (several arms read one URDF).
  w.inputs = {scenario_file};
  if (gfile != scenario_file) w.inputs.push_back(gfile);
  for (const auto& rob : arm_robots)
    for (const auto& f : rob.inputs)
      if (std::find(w.inputs.begin(), w.inputs.end(), f) == w.inputs.end()) w.inputs.push_back(f);
  // The robot description's warnings, once each (several arms read one SRDF).
  for (const auto& rob : arm_robots)
    for (const auto& text : rob.warnings)
      if (std::find(w.warnings.begin(), w.warnings.end(), text) == w.warnings.end()) w.warnings.push_back(text);

  // Obstacles.
  if (const auto obs = g["obstacles"]) {
    if (!obs.IsSequence()) r.fail("geometry.obstacles", "expected a list");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < obs.size(); ++i) {
      const std::string k = "geometry.obstacles[" + std::to_string(i) + "]";
      r.only_keys(obs[i], k, {"name", "box", "cylinder", "sphere", "mesh", "scale", "xyz", "rpy", "padding"});
      Obstacle o;
      o.name = r.string(obs[i]["name"], k + ".name");
      if (!seen.insert(o.name).second) r.fail(k + ".name", "duplicate obstacle '" + o.name + "'");
      o.shape = r.shape(obs[i], k);
      o.shape.pose = pose_from_xyz_rpy(obs[i]["xyz"] ? r.vec3(obs[i]["xyz"], k + ".xyz") : Eigen::Vector3d::Zero(),
                                       obs[i]["rpy"] ? r.vec3(obs[i]["rpy"], k + ".rpy") : Eigen::Vector3d::Zero());
      if (const auto pd = obs[i]["padding"]) {
        o.padding = r.number(pd, k + ".padding");
        if (*o.padding < 0.0) r.fail(k + ".padding", "expected a distance >= 0 (m), got " + pd.Scalar());
      }
      w.obstacles.push_back(o);
    }
  }

  // Locations: one pose per task-level location.
  const auto gl = g["locations"];
  if (!gl || !gl.IsMap()) r.fail("geometry.locations", "expected a mapping from location name to {xyz, yaw}");
  for (const auto& kv : gl) {
    const auto name = kv.first.as<std::string>();
    if (std::find(location_names.begin(), location_names.end(), name) == location_names.end())
      r.fail("geometry.locations." + name, "not a location of the scenario");
  }
  for (const auto& name : location_names) {
    const std::string k = "geometry.locations." + name;
    const auto n = gl[name];
    if (!n) r.fail(k, "missing: every location needs a pose");
    r.only_keys(n, k, {"xyz", "yaw"});
    Location l;
    l.name = name;
    l.pose = pose_from_xyz_rpy(r.vec3(n["xyz"], k + ".xyz"),
                               {0.0, 0.0, n["yaw"] ? r.number(n["yaw"], k + ".yaw") : 0.0});
    w.locations.push_back(l);
  }

  // Objects: one shape per task-level object.
  const auto go = g["objects"];
  if (!object_at.empty() && (!go || !go.IsMap()))
    r.fail("geometry.objects", "expected a mapping from object name to its shape");
  if (go) {
    if (!go.IsMap()) r.fail("geometry.objects", "expected a mapping from object name to its shape");
    for (const auto& kv : go) {
      const auto name = kv.first.as<std::string>();
      if (std::none_of(object_at.begin(), object_at.end(), [&](const auto& p) { return p.first == name; }))
        r.fail("geometry.objects." + name, "not an object of the scenario");
    }
  }
  w.initial.placement.assign(object_at.size(), WorldState::nowhere);
  for (std::size_t i = 0; i < object_at.size(); ++i) {
    const auto& [name, at] = object_at[i];
    const std::string k = "geometry.objects." + name;
    const auto n = go[name];
    if (!n) r.fail(k, "missing: every object needs a shape");
    r.only_keys(n, k, {"box", "cylinder", "sphere", "mesh", "scale", "grasp_height", "approach", "grasps"});
    ObjectModel om{name, r.shape(n, k), std::nullopt, {}, {}};
    // A mesh object's frame is the centre of its bounds (z up), as for the
    // primitives: resting poses, grasp points and widths all assume it.
    if (om.shape.kind == Shape::Kind::mesh) om.shape.pose.translation() = -om.shape.mesh->bounds.center();
    if (const auto gh = n["grasp_height"]) {
      om.grasp_height = r.positive(gh, k + ".grasp_height");
      if (*om.grasp_height >= om.shape.height())
        r.fail(k + ".grasp_height", "must be below the object's top (height " + number_text(om.shape.height()) + " m)");
    }
    w.objects.push_back(std::move(om));
    const auto li = w.location_index(at);
    if (!li) r.fail("objects[" + std::to_string(i) + "].at", "unknown location '" + at + "'");
    w.initial.placement[i] = static_cast<int>(*li);
  }

  // Grasp convention.
  if (const auto gr = g["grasp"]) {
    const std::string k = "geometry.grasp";
    r.only_keys(gr, k, {"approach_axis", "closing_axis", "pregrasp_distance", "lift", "clearance",
                        "yaw_offsets_deg", "approach_from", "approach_direction", "max_solutions",
                        "restarts", "min_separation", "approach", "grasps", "contact"});
    auto& gc = w.grasp;
    if (gr["approach_axis"]) gc.approach_axis = r.axis(gr["approach_axis"], k + ".approach_axis");
    if (gr["closing_axis"]) gc.closing_axis = r.axis(gr["closing_axis"], k + ".closing_axis");
    if (gc.approach_axis == gc.closing_axis) r.fail(k + ".closing_axis", "must differ from approach_axis");
    if (gr["pregrasp_distance"]) gc.pregrasp_distance = r.positive(gr["pregrasp_distance"], k + ".pregrasp_distance");
    if (gr["lift"]) gc.lift = r.positive(gr["lift"], k + ".lift");
    if (gr["clearance"]) gc.clearance = r.positive(gr["clearance"], k + ".clearance");
    if (gr["yaw_offsets_deg"]) {
      gc.yaw_offsets.clear();
      for (double d : r.numbers(gr["yaw_offsets_deg"], k + ".yaw_offsets_deg", 0)) gc.yaw_offsets.push_back(d * std::numbers::pi / 180.0);
      if (gc.yaw_offsets.empty()) r.fail(k + ".yaw_offsets_deg", "expected at least one angle");
      // The earlier key: side candidates at exactly these offsets.
      if (gr["grasps"] && gr["grasps"]["side"] && gr["grasps"]["side"]["angle_step_deg"])
        r.fail(k + ".yaw_offsets_deg", "give either yaw_offsets_deg or grasps.side.angle_step_deg, not both");
      gc.spec.side_offsets = gc.yaw_offsets;
    }
    if (const auto ct = gr["contact"]) {
      const auto v = r.string(ct, k + ".contact");
      if (v != "centre" && v != "center" && v != "surface")
        r.fail(k + ".contact", "expected centre or surface, got '" + v + "'");
      gc.surface = v == "surface";
    }
    read_grasp_spec(r, gr, k, gc.spec);
    if (gr["approach_from"]) {
      auto v = r.numbers(gr["approach_from"], k + ".approach_from", 2);
      gc.approach_from = {v[0], v[1]};
    }
    if (gr["approach_direction"]) {
      auto v = r.numbers(gr["approach_direction"], k + ".approach_direction", 2);
      if (std::hypot(v[0], v[1]) < 1e-9) r.fail(k + ".approach_direction", "must not be zero");
      gc.approach_direction = Eigen::Vector2d(v[0], v[1]);
    }
    if (gr["max_solutions"]) gc.max_solutions = static_cast<std::size_t>(r.positive(gr["max_solutions"], k + ".max_solutions"));
    if (gr["restarts"]) gc.restarts = static_cast<int>(r.positive(gr["restarts"], k + ".restarts"));
    if (gr["min_separation"]) gc.min_separation = r.number(gr["min_separation"], k + ".min_separation");
  }

  const bool approach_from_given = g["grasp"] && g["grasp"]["approach_from"];
  // Each object's grasps to try: its own keys over geometry.grasp's.
  for (std::size_t i = 0; i < w.objects.size(); ++i) {
    ObjectModel& om = w.objects[i];
    om.spec = w.grasp.spec;
    read_grasp_spec(r, go[om.name], "geometry.objects." + om.name, om.spec);
  }

  // Each arm's World: the scene above with the arm's robot, home, fingers
  // and grasp convention.
  std::vector<std::shared_ptr<World>> arms;
  for (std::size_t a = 0; a < arm_robots.size(); ++a) {
    auto aw = std::make_shared<World>(w);
    World& x = *aw;
    World& rob = arm_robots[a];
    x.robot = std::move(rob.robot);
    x.base_pose = rob.base_pose;
    x.gripper_body = std::move(rob.gripper_body);
    x.disabled_pairs = std::move(rob.disabled_pairs);
    x.capsules = rob.capsules;
    x.home = std::move(rob.home);
    const std::string key = specs.empty() ? std::string("geometry.robot") : specs[a].key;
    const YAML::Node node = specs.empty() ? rb : specs[a].merged;
    if (!approach_from_given) x.grasp.approach_from = x.base_pose.translation().head<2>();
    if (!specs.empty()) {
      x.arm_name = specs[a].name;
      x.arm_index = a;
      if (specs[a].approach_from) x.grasp.approach_from = *specs[a].approach_from;
      x.grasp_shift = specs[a].grasp_shift;
      for (const auto& o : x.objects) {
        const double h = o.shape.height(), at = o.grasp_height.value_or(0.5 * h) + x.grasp_shift;
        if (!(at > 0.0 && at < h))
          r.fail(key + ".grasp_shift", "grasps " + o.name + " at " + number_text(at) + " m, outside its height (" +
                                           number_text(h) + " m)");
      }
    }
    if (const auto fn = node["fingers"]) read_fingers(r, fn, key, x, reads[a].urdf, reads[a].ro);
    // The grasps depend on the arm: its fingers' reach and its grasp_shift.
    for (std::size_t o = 0; o < x.objects.size(); ++o) x.objects[o].grasps = object_grasps(x, o);
    arms.push_back(std::move(aw));
  }
  if (!specs.empty()) link_arms(r, arms);

  // Every start configuration must be free in the initial world (the other
  // arms at theirs).
  for (const auto& aw : arms) {
    if (!options.check_home) break;
    World& x = *aw;
    const std::string key = specs.empty() ? std::string("geometry.robot") : specs[x.arm_index].key;
    WorldState start = x.initial;
    for (const auto& other : arms)
      if (other != aw) start.others.push_back({other->arm_index, other->home, std::nullopt});
    CollisionScene exact(x, 0.0, MeshCheck::exact), padded(x);
    exact.set_state(start);
    padded.set_state(start);
    if (auto c = exact.first_contact(x.home))
      r.fail(key + ".home", "the start configuration is in collision (" + c->first + " vs " + c->second + ")");
    if (auto c = padded.first_contact(x.home)) {
      const bool self = c->second.rfind("robot:", 0) == 0;
      if (self)  // only the hulls touch: the exact meshes do not (checked above)
        r.fail(key + ".home", "the start configuration is in collision as convex hulls (" + c->first + " vs " +
                                  c->second + "): disable the pair (SRDF disable_collisions) or use collision: exact");
      r.fail(key + ".home", "the start configuration is closer than the padding (" + number_text(x.padding) +
                                " m) to an obstacle (" + c->first + " vs " + c->second +
                                "): move it or lower geometry.padding");
    }
  }
  if (!specs.empty()) read_handoff_sites(r, g["handoffs"], root, w.handoff_sites);
  else if (g["handoffs"]) r.fail("geometry.handoffs", "needs geometry.robot.arms (handoffs are between arms)");
  for (auto& aw : arms) aw->handoff_sites = w.handoff_sites;
  if (options.compute_images)
    for (auto& aw : arms) detail::compute_images(*aw, r.file, specs.empty());
  if (specs.empty()) return arms.front();
  // Some arm must grasp some object at every location.
  if (options.compute_images && !w.objects.empty())
    for (std::size_t l = 0; l < w.locations.size(); ++l)
      if (std::none_of(arms.begin(), arms.end(), [&](const auto& aw) {
            return std::any_of(aw->images[l].begin(), aw->images[l].end(),
                               [](const GraspImages& im) { return !im.grasp_pre.empty(); });
          }))
        r.fail("geometry.locations." + w.locations[l].name,
               "location '" + w.locations[l].name + "' is not reachable: no arm has a collision-free GRASP pre-image "
               "there for any object");
  if (options.compute_images) detail::compute_handoffs(*arms.front(), arms, r.file);
  // The World returned: the first arm's, listing every arm.
  auto top = std::make_shared<World>(*arms.front());
  top->arms = arms;
  for (auto& aw : arms) aw->handoffs = top->handoffs;
  return top;
}
}  // namespace

std::shared_ptr<const World> load_world(const std::filesystem::path& scenario_file, const LoadOptions& options) {
  // Whatever yaml-cpp throws on a malformed document (a key that is not a
  // string, a subscript of a scalar) becomes a GeometryError too.
  try {
    return load_world_unchecked(load_yaml(scenario_file, "scenario file"), scenario_file, options);
  } catch (const YAML::Exception& e) {
    throw GeometryError(scenario_file.string() + ": malformed geometry (line " + std::to_string(e.mark.line + 1) +
                        "): " + e.msg);
  } catch (const std::invalid_argument& e) {
    throw GeometryError(scenario_file.string() + ": " + e.what());
  }
}

std::shared_ptr<const World> load_world_string(std::string_view yaml, const std::filesystem::path& source,
                                               const LoadOptions& options) {
  try {
    const YAML::Node root = YAML::Load(std::string(yaml));
    if (const auto d = ::ltlmp::detail::find_duplicate_key(root)) throw GeometryError(source.string() + ": " + d->message());
    return load_world_unchecked(root, source, options);
  } catch (const YAML::Exception& e) {
    throw GeometryError(source.string() + ": malformed geometry (line " + std::to_string(e.mark.line + 1) +
                        "): " + e.msg);
  } catch (const std::invalid_argument& e) {
    throw GeometryError(source.string() + ": " + e.what());
  }
}

}  // namespace ltlmp::motion
