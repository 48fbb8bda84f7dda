// ltlmp robot: what ltlmp reads of a robot description (contracts §3), so a
// user can debug their URDF/SRDF before planning, as check_urdf and MoveIt's
// setup assistant let them: chains and groups, each link's collision geometry
// (meshes: file, vertices, hull), disabled pairs, joint limits, and whether
// the home configuration of a group is in self-collision.
#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include <ltlmp/motion/collision.hpp>
#include <ltlmp/motion/effector.hpp>
#include <ltlmp/motion/errors.hpp>
#include <ltlmp/motion/mesh.hpp>
#include <ltlmp/motion/planning_group.hpp>
#include <ltlmp/motion/resources.hpp>
#include <ltlmp/motion/robot_model.hpp>
#include <ltlmp/motion/spheres.hpp>
#include <ltlmp/motion/srdf.hpp>
#include <ltlmp/motion/world.hpp>

#include "command.hpp"

// Its own namespace: unity batches (LTLMP_UNITY) put commands in one file.
namespace ltlmp::cli::cmd_robot {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Options {
  std::string urdf, srdf, group, state, format = "text";
  std::vector<std::string> package_paths;
  bool spheres = false;
  motion::SphereOptions sphere;
};

// A collision element's sphere set (docs/spheres.md), in the element's own
// frame (the URDF <origin> not applied): its count, overshoot and spheres.
json sphere_json(const motion::UrdfCollisionInfo& c, const std::shared_ptr<const motion::Mesh>& mesh,
                 const motion::SphereOptions& o) {
  motion::Shape shape;
  if (c.kind == "box") shape = motion::Shape::box(c.size.x(), c.size.y(), c.size.z());
  else if (c.kind == "cylinder") shape = motion::Shape::cylinder(c.size.x(), c.size.y());
  else if (c.kind == "sphere") shape = motion::Shape::sphere(c.size.x());
  else shape = motion::Shape::from_mesh(mesh);
  const motion::SphereSet set = motion::sphere_set(shape, o);
  json list = json::array();
  for (const auto& sp : set.spheres) list.push_back({sp.center.x(), sp.center.y(), sp.center.z(), sp.radius});
  return {{"count", set.spheres.size()}, {"overshoot", set.overshoot}, {"spheres", list}};
}

bool movable(const std::string& type) { return type == "revolute" || type == "continuous" || type == "prismatic"; }

std::string vec_text(const Eigen::Vector3d& v) { return fmt::format("{:.3f} x {:.3f} x {:.3f}", v.x(), v.y(), v.z()); }

int run(const Options& opt) {
  motion::PackagePaths packages;
  for (const auto& d : opt.package_paths) packages.search.emplace_back(d);
  packages.add_ros_package_path();
  json out;
  try {
    const motion::UrdfInfo info = motion::RobotModel::inspect(opt.urdf);
    std::optional<motion::Srdf> srdf;
    json warnings = json::array();
    print_warnings("robot", info.warnings);
    for (const auto& w : info.warnings) warnings.push_back(w);
    if (!opt.srdf.empty()) {
      srdf = motion::read_srdf(opt.srdf);
      (void)motion::check_srdf(*srdf, info);
      // What srdfdom and Pinocchio would skip or read leniently: said, and
      // the rest goes on (docs/robots.md "SRDF").
      print_warnings("robot", srdf->warnings);
      for (const auto& w : srdf->warnings) warnings.push_back(w);
    }
    out["warnings"] = warnings;
    out["robot"] = info.name;
    out["file"] = info.file.string();
    out["root"] = info.root;

    // Chains: root to each leaf link (a link no joint leaves from).
    std::set<std::string> parents;
    for (const auto& j : info.joints) parents.insert(j.parent);
    json chains = json::array();
    for (const auto& l : info.links) {
      if (parents.contains(l.name)) continue;
      const auto path = info.path(info.root, l.name);
      std::size_t dof = 0;
      for (const auto& j : path.value_or(std::vector<std::string>{})) dof += movable(info.joint(j)->type) ? 1 : 0;
      chains.push_back({{"tip", l.name}, {"dof", dof}});
    }
    out["chains"] = chains;

    // Links and their collision geometry; every mesh is read (the errors a
    // planner would meet come here first).
    json links = json::array();
    std::size_t mesh_count = 0;
    for (const auto& l : info.links) {
      json jl{{"name", l.name}, {"collision", json::array()}};
      for (const auto& c : l.collisions) {
        json jc{{"kind", c.kind}};
        std::shared_ptr<const motion::Mesh> mesh;
        if (c.kind == "mesh") {
          try {
            const auto file = motion::resolve_resource(c.uri, info.file, packages);
            mesh = motion::load_mesh(file, c.scale);
            jc["uri"] = c.uri;
            jc["file"] = file.string();
            jc["vertices"] = mesh->vertices.size();
            jc["triangles"] = mesh->triangles.size();
            jc["hull_vertices"] = mesh->hull_vertices.size();
            jc["hull_triangles"] = mesh->hull_triangles.size();
            const Eigen::Vector3d size = mesh->bounds.sizes();
            jc["bounds"] = {size.x(), size.y(), size.z()};
            if (c.scale != Eigen::Vector3d::Ones()) jc["scale"] = {c.scale.x(), c.scale.y(), c.scale.z()};
            ++mesh_count;
          } catch (const motion::GeometryError& e) {
            throw motion::GeometryError(info.file.string() + ": link '" + l.name + "': mesh " + e.what());
          }
        }
        if (opt.spheres) jc["sphere_set"] = sphere_json(c, mesh, opt.sphere);
        jl["collision"].push_back(std::move(jc));
      }
      links.push_back(std::move(jl));
    }
    out["links"] = links;
    out["meshes"] = mesh_count;

    json joints = json::array();
    for (const auto& j : info.joints) {
      json jj{{"name", j.name}, {"type", j.type}, {"parent", j.parent}, {"child", j.child}};
      if (movable(j.type) && j.type != "continuous" && j.has_limits) jj["limits"] = {j.lower, j.upper};
      if (!j.mimic.empty()) jj["mimic"] = j.mimic;
      joints.push_back(std::move(jj));
    }
    out["joints"] = joints;

    // Groups, and the home check of each planning chain.
    std::vector<std::string> check_groups;
    if (srdf) {
      json groups = json::array();
      for (const auto& g : srdf->groups) {
        json jg{{"name", g.name}};
        try {
          const motion::PlanningChain c = motion::planning_chain(*srdf, info, g.name);
          jg["joints"] = c.joints;
          jg["base"] = c.base;
          jg["tip"] = c.tip;
          jg["tool"] = c.tool;
          if (opt.group.empty() || opt.group == g.name) check_groups.push_back(g.name);
        } catch (const motion::GeometryError& e) {
          if (opt.group == g.name) throw;
          jg["not_a_chain"] = e.what();
        }
        groups.push_back(std::move(jg));
      }
      for (const auto& sk : srdf->skipped)
        if (sk.kind == motion::SrdfSkipped::Kind::group) {
          if (opt.group == sk.name) throw BadInput(fmt::format("--group {}: skipped: {}", opt.group, sk.reason));
          groups.push_back({{"name", sk.name}, {"skipped", sk.reason}});
        }
      out["groups"] = groups;
      json pairs = json::array();
      for (const auto& p : srdf->disabled) pairs.push_back({p.link1, p.link2, p.reason});
      out["disabled_pairs"] = pairs;
      json states = json::array();
      for (const auto& s : srdf->group_states) states.push_back({{"name", s.name}, {"group", s.group}});
      for (const auto& sk : srdf->skipped)
        if (sk.kind == motion::SrdfSkipped::Kind::group_state)
          states.push_back({{"name", sk.name}, {"skipped", sk.reason}});
      out["group_states"] = states;
      if (!opt.group.empty() && !srdf->group(opt.group))
        throw BadInput(fmt::format("--group {}: not a group of {}", opt.group, opt.srdf));
    } else if (!opt.group.empty() || !opt.state.empty()) {
      throw BadInput("--group and --state need --srdf FILE");
    }
    const motion::SrdfGroupState* state = nullptr;
    if (!opt.state.empty()) {
      state = srdf->group_state(opt.state);
      if (!state) {
        if (const auto* sk = srdf->skipped_element(motion::SrdfSkipped::Kind::group_state, opt.state))
          throw BadInput(fmt::format("--state {}: skipped: {}", opt.state, sk->reason));
        throw BadInput(fmt::format("--state {}: not a group_state of {}", opt.state, opt.srdf));
      }
    }

    // The arms and their end effectors, as `scene init` would take them.
    {
      motion::FindOptions fo;
      fo.packages = packages;
      if (state) fo.frozen = state->joints;
      if (!opt.group.empty()) fo.groups = {opt.group};
      json arms = json::array();
      try {
        for (const auto& a : motion::find_arms(info.file, srdf ? &*srdf : nullptr, fo)) {
          const auto& e = a.effector;
          const Eigen::Vector3d xyz = e.tool.translation();
          const Eigen::Vector3d rpy = e.tool.linear().eulerAngles(2, 1, 0).reverse();
          json je{{"kind", motion::to_string(e.kind)},
                  {"palm", e.palm},
                  {"fingers", json::array({json(e.fingers[0]), json(e.fingers[1])})},
                  {"links", e.links},
                  {"joints", e.joints},
                  {"tool", {{"xyz", {xyz.x(), xyz.y(), xyz.z()}}, {"rpy", {rpy.x(), rpy.y(), rpy.z()}}}},
                  {"approach", {e.tool.linear()(0, 2), e.tool.linear()(1, 2), e.tool.linear()(2, 2)}},
                  {"closing", {e.tool.linear()(0, 1), e.tool.linear()(1, 1), e.tool.linear()(2, 1)}},
                  {"opening", e.opening},
                  {"max_opening", e.max_opening},
                  {"driving_joints", e.driving},
                  {"reach", e.reach},
                  {"why", e.why}};
          arms.push_back({{"name", a.name}, {"group", a.group}, {"base", a.base}, {"tip", a.tip},
                          {"joints", a.joints}, {"state", a.state}, {"notes", a.notes}, {"effector", je}});
        }
      } catch (const motion::GeometryError& e) {
        out["arms_error"] = e.what();
      }
      out["arms"] = arms;
    }

    json homes = json::array();
    for (const auto& name : check_groups) {
      const motion::PlanningChain c = motion::planning_chain(*srdf, info, name);
      motion::RobotLoadOptions ro;
      ro.packages = packages;
      ro.group_joints = c.joints;
      // A state value outside its joint's limits is an error, never clamped
      // (a continuous joint has none).
      auto check = [&](const std::string& j, double v) {
        const motion::UrdfJointInfo* ji = info.joint(j);
        if (ji && ji->has_limits && (ji->type == "revolute" || ji->type == "prismatic") &&
            !(v >= ji->lower - 1e-9 && v <= ji->upper + 1e-9))
          throw BadInput(fmt::format("--state {}: group_state '{}' puts joint '{}' at {:g}, outside its limits [{:g}, {:g}]",
                                     opt.state, opt.state, j, v, ji->lower, ji->upper));
      };
      if (state)
        for (const auto& [j, v] : state->joints)
          if (info.joint(j) && std::find(c.joints.begin(), c.joints.end(), j) == c.joints.end()) {
            check(j, v);  // a virtual joint (not in the URDF) is left out
            ro.fixed_joints[j] = v;
          }
      motion::World w;
      w.robot = motion::RobotModel::load(info.file, info.root, c.tool, ro);
      w.gripper_body.assign(w.robot.bodies().size(), false);
      for (const auto& p : srdf->disabled) {
        const auto a = w.robot.body_index(p.link1), b = w.robot.body_index(p.link2);
        if (a < w.robot.bodies().size() && b < w.robot.bodies().size()) w.disabled_pairs.emplace_back(a, b);
      }
      for (const auto& j : w.robot.joints()) {
        double v = 0.0;
        if (state)
          if (auto it = state->joints.find(j.name); it != state->joints.end()) {
            check(j.name, it->second);
            v = it->second;
          }
        w.home.push_back(j.clamp(v));  // by at most the tolerance; a continuous joint's angle wrapped
      }
      json jh{{"group", name}, {"dof", w.robot.dof()}, {"home", w.home}};
      for (auto mode : {motion::MeshCheck::exact, motion::MeshCheck::convex}) {
        motion::CollisionScene scene(w, 0.0, mode);
        const auto contact = scene.first_contact(w.home);
        jh[motion::to_string(mode)] =
            contact ? json{{"collision", true}, {"pair", {contact->first, contact->second}}} : json{{"collision", false}};
      }
      homes.push_back(std::move(jh));
    }
    out["home_self_collision"] = homes;
  } catch (const motion::GeometryError& e) {
    throw BadInput(e.what());
  }

  if (opt.format == "json") {
    fmt::print("{}\n", out.dump(2));
    return kExitOk;
  }
  fmt::print("robot '{}' ({}): {} links, {} joints, root '{}', {} mesh{}\n", out["robot"].get<std::string>(),
             out["file"].get<std::string>(), out["links"].size(), out["joints"].size(),
             out["root"].get<std::string>(), out["meshes"].get<std::size_t>(),
             out["meshes"].get<std::size_t>() == 1 ? "" : "es");
  fmt::print("chains from the root:\n");
  for (const auto& c : out["chains"]) fmt::print("  -> {} ({} movable joints)\n", c["tip"].get<std::string>(), c["dof"].get<std::size_t>());
  if (out.contains("groups")) {
    fmt::print("SRDF groups:\n");
    for (const auto& g : out["groups"]) {
      if (g.contains("skipped")) {
        fmt::print("  {}: skipped ({})\n", g["name"].get<std::string>(), g["skipped"].get<std::string>());
        continue;
      }
      if (g.contains("not_a_chain")) {
        fmt::print("  {}: not a planning chain ({})\n", g["name"].get<std::string>(), g["not_a_chain"].get<std::string>());
        continue;
      }
      std::string js;
      for (const auto& j : g["joints"]) js += (js.empty() ? "" : " ") + j.get<std::string>();
      fmt::print("  {}: {} -> {}, tool '{}', joints: {}\n", g["name"].get<std::string>(), g["base"].get<std::string>(),
                 g["tip"].get<std::string>(), g["tool"].get<std::string>(), js);
    }
  }
  std::size_t sphere_count = 0, sphere_elements = 0;
  double worst_overshoot = 0;
  fmt::print("links with collision geometry:\n");
  for (const auto& l : out["links"]) {
    if (l["collision"].empty()) continue;
    fmt::print("  {}:\n", l["name"].get<std::string>());
    for (const auto& c : l["collision"]) {
      if (c["kind"] != "mesh") {
        fmt::print("    {}\n", c["kind"].get<std::string>());
      } else {
        const auto& b = c["bounds"];
        fmt::print("    mesh {} ({}): {} vertices, {} triangles; hull {} vertices, {} triangles; bounds {} m\n",
                   c["uri"].get<std::string>(), c["file"].get<std::string>(), c["vertices"].get<std::size_t>(),
                   c["triangles"].get<std::size_t>(), c["hull_vertices"].get<std::size_t>(),
                   c["hull_triangles"].get<std::size_t>(),
                   vec_text({b[0].get<double>(), b[1].get<double>(), b[2].get<double>()}));
      }
      if (c.contains("sphere_set")) {
        const auto& ss = c["sphere_set"];
        ++sphere_elements;
        sphere_count += ss["count"].get<std::size_t>();
        worst_overshoot = std::max(worst_overshoot, ss["overshoot"].get<double>());
        fmt::print("      {} spheres, overshoot {:.1f} mm\n", ss["count"].get<std::size_t>(),
                   1000 * ss["overshoot"].get<double>());
      }
    }
  }
  if (opt.spheres)
    fmt::print("sphere sets: {} spheres for {} collision elements, largest overshoot {:.1f} mm (at most {:.1f} mm "
               "asked, {} spheres each at most)\n",
               sphere_count, sphere_elements, 1000 * worst_overshoot, 1000 * opt.sphere.max_overshoot,
               opt.sphere.max_spheres);
  fmt::print("movable joints:\n");
  for (const auto& j : out["joints"]) {
    if (!movable(j["type"].get<std::string>())) continue;
    fmt::print("  {} ({}{}){}\n", j["name"].get<std::string>(),
               j["type"] == "continuous" ? std::string("continuous, unbounded") : j["type"].get<std::string>(),
               j.contains("mimic") ? ", mimics " + j["mimic"].get<std::string>() : std::string(),
               j.contains("limits") ? fmt::format(" [{:g}, {:g}]", j["limits"][0].get<double>(), j["limits"][1].get<double>())
                                    : std::string());
  }
  if (out.contains("disabled_pairs")) fmt::print("disabled collision pairs (SRDF): {}\n", out["disabled_pairs"].size());
  if (out.contains("group_states")) {
    std::string names;
    for (const auto& s : out["group_states"]) {
      if (s.contains("skipped")) continue;
      const std::string group = s["group"].get<std::string>();
      names += (names.empty() ? "" : ", ") + s["name"].get<std::string>() + " (" + (group.empty() ? "no group" : group) + ")";
    }
    fmt::print("group states: {}\n", names.empty() ? "(none)" : names);
  }
  if (!out["arms"].empty()) fmt::print("arms found (what scene init takes):\n");
  if (out.contains("arms_error")) fmt::print("arms found: none ({})\n", out["arms_error"].get<std::string>());
  for (const auto& a : out["arms"]) {
    const auto& e = a["effector"];
    auto v3 = [](const json& v) { return fmt::format("({:.3f}, {:.3f}, {:.3f})", v[0].get<double>(), v[1].get<double>(), v[2].get<double>()); };
    fmt::print("  {}{}: {} -> {}, {} joints{}\n", a["name"].get<std::string>(),
               a["group"].get<std::string>().empty() ? std::string(" (from the URDF)") : " (group " + a["group"].get<std::string>() + ")",
               a["base"].get<std::string>(), a["tip"].get<std::string>(), a["joints"].size(),
               a["state"].get<std::string>().empty() ? std::string() : ", home state " + a["state"].get<std::string>());
    fmt::print("    end effector: {}: {}\n", e["kind"].get<std::string>(), e["why"].get<std::string>());
    if (e["kind"] == "fingers") {
      auto names = [](const json& l) { std::string t; for (const auto& n : l) t += (t.empty() ? "" : ", ") + n.get<std::string>(); return t; };
      fmt::print("    fingers [{}] and [{}]; closing axis {} and approach {} in '{}'\n", names(e["fingers"][0]),
                 names(e["fingers"][1]), v3(e["closing"]), v3(e["approach"]), e["palm"].get<std::string>());
      fmt::print("    opening measured at the fingertips: {:.4f} m as frozen, {:.4f} m wide open{}\n",
                 e["opening"].get<double>(), e["max_opening"].get<double>(),
                 e["driving_joints"].empty() ? std::string() : " (" + names(e["driving_joints"]) + ")");
    } else if (e["kind"] == "jaws") {
      fmt::print("    jaws {:.4f} m apart; closing axis {}, approach {} in '{}'\n", e["opening"].get<double>(),
                 v3(e["closing"]), v3(e["approach"]), e["palm"].get<std::string>());
    } else {
      fmt::print("    approach {} in '{}'\n", v3(e["approach"]), e["palm"].get<std::string>());
    }
    fmt::print("    tool point {} in '{}'\n", v3(e["tool"]["xyz"]), e["palm"].get<std::string>());
  }
  for (const auto& h : out["home_self_collision"]) {
    auto text = [&](const json& r) {
      return r["collision"].get<bool>() ? fmt::format("in self-collision ({} vs {})", r["pair"][0].get<std::string>(),
                                                      r["pair"][1].get<std::string>())
                                        : std::string("free");
    };
    fmt::print("home of group '{}' ({}{} dof): exact meshes {}; convex hulls {}\n", h["group"].get<std::string>(),
               opt.state.empty() ? "" : "state " + opt.state + ", ", h["dof"].get<std::size_t>(), text(h["exact"]),
               text(h["convex"]));
  }
  return kExitOk;
}

Runner setup(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  app.add_option("urdf", opt->urdf, "robot description (URDF; primitives or STL/Collada/OBJ meshes)")->required();
  app.add_option("--srdf", opt->srdf, "MoveIt SRDF: groups, end effectors, group states, disabled collision pairs");
  app.add_option("--group", opt->group, "check only this SRDF group's home configuration");
  app.add_option("--state", opt->state, "SRDF group_state whose values the home configuration takes (default: 0)");
  app.add_option("--package-path", opt->package_paths,
                 "folder holding ROS packages, for package:// URIs (repeatable; then ROS_PACKAGE_PATH)");
  app.add_option("--format", opt->format, "text (default) or json")->check(CLI::IsMember({"text", "json"}));
  app.add_flag("--spheres", opt->spheres,
               "each collision element's conservative sphere set: count and overshoot (json: the spheres)");
  app.add_option("--sphere-overshoot", opt->sphere.max_overshoot,
                 "split a sphere set's pieces while a sphere overshoots its piece by more (m, default 0.01)")
      ->check(CLI::PositiveNumber);
  app.add_option("--max-spheres", opt->sphere.max_spheres, "at most this many spheres per element (default 32)")
      ->check(CLI::PositiveNumber);
  return [opt]() -> int { return run(*opt); };
}

const Registration reg{"robot", "show what ltlmp reads of a robot description (URDF, SRDF, meshes)", setup};

}  // namespace
}  // namespace ltlmp::cli::cmd_robot
