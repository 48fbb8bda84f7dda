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
#include "world_reader.hpp"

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
// (the keys' readers: world_reader.cpp)

namespace {
using namespace detail;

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
    const auto mode = parse_mesh_check(v);
    if (!mode) r.fail("geometry.collision", "expected convex, exact or spheres, got '" + v + "'");
    w.collision = *mode;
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
      r.only_keys(obs[i], k,
                  {"name", "box", "cylinder", "sphere", "mesh", "scale", "points", "resolution", "pose", "xyz", "rpy",
                   "padding"});
      Obstacle o;
      o.name = r.string(obs[i]["name"], k + ".name");
      if (!seen.insert(o.name).second) r.fail(k + ".name", "duplicate obstacle '" + o.name + "'");
      // A point cloud (docs/point-clouds.md) or one shape.
      if (obs[i]["points"]) {
        for (const char* other : {"box", "cylinder", "sphere", "mesh"})
          if (obs[i][other]) r.fail(k, std::string("expected points: FILE or one shape, not both points and ") + other);
        o.shape = r.cloud(obs[i], k);
      } else {
        if (obs[i]["resolution"]) r.fail(k + ".resolution", "only a point cloud (points: FILE) has a resolution");
        o.shape = r.shape(obs[i], k);
      }
      // Its pose: xyz and rpy, at the top or under pose: (contracts §7).
      YAML::Node at = obs[i];
      std::string at_key = k;
      if (const auto pn = obs[i]["pose"]) {
        if (obs[i]["xyz"] || obs[i]["rpy"]) r.fail(k + ".pose", "give pose: {xyz, rpy} or xyz and rpy, not both");
        if (!pn.IsMap()) r.fail(k + ".pose", "expected a mapping {xyz: [x, y, z], rpy: [r, p, y]}");
        r.only_keys(pn, k + ".pose", {"xyz", "rpy"});
        at = pn;
        at_key = k + ".pose";
      }
      o.shape.pose = pose_from_xyz_rpy(at["xyz"] ? r.vec3(at["xyz"], at_key + ".xyz") : Eigen::Vector3d::Zero(),
                                       at["rpy"] ? r.vec3(at["rpy"], at_key + ".rpy") : Eigen::Vector3d::Zero());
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
        r.fail(key + ".home", std::string("the start configuration is in collision as ") +
                                  (x.collision == MeshCheck::spheres ? "sphere sets" : "convex hulls") + " (" +
                                  c->first + " vs " + c->second +
                                  "): disable the pair (SRDF disable_collisions) or use collision: exact");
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
