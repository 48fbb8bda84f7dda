// scene init, step by step (docs/scene-init.md): the arms and grippers, a
// draft world, the workspace and the table, a home clear of it, objects
// sized to the gripper, locations, tasks; the result loaded once more as
// `ltlmp plan` will load it, and each task's guide searched.
#include <ltlmp/sceneinit/scene_init.hpp>

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <map>
#include <random>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>

#include <ltlmp/motion/collision.hpp>
#include <ltlmp/motion/errors.hpp>
#include <ltlmp/motion/planning_group.hpp>
#include <ltlmp/motion/robot_model.hpp>
#include <ltlmp/motion/srdf.hpp>
#include <ltlmp/planner/task_plan.hpp>
#include <ltlmp/scene/load.hpp>

#include "draft.hpp"
#include "layout.hpp"

namespace ltlmp::sceneinit {

namespace fs = std::filesystem;
using motion::GeometryError;
using namespace detail;

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// The package:// NAMEs the description's meshes use, each with its folder.
std::vector<std::pair<std::string, fs::path>> packages_of(const motion::UrdfInfo& info, const motion::PackagePaths& p) {
  std::vector<std::pair<std::string, fs::path>> out;
  for (const auto& l : info.links)
    for (const auto& c : l.collisions) {
      if (c.uri.rfind("package://", 0) != 0) continue;
      const std::string rest = c.uri.substr(10);
      const auto slash = rest.find('/');
      const std::string name = rest.substr(0, slash);
      if (std::any_of(out.begin(), out.end(), [&](const auto& e) { return e.first == name; })) continue;
      fs::path dir = motion::resolve_resource(c.uri, info.file, p);
      for (const auto& part : fs::path(rest.substr(slash + 1))) {
        (void)part;
        dir = dir.parent_path();
      }
      out.emplace_back(name, dir);
    }
  return out;
}

// The shoulder: where the arm's first joint is at home, in the world.
Eigen::Vector3d shoulder(const motion::World& w) {
  std::vector<Eigen::Isometry3d> frames(w.robot.dof() + 1);
  w.robot.forward(w.home, frames);
  return (w.base_pose * frames[0] * w.robot.joints().front().origin).translation();
}

const motion::World& arm_of(const motion::World& w, std::size_t k) { return w.arms.empty() ? w : *w.arms.at(k); }

std::vector<const motion::World*> arms_of(const motion::World& w) {
  std::vector<const motion::World*> out;
  if (w.arms.empty()) out.push_back(&w);
  for (const auto& a : w.arms) out.push_back(a.get());
  return out;
}

// A home for arm k clear of the table (the world's padding) and of the other
// arms at theirs: the given one if it is, else the nearest sample that is.
std::vector<double> clear_home(const motion::World& world, std::size_t k, const std::vector<Sample>& samples,
                               std::vector<std::string>& notes, bool with_objects = false) {
  const motion::World& w = arm_of(world, k);
  motion::CollisionScene scene(w);
  motion::WorldState s = w.initial;
  if (!with_objects) s.placement.assign(w.objects.size(), motion::WorldState::nowhere);
  s.others.clear();
  for (std::size_t j = 0; j < world.arms.size(); ++j)
    if (j != k) s.others.push_back({j, world.arms[j]->home, std::nullopt});
  scene.set_state(s);
  if (!scene.in_collision(w.home)) return {};
  const auto c = scene.first_contact(w.home);
  const Sample* best = nullptr;
  double best_d = 1e18;
  for (const auto& x : samples) {
    double d = 0.0;
    for (std::size_t j = 0; j < x.q.size(); ++j) d = std::max(d, std::abs(x.q[j] - w.home[j]));
    if (d >= best_d || scene.in_collision(x.q)) continue;
    best_d = d;
    best = &x;
  }
  if (!best) throw GeometryError("scene init: no home configuration of " + (w.arm_name.empty() ? "the arm" : w.arm_name) +
                                 " clear of the table");
  notes.push_back(fmt::format("home of {}: the description's touches the table ({} vs {}); the nearest clear sample "
                              "({:.2f} rad away)",
                              w.arm_name.empty() ? "the arm" : w.arm_name, c ? c->first : "?", c ? c->second : "?",
                              best_d));
  return best->q;
}

// The pairs of links MoveIt's Setup Assistant would disable: in contact at
// the home, or in nearly every one of the samples (hulls, as planning checks).
std::vector<std::pair<std::string, std::string>> pairs_to_disable(const motion::World& w, const std::vector<Sample>& samples) {
  motion::CollisionScene scene(w, 0.0);
  std::map<std::pair<std::string, std::string>, std::size_t> count;
  auto key = [](const motion::Contact& c) {
    std::string a = c.first.substr(c.first.find(':') + 1), b = c.second.substr(c.second.find(':') + 1);
    if (b < a) std::swap(a, b);
    return std::pair{a, b};
  };
  std::set<std::pair<std::string, std::string>> out;
  for (const auto& c : scene.self_contacts(w.home)) out.insert(key(c));
  for (const auto& s : samples)
    for (const auto& c : scene.self_contacts(s.q)) ++count[key(c)];
  for (const auto& [p, n] : count)
    if (!samples.empty() && static_cast<double>(n) >= 0.95 * static_cast<double>(samples.size())) out.insert(p);
  return {out.begin(), out.end()};
}

// Configurations of the arm, not checked for collisions (the Setup
// Assistant's samples).
std::vector<Sample> raw_samples(const motion::World& w, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Sample> out;
  for (std::size_t i = 0; i < n; ++i) {
    Sample s;
    for (const auto& jt : w.robot.joints()) {
      const double lo = std::max(jt.lower, -std::numbers::pi), hi = std::min(jt.upper, std::numbers::pi);
      s.q.push_back(std::uniform_real_distribution<double>(lo, std::max(lo, hi))(rng));
    }
    out.push_back(std::move(s));
  }
  return out;
}

// The objects: N of them, as wide as the gripper takes comfortably.
std::vector<Thing> make_objects(const motion::World& w, const motion::Effector& e, std::size_t n,
                                std::vector<std::string>& notes) {
  double width = 0.05;
  if (w.fingers) {
    const double open = w.fingers->max_opening;
    width = std::min(0.75 * open, open - 2.0 * w.fingers->approach_margin - 0.006);
  } else if (e.kind == motion::Effector::Kind::jaws) {
    width = std::min(0.75 * e.opening, e.opening - 0.012);
  }
  width = std::clamp(width, 0.015, 0.05);
  double height = std::clamp(2.5 * width, 0.06, 0.12);
  // Side grasps hold it high enough for the effector to clear the table
  // (its padding and the clearance the object rests at).
  const double grasp_height = std::max(0.5 * height, e.below + w.padding + 0.015);
  if (grasp_height > 0.8 * height) height = std::min(0.3, grasp_height / 0.8);
  static const char* names[] = {"can", "box", "cup", "block", "jar", "brick", "bottle", "tin"};
  static const char* round_names[] = {"can", "cup", "jar", "bottle", "tin", "mug", "glass", "pot"};
  // An arm of fewer than six joints holds a box only at the turns its
  // kinematics allow; a cylinder it grasps at whatever turn it reaches.
  const bool round_only = w.robot.dof() < 6;
  std::vector<Thing> out;
  for (std::size_t i = 0; i < n; ++i) {
    Thing t;
    t.name = i < 8 ? (round_only ? round_names[i] : names[i]) : fmt::format("object{}", i + 1);
    t.cylinder = round_only || i % 2 == 0;
    t.width = t.depth = width;
    t.height = t.cylinder ? height : std::max(0.8 * height, grasp_height / 0.85);
    if (grasp_height > 0.5 * t.height + 1e-6) t.grasp_height = grasp_height;
    out.push_back(t);
  }
  notes.push_back(fmt::format("{} objects {:.3f} m across ({}), {:.3f} m tall", n, width,
                              round_only ? "cylinders: the arm has fewer than six joints" : "cylinders and square boxes",
                              height));
  return out;
}

}  // namespace

namespace {
// LTLMP_SCENE_INIT_DEBUG=DIR: every draft written there as it is loaded.
void dump(const Draft& d, const Options& o, const std::string& what) {
  if (const char* dir = std::getenv("LTLMP_SCENE_INIT_DEBUG")) {
    static const auto t0 = std::chrono::steady_clock::now();
    std::fprintf(stderr, "scene init: %s at %.2f s\n", what.c_str(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    std::ofstream f(fs::path(dir) / (what + ".yaml"));
    f << write_yaml(d, fs::absolute(o.output).parent_path());
  }
}
}  // namespace

namespace {
// The draft's robot: the arms asked for (else the right one of several),
// their geometry.robot keys as found and measured, and one location far
// below (no objects, no obstacles). `state`: an SRDF group_state for the
// home instead of the one found. Returns the URDF as read.
motion::UrdfInfo draft_robot(const Options& o, Draft& d, const std::string& state) {
  motion::PackagePaths packages;
  for (const auto& p : o.package_paths) packages.search.push_back(fs::absolute(p));
  packages.add_ros_package_path();
  d.urdf = fs::absolute(o.urdf);
  const motion::UrdfInfo info = motion::RobotModel::inspect(d.urdf);
  std::optional<motion::Srdf> srdf;
  if (o.srdf) {
    d.srdf = fs::absolute(*o.srdf);
    srdf = motion::read_srdf(*d.srdf);
    (void)motion::check_srdf(*srdf, info);  // lenient: its warnings come with the World below
  }
  if (!state.empty()) {
    if (!srdf) throw GeometryError("state '" + state + "': a group_state needs an SRDF");
    if (!srdf->group_state(state)) {
      if (const auto* sk = srdf->skipped_element(motion::SrdfSkipped::Kind::group_state, state))
        throw GeometryError("state '" + state + "' was skipped: " + sk->reason);
      std::string names;
      for (const auto& gs : srdf->group_states) names += (names.empty() ? "" : ", ") + gs.name;
      throw GeometryError("state '" + state + "': not a group_state of " + d.srdf->string() + " (states: " +
                          (names.empty() ? "none" : names) + ")");
    }
  }
  d.packages = packages_of(info, packages);
  d.name = o.name.empty() ? lower(info.name) + "-table" : o.name;

  // The arms: those asked for, else one (the right one of several).
  motion::FindOptions fo;
  fo.groups = o.groups;
  fo.base_link = o.base_link;
  fo.tool_link = o.tool_link;
  fo.packages = packages;
  auto arms = motion::find_arms(d.urdf, srdf ? &*srdf : nullptr, fo);
  if (o.groups.empty() && arms.size() > 1) {
    std::string all;
    for (const auto& a : arms) all += (all.empty() ? "" : ", ") + a.name;
    const auto it = std::find_if(arms.begin(), arms.end(), [](const motion::ArmFound& a) {
      return lower(a.name).find("right") != std::string::npos;
    });
    const motion::ArmFound one = it != arms.end() ? *it : arms.front();
    d.notes.push_back(fmt::format("{} arms ({}): planning '{}' (give --group twice for two arms)", arms.size(), all, one.name));
    arms = {one};
  }
  if (arms.size() > 2) throw GeometryError("scene init: at most two arms (--group twice)");
  // Every arm the tree has, so that the ones not planning are held tucked.
  std::vector<motion::ArmFound> all_arms;
  try {
    motion::FindOptions every = fo;
    every.groups.clear();
    every.base_link.reset();
    every.tool_link.reset();
    all_arms = motion::find_arms(d.urdf, nullptr, every);
  } catch (const GeometryError&) {
  }

  for (const auto& a : arms) {
    ArmKeys k;
    k.found = a;
    k.name = a.name;
    const auto& e = a.effector;
    // An SRDF group whose chain is the arm's plans as `group`; one that
    // lists the hand's joints too (or no chain) as the chain from the root.
    bool group_is_chain = false;
    if (!a.group.empty() && srdf) try {
        group_is_chain = motion::planning_chain(*srdf, info, a.group).joints == a.joints;
      } catch (const GeometryError&) {
      }
    if (group_is_chain) {
      k.group = a.group;
    } else {
      k.base_link = a.base;
    }
    k.tool_link = e.palm;
    k.tool_offset = e.tool;
    if (e.kind == motion::Effector::Kind::fingers) k.fingers = {e.fingers[0], e.fingers[1]};
    for (const auto& l : e.links)
      if (std::none_of(e.fingers.begin(), e.fingers.end(),
                       [&](const auto& f) { return std::find(f.begin(), f.end(), l) != f.end(); }))
        k.gripper_links.push_back(l);
    k.state = state.empty() ? a.state : state;
    // Fingers closed at the state are held half open: the gap the model
    // slides them from must be a gap.
    if (e.kind == motion::Effector::Kind::fingers && e.opening < 0.25 * e.max_opening)
      for (const auto& jn : e.driving)
        if (const auto* j = info.joint(jn); j && j->has_limits) k.fixed[jn] = 0.5 * (j->lower + j->upper);
    // Trunk joints on the way to the arm hold still (at the state's value,
    // else 0 within their limits).
    const motion::SrdfGroupState* st = (srdf && !k.state.empty()) ? srdf->group_state(k.state) : nullptr;
    for (const auto& jn : info.path(info.root, e.palm).value_or(std::vector<std::string>{})) {
      const auto* j = info.joint(jn);
      if (!j || (j->type != "revolute" && j->type != "prismatic" && j->type != "continuous")) continue;
      if (std::find(a.joints.begin(), a.joints.end(), jn) != a.joints.end()) continue;
      double v = 0.0;
      if (st && st->joints.contains(jn)) v = st->joints.at(jn);
      if (j->has_limits) v = std::clamp(v, j->lower, j->upper);
      (arms.size() > 1 ? d.shared_fixed : k.fixed)[jn] = v;
    }
    if (e.kind == motion::Effector::Kind::rigid) d.surface = true;
    d.notes.push_back(fmt::format("arm '{}': {} joints{}, {} ({})", a.name, a.joints.size(),
                                  a.group.empty() ? " (from the URDF)" : " (SRDF group " + a.group + ")",
                                  motion::to_string(e.kind), e.why));
    d.arms.push_back(std::move(k));
  }
  // The arms found but not planning: tucked at an SRDF state that gives
  // their joints, when there is one.
  if (srdf)
    for (const auto& other : all_arms) {
      const bool planning = std::any_of(d.arms.begin(), d.arms.end(), [&](const ArmKeys& k) {
        return std::any_of(other.joints.begin(), other.joints.end(), [&](const std::string& j) {
          return std::find(k.found.joints.begin(), k.found.joints.end(), j) != k.found.joints.end();
        });
      });
      if (planning) continue;
      for (const auto& s : srdf->group_states) {
        if (!std::all_of(other.joints.begin(), other.joints.end(), [&](const std::string& j) { return s.joints.contains(j); }))
          continue;
        for (const auto& j : other.joints) (d.arms.size() > 1 ? d.shared_fixed : d.arms.front().fixed)[j] = s.joints.at(j);
        d.notes.push_back(fmt::format("arm '{}' held at state '{}'", other.name, s.name));
        break;
      }
    }

  // A draft: the robot alone (one location far away, no objects).
  d.locations.push_back({"L0", "", Eigen::Vector3d(0.0, 0.0, -100.0), 0.0, {}});
  if (d.arms.size() > 1) {
    d.intermediate = {"IL", "H", "IR"};
    d.edges = {{"L0", "IL"}, {"IL", "H"}, {"H", "IR"}};
    d.reach = {{"L0", "IL", "H"}, {"IR", "H"}};
  }
  return info;
}
}  // namespace

RobotDraft robot_draft(const Options& o, const std::string& state) {
  Draft d;
  (void)draft_robot(o, d, state);
  RobotDraft r;
  r.yaml = write_yaml(d, fs::absolute(o.output.empty() ? fs::path("robot.yaml") : o.output).parent_path());
  for (const auto& k : d.arms) r.arms.push_back(k.found);
  r.notes = d.notes;
  return r;
}

Result scene_init(const Options& o) {
  if (o.objects < 3) throw GeometryError("scene init: --objects must be at least 3 (three deliveries in sequence)");
  if (o.output.empty()) throw GeometryError("scene init: no output file (-o SCENE.yaml)");
  for (const auto* v : {&o.table_width, &o.table_depth})
    if (*v && !(**v > 0.1 && std::isfinite(**v))) throw GeometryError("scene init: --table sizes must be over 0.1 m");
  if (o.table_height && !(*o.table_height >= 0.0 && std::isfinite(*o.table_height)))
    throw GeometryError("scene init: --table height must be >= 0 m");
  Result res;
  Draft d;
  std::size_t told = 0;
  auto tell = [&] {
    for (; told < d.notes.size(); ++told)
      if (o.note) o.note(d.notes[told]);
  };
  const motion::UrdfInfo info = draft_robot(o, d, {});
  auto world = load_draft(d, o, false);
  res.warnings = world->warnings;
  tell();
  // Pairs of links always or already in contact, disabled as the Setup
  // Assistant would (a description without an SRDF has none).
  for (std::size_t k = 0; k < d.arms.size(); ++k) {
    const auto& aw = arm_of(*world, k);
    d.arms[k].disable = pairs_to_disable(aw, raw_samples(aw, 1000, o.seed + 101 * k));
    if (!d.arms[k].disable.empty())
      d.notes.push_back(fmt::format("arm '{}': {} link pairs in contact at home or in nearly every sample: not checked",
                                    d.arms[k].name, d.arms[k].disable.size()));
  }
  world = load_draft(d, o, false);
  for (std::size_t k = 0; k < d.arms.size(); ++k) {
    const Eigen::Vector3d s = shoulder(arm_of(*world, k));
    d.arms[k].approach_from = s.head<2>();
  }
  // The objects, sized to the gripper as measured.
  d.objects = make_objects(arm_of(*world, 0), d.arms.front().found.effector, o.objects, d.notes);
  // Jaws fixed in the geometry hold an object in front of the slot's floor:
  // the tool point a radius and a margin before it, from above as deep.
  for (auto& k : d.arms) {
    const auto& e = k.found.effector;
    if (e.kind != motion::Effector::Kind::jaws) continue;
    const double ahead = 0.5 * d.objects.front().width + 0.005;
    k.tool_offset.translate(Eigen::Vector3d(0.0, 0.0, ahead - e.reach));
    d.top_depth = ahead;
  }
  world = load_draft(d, o, false);

  tell();
  dump(d, o, "arms");
  // The workspace and the table: the likeliest placements, each probed
  // (its home moved clear, objects sized, the grid on its top tried by IK);
  // the one that reaches most points is kept.
  std::vector<std::vector<Sample>> samples;
  for (std::size_t k = 0; k < d.arms.size(); ++k)
    samples.push_back(sample_workspace(arm_of(*world, k), 6000, o.seed + 7 * k));
  const auto tables = table_candidates(arms_of(*world), samples, o);
  struct Tried {
    Draft draft;
    Table table;
    std::vector<Probe> probes;
    std::shared_ptr<const motion::World> world;
    double spacing = 0.0;
  };
  // Each placement tried: a home clear of it, its top probed, the likeliest
  // points checked in full; the first whose locations suffice is kept, the
  // placements probed best first.
  std::vector<Tried> tried;
  std::string last_error;
  for (const auto& table : tables) {
    Tried t{d, table, {}, nullptr, 0.0};
    t.draft.obstacles.push_back(table.box);
    if (table.floor) t.draft.obstacles.push_back(*table.floor);
    try {
      t.world = load_draft(t.draft, o, false);
      for (std::size_t k = 0; k < t.draft.arms.size(); ++k) {
        auto home = clear_home(*t.world, k, samples[k], t.draft.notes);
        if (!home.empty()) {
          t.draft.arms[k].home = std::move(home);
          t.world = load_draft(t.draft, o, false);
        }
      }
    } catch (const GeometryError& e) {
      last_error = e.what();
      continue;
    }
    const Thing& probe = t.draft.objects.front();
    t.spacing = std::max(2.2 * probe.width, probe.width + 0.07);
    // A coarse grid to compare placements; the one kept is probed finer.
    for (std::size_t k = 0; k < t.draft.arms.size(); ++k)
      for (const auto& p : probe_table(arm_of(*t.world, k), table, probe, 2.0 * t.spacing)) t.probes.push_back(p);
    tried.push_back(std::move(t));
  }
  dump(d, o, "probed");
  auto probe_score = [](const Tried& t) {
    std::size_t n = 0;
    for (const auto& p : t.probes) n += static_cast<std::size_t>(p.top + p.side);
    return n;
  };
  std::stable_sort(tried.begin(), tried.end(), [&](const Tried& x, const Tried& y) { return probe_score(x) > probe_score(y); });
  if (tried.empty()) throw GeometryError("scene init: no table placement left the arm a collision-free home: " + last_error);

  // Three free destinations at best; one at least (the later deliveries
  // then go where the earlier objects started).
  const std::size_t want = o.objects + 3, least = o.objects + 1;
  const std::size_t n_obj = d.objects.size();
  std::vector<Probe> candidates;
  std::vector<std::size_t> chosen;  // candidate indices, the starts first
  std::vector<int> owner;           // two arms: 0 left, 1 right, 2 both
  Table table;
  double spacing = 0.0;
  bool placed = false;
  for (auto& t : tried) {
    t.probes.clear();
    for (std::size_t k = 0; k < t.draft.arms.size(); ++k)
      for (const auto& p : probe_table(arm_of(*t.world, k), t.table, t.draft.objects.front(), t.spacing))
        t.probes.push_back(p);
    std::stable_sort(t.probes.begin(), t.probes.end(),
                     [](const Probe& x, const Probe& y) { return x.top + x.side > y.top + y.side; });
    candidates = spread(t.probes, 0.75 * t.spacing, d.arms.size() > 1 ? 30 : 24);
    if (candidates.size() < least) {
      last_error = fmt::format("only {} points of the table are within reach ({} needed)", candidates.size(), least);
      continue;
    }
    Draft probe_draft = t.draft;
    probe_draft.restarts = 10;
    probe_draft.max_solutions = 2;
    probe_draft.locations.clear();
    for (std::size_t i = 0; i < candidates.size(); ++i)
      probe_draft.locations.push_back({fmt::format("C{}", i + 1), "", candidates[i].xyz, t.table.yaw, {}});
    // One object of each shape: objects alike reach alike.
    std::vector<std::size_t> shape_of(n_obj);
    {
      std::vector<Thing> distinct;
      for (std::size_t i = 0; i < n_obj; ++i) {
        const Thing& x = t.draft.objects[i];
        auto same = std::find_if(distinct.begin(), distinct.end(), [&](const Thing& y) {
          return y.cylinder == x.cylinder && y.width == x.width && y.depth == x.depth && y.height == x.height &&
                 y.grasp_height == x.grasp_height;
        });
        shape_of[i] = static_cast<std::size_t>(same - distinct.begin());
        if (same == distinct.end()) distinct.push_back(x);
      }
      probe_draft.objects = distinct;
    }
    for (std::size_t i = 0; i < probe_draft.objects.size(); ++i) probe_draft.objects[i].at = probe_draft.locations[i].name;
    if (d.arms.size() > 1) {
      probe_draft.edges = {{"IL", "H"}, {"H", "IR"}};
      for (const auto& l : probe_draft.locations) probe_draft.edges.emplace_back(l.name, "H");
      probe_draft.reach = {{"IL", "H"}, {"IR", "H"}};
      for (const auto& l : probe_draft.locations) {
        probe_draft.reach[0].push_back(l.name);
        probe_draft.reach[1].push_back(l.name);
      }
    }
    dump(probe_draft, o, "probe");
    const auto probe_world = load_draft(probe_draft, o, false);
    const auto shape_grasps = grasps_by_location(*probe_world, d.arms.size());
    const std::size_t n_shapes = probe_draft.objects.size();
    std::vector<std::vector<std::vector<std::size_t>>> grasps(
        d.arms.size(), std::vector<std::vector<std::size_t>>(candidates.size() * n_obj));
    for (std::size_t k = 0; k < d.arms.size(); ++k)
      for (std::size_t l = 0; l < candidates.size(); ++l)
        for (std::size_t i = 0; i < n_obj; ++i) grasps[k][l * n_obj + i] = shape_grasps[k][l * n_shapes + shape_of[i]];
    dump(probe_draft, o, "reached");
    std::vector<Eigen::Vector3d> where;
    for (const auto& c : candidates) where.push_back(c.xyz);
    chosen.clear();
    owner.clear();
    if (d.arms.size() == 1) {
      std::vector<std::optional<std::set<std::size_t>>> common;
      chosen = choose_locations(grasps[0], n_obj, where, t.spacing, want, {}, common);
      if (chosen.size() < want) {
        common.clear();
        chosen = choose_locations(grasps[0], n_obj, where, 0.8 * t.spacing, want, {}, common);
      }
      if (chosen.size() < least) {
        last_error = fmt::format("only {} locations where every object can be grasped and placed ({} needed)",
                                 chosen.size(), least);
        continue;
      }
    } else {
      // Each arm's own locations, then shared ones both reach.
      auto reaches = [&](std::size_t k, std::size_t l) {
        for (std::size_t ob = 0; ob < n_obj; ++ob)
          if (grasps[k][l * n_obj + ob].empty()) return false;
        return true;
      };
      std::vector<std::vector<std::vector<std::size_t>>> masked(3, grasps[0]);
      for (std::size_t l = 0; l < candidates.size(); ++l) {
        const bool a = reaches(0, l), b = reaches(1, l);
        for (std::size_t ob = 0; ob < n_obj; ++ob) {
          if (!(a && !b)) masked[0][l * n_obj + ob].clear();
          masked[1][l * n_obj + ob] = (b && !a) ? grasps[1][l * n_obj + ob] : std::vector<std::size_t>{};
          if (!(a && b)) masked[2][l * n_obj + ob].clear();
        }
      }
      std::vector<std::optional<std::set<std::size_t>>> cl, cr, cs;
      const auto left = choose_locations(masked[0], n_obj, where, t.spacing, 3, {}, cl);
      const auto right = choose_locations(masked[1], n_obj, where, t.spacing, 3, left, cr);
      std::vector<std::size_t> taken = left;
      taken.insert(taken.end(), right.begin(), right.end());
      cs = cl;  // a shared location keeps the left arm's common grasps
      const auto shared = choose_locations(masked[2], n_obj, where, t.spacing, 2, taken, cs);
      if (left.size() < 2 || right.size() < 2 || left.size() + right.size() + shared.size() < least) {
        last_error = fmt::format("the two arms have {} and {} locations of their own and {} shared ({} needed, at "
                                 "least two each)",
                                 left.size(), right.size(), shared.size(), least);
        continue;
      }
      for (auto l : left) chosen.push_back(l), owner.push_back(0);
      for (auto l : right) chosen.push_back(l), owner.push_back(1);
      for (auto l : shared) chosen.push_back(l), owner.push_back(2);
    }
    d = t.draft;
    table = t.table;
    world = t.world;
    spacing = t.spacing;
    placed = true;
    break;
  }
  if (!placed)
    throw GeometryError("scene init: no table placement works: " + last_error +
                        " (give --table W,D,H nearer the arm, or fewer --objects)");
  (void)spacing;
  d.notes.push_back(table.text);
  tell();
  dump(d, o, "table");

  // The final layout: starts (one object each), then free destinations.
  d.locations.clear();
  std::vector<std::size_t> order(chosen.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  if (d.arms.size() > 1) {
    // Objects start on both sides (left first, alternating), destinations across.
    std::vector<std::size_t> l, r, s;
    for (std::size_t i = 0; i < chosen.size(); ++i) (owner[i] == 0 ? l : owner[i] == 1 ? r : s).push_back(i);
    order.clear();
    for (std::size_t i = 0; i < std::max(l.size(), r.size()); ++i) {
      if (i < l.size()) order.push_back(l[i]);
      if (i < r.size()) order.push_back(r[i]);
    }
    order.insert(order.end(), s.begin(), s.end());
  }
  for (std::size_t i = 0; i < order.size(); ++i) {
    Spot sp;
    sp.name = fmt::format("T{}", i + 1);
    sp.xyz = candidates[chosen[order[i]]].xyz;
    sp.yaw = table.yaw;
    if (d.arms.size() > 1) {
      const int w = owner[order[i]];
      sp.labels.push_back(w == 0 ? d.arms[0].name + "_side" : w == 1 ? d.arms[1].name + "_side" : "middle");
    }
    d.locations.push_back(sp);
  }
  for (std::size_t i = 0; i < n_obj; ++i) d.objects[i].at = d.locations[i].name;
  // Destinations: the first three free locations, labelled; with fewer,
  // the later deliveries go where the earlier objects started (free by then).
  for (std::size_t i = 0; i < n_obj; ++i) d.locations[i].comment = "where " + d.objects[i].name + " starts";
  std::vector<std::size_t> dest;
  for (std::size_t i = n_obj; i < d.locations.size() && dest.size() < 3; ++i) dest.push_back(i);
  for (std::size_t i = 0; dest.size() < 3; ++i) dest.push_back(i);
  for (std::size_t k = 0; k < dest.size(); ++k) {
    auto& l = d.locations[dest[k]];
    l.labels.push_back(fmt::format("dest{}", k + 1));
    l.comment = dest[k] >= n_obj ? fmt::format("free at the start: delivery {}", k + 1)
                                 : fmt::format("{}; delivery {} once it has left", l.comment, k + 1);
  }
  d.tasks.emplace_back("deliver", fmt::format("F({}@dest1 & F({}@dest2 & F({}@dest3)))", d.objects[0].name,
                                              d.objects[1].name, d.objects[2].name));
  d.tasks.emplace_back("make_room", fmt::format("F({}@{})", d.objects[0].name, d.locations[1].name));
  if (d.arms.size() > 1) {
    d.intermediate = {"IL", "H", "IR"};
    d.edges = {{"IL", "H"}, {"H", "IR"}};
    d.reach = {{"IL", "H"}, {"IR", "H"}};
    for (std::size_t i = 0; i < d.locations.size(); ++i) {
      const int w = owner[order[i]];
      const std::string& n = d.locations[i].name;
      d.edges.emplace_back(n, w == 0 ? "IL" : w == 1 ? "IR" : "H");
      if (w != 1) d.reach[0].push_back(n);
      if (w != 0) d.reach[1].push_back(n);
    }
    // The handoff site: above the middle of the table, between the shoulders.
    const Eigen::Vector2d mid = 0.5 * (*d.arms[0].approach_from + *d.arms[1].approach_from);
    const Eigen::Vector2d toward = table.centre - mid;
    Eigen::Vector3d h(mid.x() + 0.8 * toward.x(), mid.y() + 0.8 * toward.y(), table.top + 0.15);
    d.handoff = h;
  }
  // The homes clear of the objects where they start, too.
  for (std::size_t k = 0; k < d.arms.size(); ++k) {
    auto home = clear_home(*load_draft(d, o, false), k, samples[k], d.notes, true);
    if (!home.empty()) d.arms[k].home = std::move(home);
  }
  tell();
  d.header = {fmt::format("Written by `ltlmp scene init` for {} ({} arm{}): a table, {} objects and {} locations.",
                          info.name, d.arms.size(), d.arms.size() == 1 ? "" : "s", n_obj, d.locations.size()),
              "Every object can be grasped and placed at every location; `deliver` takes three objects to",
              "dest1, dest2, dest3 in turn, `make_room` needs one moved out of the way first.",
              "Plan: ltlmp plan THIS_FILE --task deliver --json plan.json; check: ltlmp validate THIS_FILE plan.json"};

  // Once more as `plan` loads it, pre-images and all; each task's guide.
  const fs::path out = fs::absolute(o.output);
  res.yaml = write_yaml(d, out.parent_path());
  dump(d, o, "final");
  world = load_draft(d, o, true);
  auto scenario = scene::load_scenario_string(res.yaml, out.string());
  if (!scenario) throw GeometryError("scene init wrote a scenario it cannot read back: " + scenario.error);
  for (const auto& [name, formula] : d.tasks) {
    planner::TaskPlanOptions to;
    to.guide.stop.time_limit_s = 10.0;
    to.explain = false;
    const auto t = planner::task_dfa(*scenario.scenario, out.string(), name, "", automaton::Semantics::CoSafe);
    const auto r = planner::task_plan(*scenario.scenario, t.dfa, t.formula, to);
    if (r.plan.status != "solved")
      throw GeometryError(fmt::format("scene init: task '{}' has no guide ({}); this is a bug of scene init", name,
                                      r.plan.status));
  }
  res.notes = d.notes;
  return res;
}

}  // namespace ltlmp::sceneinit
