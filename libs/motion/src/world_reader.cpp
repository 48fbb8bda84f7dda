// Reading geometry: keys (world_reader.hpp): the robot and its arms,
// fingers, grasp specs and handoff sites.
#include "world_reader.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>

#include "ltlmp/motion/collision.hpp"
#include "ltlmp/motion/mesh.hpp"
#include "ltlmp/motion/planning_group.hpp"
#include "ltlmp/motion/srdf.hpp"
#include "gripper.hpp"
#include "preimages.hpp"

namespace ltlmp::motion::detail {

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


RobotRead read_robot(const Reader& r, const YAML::Node& rb, const std::string& key, const std::filesystem::path& gfile,
                     const PackagePaths& packages, World& w, const std::set<std::string>& inherited) {
  RobotLoadOptions ro{};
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

}  // namespace ltlmp::motion::detail
