#include "ltlmp/motion/collision.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>
#include <tuple>
#include <unordered_set>
#include <vector>

#include "ltlmp/motion/mesh.hpp"
#include "ltlmp/motion/point_cloud.hpp"
#include "sphere_scene.hpp"

namespace ltlmp::motion {
namespace {

using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

std::shared_ptr<fcl::Convexd> make_convex(const std::vector<Eigen::Vector3d>& vertices,
                                          const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  auto v = std::make_shared<std::vector<Eigen::Vector3d>>(vertices);
  auto f = std::make_shared<std::vector<int>>();
  f->reserve(4 * triangles.size());
  for (const auto& t : triangles) {
    f->push_back(3);
    for (auto i : t) f->push_back(static_cast<int>(i));
  }
  return std::make_shared<fcl::Convexd>(v, static_cast<int>(triangles.size()), f);
}

Geometry make_bvh(const Mesh& m) {
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> tris;
  tris.reserve(m.triangles.size());
  for (const auto& t : m.triangles) tris.emplace_back(t[0], t[1], t[2]);
  bvh->beginModel(static_cast<int>(tris.size()), static_cast<int>(m.vertices.size()));
  bvh->addSubModel(m.vertices, tris);
  bvh->endModel();
  bvh->computeLocalAABB();
  return bvh;
}

// FCL geometry of a mesh, built once per (mesh, check, padding) for the whole
// process: every CollisionScene (one per query and thread) shares it. FCL
// only reads a geometry while checking; it writes one when a CollisionObject
// is made of it (make_object), so sharing across threads is safe.
// A CollisionObject of a geometry. FCL's constructor recomputes the
// geometry's local AABB, a write to the geometry, which mesh geometries share
// across scenes and threads (ThreadSanitizer found two threads loading worlds
// writing it at once: tests/concurrency): objects are made one at a time.
std::unique_ptr<fcl::CollisionObjectd> make_object(const Geometry& g,
                                                   const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity()) {
  static std::mutex mutex;
  std::lock_guard lock(mutex);
  return std::make_unique<fcl::CollisionObjectd>(g, pose);
}

// The FCL geometry of a mesh, per (mesh, check, padding), kept for the
// process's life as load_mesh keeps the meshes: a cache of weak geometries
// had the last scene using one free it on its own thread while another
// thread, holding the cache's lock, replaced the expired entry
// (ThreadSanitizer, tests/concurrency, a CI run of 2026-12-17).
Geometry mesh_geometry(const std::shared_ptr<const Mesh>& mesh, MeshCheck check, double pad) {
  static std::mutex mutex;
  static std::map<std::tuple<const Mesh*, int, double>, std::pair<std::weak_ptr<const Mesh>, Geometry>> cache;
  const auto key = std::make_tuple(mesh.get(), static_cast<int>(check), check == MeshCheck::exact ? 0.0 : pad);
  std::lock_guard lock(mutex);
  if (auto it = cache.find(key); it != cache.end()) {
    // The mesh pointer may have been freed and reused (a mesh read outside
    // load_mesh's cache): the weak mesh tells.
    if (auto m = it->second.first.lock(); m == mesh) return it->second.second;
  }
  Geometry g;
  if (check == MeshCheck::exact && !mesh->convex) {
    g = make_bvh(*mesh);
  } else if (check == MeshCheck::exact || pad <= 0.0) {
    // A convex mesh is its hull: its exact check is the hull's.
    g = make_convex(mesh->hull_vertices, mesh->hull_triangles);
  } else {
    // Every hull vertex moved to the 8 corners of a cube of half-side `pad`:
    // their hull is the hull grown by that cube, which holds every point
    // within `pad` of it (up to sqrt(3) x pad further at corners, as boxes).
    std::vector<Eigen::Vector3d> pts;
    pts.reserve(8 * mesh->hull_vertices.size());
    for (const auto& v : mesh->hull_vertices)
      for (int c = 0; c < 8; ++c)
        pts.push_back(v + pad * Eigen::Vector3d((c & 1) ? 1 : -1, (c & 2) ? 1 : -1, (c & 4) ? 1 : -1));
    std::vector<Eigen::Vector3d> hv;
    std::vector<std::array<std::uint32_t, 3>> ht;
    convex_hull(pts, hv, ht, mesh->source + " (padded)");
    g = make_convex(hv, ht);
  }
  g->computeLocalAABB();
  cache[key] = {mesh, g};
  return g;
}

// A point cloud's voxels as an FCL octree of the same cells (octomap's grid
// is the cloud's: cell k spans [k, k + 1) x resolution), grown by `pad`:
// every cell whose centre is within pad + the cell's diagonal of an
// occupied one's, which covers every point within pad of the voxels. Once
// per (cloud, padding) for the process, as meshes are.
Geometry cloud_geometry(const std::shared_ptr<const PointCloud>& cloud, double pad) {
  static std::mutex mutex;
  static std::map<std::pair<const PointCloud*, double>, std::pair<std::weak_ptr<const PointCloud>, Geometry>> cache;
  const auto key = std::make_pair(cloud.get(), pad);
  std::lock_guard lock(mutex);
  if (auto it = cache.find(key); it != cache.end())
    if (auto c = it->second.first.lock(); c == cloud) return it->second.second;
  const double res = cloud->resolution;
  auto tree = std::make_shared<octomap::OcTree>(res);
  struct KeyHash {
    std::size_t operator()(const std::array<std::int64_t, 3>& k) const {
      return std::hash<std::int64_t>()(k[0] * 73856093 ^ k[1] * 19349663 ^ k[2] * 83492791);
    }
  };
  std::unordered_set<std::array<std::int64_t, 3>, KeyHash> cells;
  const double reach = pad > 0.0 ? pad + std::sqrt(3.0) * res : 0.0;
  const auto r = static_cast<std::int64_t>(std::ceil(reach / res));
  for (const auto& v : cloud->voxels) {
    const std::array<std::int64_t, 3> k{static_cast<std::int64_t>(std::floor(v.x() / res)),
                                        static_cast<std::int64_t>(std::floor(v.y() / res)),
                                        static_cast<std::int64_t>(std::floor(v.z() / res))};
    for (std::int64_t i = -r; i <= r; ++i)
      for (std::int64_t j = -r; j <= r; ++j)
        for (std::int64_t l = -r; l <= r; ++l)
          if (static_cast<double>(i * i + j * j + l * l) * res * res <= reach * reach + 1e-12)
            cells.insert({k[0] + i, k[1] + j, k[2] + l});
  }
  for (const auto& k : cells)
    tree->updateNode(octomap::point3d(static_cast<float>((static_cast<double>(k[0]) + 0.5) * res),
                                      static_cast<float>((static_cast<double>(k[1]) + 0.5) * res),
                                      static_cast<float>((static_cast<double>(k[2]) + 0.5) * res)),
                     true);
  Geometry g = std::make_shared<fcl::OcTreed>(std::shared_ptr<const octomap::OcTree>(tree));
  g->computeLocalAABB();
  cache[key] = {cloud, g};
  return g;
}

Geometry make_geometry(const Shape& s, MeshCheck check = MeshCheck::exact, double pad = 0.0) {
  switch (s.kind) {
    case Shape::Kind::box: return std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
    case Shape::Kind::cylinder: return std::make_shared<fcl::Cylinderd>(s.size.x(), s.size.y());
    case Shape::Kind::capsule: return std::make_shared<fcl::Capsuled>(s.size.x(), s.size.y());
    case Shape::Kind::sphere: return std::make_shared<fcl::Sphered>(s.size.x());
    case Shape::Kind::mesh: return mesh_geometry(s.mesh, check, pad);
    case Shape::Kind::points: return cloud_geometry(s.cloud, pad);
  }
  throw std::logic_error("unknown shape kind");
}

// The shape grown by `p`: a conservative stand-in for "within p of it".
Shape inflated(Shape s, double p) {
  if (p <= 0.0) return s;
  switch (s.kind) {
    case Shape::Kind::box: s.size += Eigen::Vector3d::Constant(2.0 * p); break;
    case Shape::Kind::cylinder: s.size.x() += p; s.size.y() += 2.0 * p; break;
    case Shape::Kind::capsule: s.size.x() += p; break;
    case Shape::Kind::sphere: s.size.x() += p; break;
    case Shape::Kind::mesh:
    case Shape::Kind::points: break;  // grown by mesh_geometry, cloud_geometry
  }
  return s;
}

// The FCL geometry a scene checks for a padded obstacle or object.
Geometry padded_geometry(const Shape& s, double pad, MeshCheck check) {
  if (s.kind == Shape::Kind::mesh || s.kind == Shape::Kind::points) return make_geometry(s, check, pad);
  return make_geometry(inflated(s, pad));
}

enum class Role { robot_static, robot_moving, obstacle, object, held, other_arm, other_held };

// What an FCL object stands for; its address is the object's user data.
struct Entity {
  Role role;
  std::size_t index;  // robot body (the other arm's for other_arm), obstacle or object index
  std::size_t arm = 0;  // other_arm, other_held: the arm (World::peers index)
};

}  // namespace

struct CollisionScene::Impl {
  const World& world;
  double padding;
  MeshCheck meshes;  // as asked; FCL's own geometry is the hulls in spheres mode
  // collision: spheres: in_collision and first_contact answer from the
  // sphere sets; FCL (hulls) still answers self_contacts and clearance.
  std::unique_ptr<detail::SphereScene> spheres;
  // Spheres mode's confirmation of a pair by FCL: the robot's shapes by
  // body, placed on demand (frames once per check).
  std::vector<std::vector<std::size_t>> moving_of_body, fixed_of_body;
  std::vector<char> body_placed;
  bool frames_ready = false, held_placed = false;
  std::span<const double> confirming;  // the configuration being checked
  WorldState state;
  std::size_t check_count = 0;

  // Robot shapes: one FCL object each.
  struct RobotShape {
    std::size_t body;
    std::size_t frame;
    Eigen::Isometry3d local;
    std::unique_ptr<fcl::CollisionObjectd> obj;
    Entity entity;
    int finger_side = 0;  // +1 / -1 for a finger's shape: slides along the closing axis
  };
  std::vector<RobotShape> moving;       // frame > 0
  std::vector<RobotShape> fixed;        // frame 0 (static robot parts)
  // Obstacles and resting objects as checked (inflated by the padding), and
  // exact, for clearance(); the held object is always exact.
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacle_objs, exact_obstacles;
  std::vector<Entity> obstacle_entities;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> object_objs, exact_objects, held_objs;  // per object
  std::vector<Entity> object_entities;
  std::optional<std::size_t> held;

  std::vector<std::vector<bool>> skip;  // robot body x robot body
  // Pairs never checked between this arm and another (the SRDF's and the
  // geometry's disabled pairs; adjacency means nothing across arms), by this
  // robot's body indices (a shared URDF: the other arm's links are bodies of
  // this model too).
  std::vector<std::vector<bool>> cross_skip;

  // Other arms (WorldState::others), made on first use, posed by apply().
  struct OtherArm {
    std::vector<RobotShape> shapes;              // the peer's moving, non-foreign bodies
    std::vector<std::size_t> mine;               // per peer body: this robot's body of the same link, or bodies().size()
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> held;  // per object
    std::vector<Entity> held_entities;
    std::vector<Eigen::Isometry3d> frames;
    Eigen::Vector3d closing_dir = Eigen::Vector3d::UnitY();
  };
  std::vector<std::unique_ptr<OtherArm>> others;  // by peer index
  std::vector<std::pair<std::size_t, std::size_t>> self_pairs;  // indices into `moving`
  std::vector<std::size_t> held_vs_moving;  // moving shapes the held object is checked against

  fcl::DynamicAABBTreeCollisionManagerd env;  // obstacles, resting objects, static robot parts
  std::vector<Eigen::Isometry3d> frames;
  fcl::CollisionRequestd request;  // one contact, no details
  // Fingers: the closing axis in the tool's chain frame and the current gap.
  Eigen::Vector3d closing_dir = Eigen::Vector3d::UnitY();
  double opening = 0.0;

  // Exact meshes with padding: FCL has no padded BVH, so besides the mesh
  // itself (in `env`) each is checked by distance against its padding.
  struct NearMesh {
    fcl::CollisionObjectd* obj;  // the exact obstacle/object (pose kept up to date)
    double pad;
    Entity* entity;
    std::size_t object = std::numeric_limits<std::size_t>::max();  // object index, or max for an obstacle
  };
  std::vector<NearMesh> near_meshes;
  fcl::DistanceRequestd distance_request;

  Impl(const World& w, double pad, MeshCheck asked, bool exact_gripper = false)
      : world(w), padding(pad), meshes(asked), frames(w.robot.dof() + 1) {
    if (!(pad >= 0.0) || !std::isfinite(pad))
      throw std::invalid_argument("collision padding must be a non-negative number of metres");
    if (asked == MeshCheck::spheres) spheres = std::make_unique<detail::SphereScene>(w, pad, exact_gripper);
    const MeshCheck mc = asked == MeshCheck::spheres ? MeshCheck::convex : asked;
    const auto& bodies = w.robot.bodies();
    const std::size_t nb = bodies.size();
    skip.assign(nb, std::vector<bool>(nb, false));
    for (std::size_t i = 0; i < nb; ++i)
      for (std::size_t j = 0; j < nb; ++j) {
        const auto fi = bodies[i].frame, fj = bodies[j].frame;
        // Rigidly joined or adjacent links are never checked.
        if (fi == fj || fi + 1 == fj || fj + 1 == fi) skip[i][j] = true;
      }
    for (auto [a, b] : w.disabled_pairs) skip[a][b] = skip[b][a] = true;
    cross_skip.assign(nb, std::vector<bool>(nb, false));
    for (auto [a, b] : w.disabled_pairs) cross_skip[a][b] = cross_skip[b][a] = true;

    for (std::size_t b = 0; b < nb; ++b) {
      if (b < w.foreign_body.size() && w.foreign_body[b]) continue;  // another arm's: checked where it stands
      for (Shape s : bodies[b].shapes) {
        if (w.capsules && s.kind == Shape::Kind::cylinder) s.kind = Shape::Kind::capsule;
        const bool gripper = exact_gripper && b < w.gripper_body.size() && w.gripper_body[b];
        RobotShape rs{b, bodies[b].frame, s.pose,
                      make_object(make_geometry(s, gripper ? MeshCheck::exact : mc)),
                      Entity{bodies[b].frame == 0 ? Role::robot_static : Role::robot_moving, b}};
        if (rs.frame == 0) fixed.push_back(std::move(rs));
        else moving.push_back(std::move(rs));
      }
    }
    for (auto& rs : fixed) {
      rs.obj->setTransform(w.base_pose * rs.local);
      rs.obj->computeAABB();
      rs.obj->setUserData(&rs.entity);
    }
    for (auto& rs : moving) rs.obj->setUserData(&rs.entity);
    if (w.fingers) {
      closing_dir = w.robot.tool_offset().linear() * Eigen::Vector3d::Unit(w.grasp.closing_axis);
      opening = w.fingers->rest_opening;
      for (auto& rs : moving)
        for (std::size_t f = 0; f < w.fingers->bodies.size(); ++f)
          if (rs.body == w.fingers->bodies[f]) rs.finger_side = w.fingers->side[f];
    }
    for (std::size_t i = 0; i < moving.size(); ++i)
      for (std::size_t j = i + 1; j < moving.size(); ++j)
        if (!skip[moving[i].body][moving[j].body]) self_pairs.emplace_back(i, j);
    moving_of_body.resize(nb);
    fixed_of_body.resize(nb);
    body_placed.assign(nb, 0);
    for (std::size_t i = 0; i < moving.size(); ++i) moving_of_body[moving[i].body].push_back(i);
    for (std::size_t i = 0; i < fixed.size(); ++i) fixed_of_body[fixed[i].body].push_back(i);
    for (std::size_t i = 0; i < moving.size(); ++i)
      if (!w.gripper_body[moving[i].body]) held_vs_moving.push_back(i);

    obstacle_entities.reserve(w.obstacles.size());
    for (std::size_t i = 0; i < w.obstacles.size(); ++i) {
      obstacle_entities.push_back({Role::obstacle, i});
      const Shape& shape = w.obstacles[i].shape;
      // An obstacle's own padding (a floor: 0) applies whenever the scene pads at all.
      const double pad_i = padding > 0.0 ? w.obstacles[i].padding.value_or(padding) : 0.0;
      auto o = make_object(padded_geometry(shape, pad_i, mc), shape.pose);
      o->computeAABB();
      obstacle_objs.push_back(std::move(o));
      auto e = make_object(make_geometry(shape), shape.pose);
      e->computeAABB();
      exact_obstacles.push_back(std::move(e));
    }
    for (std::size_t i = 0; i < obstacle_objs.size(); ++i) {
      obstacle_objs[i]->setUserData(&obstacle_entities[i]);
      const double pad_i = padding > 0.0 ? w.obstacles[i].padding.value_or(padding) : 0.0;
      if (mc == MeshCheck::exact && pad_i > 0.0 && w.obstacles[i].shape.kind == Shape::Kind::mesh)
        near_meshes.push_back({obstacle_objs[i].get(), pad_i, &obstacle_entities[i]});
    }
    object_entities.reserve(w.objects.size());
    for (std::size_t i = 0; i < w.objects.size(); ++i) {
      object_entities.push_back({Role::object, i});
      object_objs.push_back(make_object(padded_geometry(w.objects[i].shape, padding, mc)));
      exact_objects.push_back(make_object(make_geometry(w.objects[i].shape)));
      held_objs.push_back(make_object(make_geometry(w.objects[i].shape, mc)));
    }
    for (std::size_t i = 0; i < object_objs.size(); ++i) {
      object_objs[i]->setUserData(&object_entities[i]);
      if (mc == MeshCheck::exact && padding > 0.0 && w.objects[i].shape.kind == Shape::Kind::mesh)
        near_meshes.push_back({object_objs[i].get(), padding, &object_entities[i], i});
    }
    WorldState none;
    none.placement.assign(w.objects.size(), WorldState::nowhere);
    apply(none, /*validate=*/false);
  }

  void apply(const WorldState& s, bool validate) {
    if (validate) {
      if (s.placement.size() != world.objects.size())
        throw std::invalid_argument("world state has " + std::to_string(s.placement.size()) +
                                    " placements for " + std::to_string(world.objects.size()) + " objects");
      std::vector<bool> used(world.locations.size(), false);
      for (std::size_t o = 0; o < s.placement.size(); ++o) {
        const int p = s.placement[o];
        if (p == WorldState::nowhere) continue;
        if (p < 0 || static_cast<std::size_t>(p) >= world.locations.size())
          throw std::invalid_argument("world state places object '" + world.objects[o].name +
                                      "' at unknown location index " + std::to_string(p));
        if (used[static_cast<std::size_t>(p)])
          throw std::invalid_argument("world state places two objects at location '" +
                                      world.locations[static_cast<std::size_t>(p)].name + "'");
        used[static_cast<std::size_t>(p)] = true;
      }
      if (s.held && (*s.held >= world.objects.size() || s.placement[*s.held] != WorldState::nowhere))
        throw std::invalid_argument("world state holds an object that is unknown or resting somewhere");
    }
    state = s;
    held = s.held;
    if (s.held && *s.held < world.objects.size() && s.held_grasp >= world.objects[*s.held].grasps.size())
      throw std::invalid_argument("world state holds object '" + world.objects[*s.held].name + "' with grasp " +
                                  std::to_string(s.held_grasp) + ", which it does not have");
    if (world.fingers) opening = held ? world.holding_opening(*held, s.held_grasp) : world.fingers->rest_opening;
    env.clear();
    std::vector<fcl::CollisionObjectd*> objs;
    for (auto& o : obstacle_objs) objs.push_back(o.get());
    for (auto& rs : fixed) objs.push_back(rs.obj.get());
    for (std::size_t o = 0; o < s.placement.size(); ++o) {
      const int p = s.placement[o];
      if (p >= 0 && !(s.held && *s.held == o)) {
        const Eigen::Isometry3d pose = world.resting_pose(static_cast<std::size_t>(p), o) * world.objects[o].shape.pose;
        object_objs[o]->setTransform(pose);
        object_objs[o]->computeAABB();
        exact_objects[o]->setTransform(pose);
        exact_objects[o]->computeAABB();
        objs.push_back(object_objs[o].get());
      }
    }
    for (const ArmPose& a : s.others) pose_other(a, objs);
    env.registerObjects(objs);
    env.setup();
    if (spheres) spheres->set_state(s);
  }

  OtherArm& other_arm(std::size_t k) {
    if (others.size() <= k) others.resize(k + 1);
    if (others[k]) return *others[k];
    const World& p = *world.peers[k];
    auto oa = std::make_unique<OtherArm>();
    const auto& bodies = p.robot.bodies();
    for (std::size_t b = 0; b < bodies.size(); ++b)
      oa->mine.push_back(world.robot.name() == p.robot.name() ? world.robot.body_index(bodies[b].link)
                                                               : world.robot.bodies().size());
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      if (bodies[b].frame == 0 || (b < p.foreign_body.size() && p.foreign_body[b])) continue;
      for (Shape sh : bodies[b].shapes) {
        if (p.capsules && sh.kind == Shape::Kind::cylinder) sh.kind = Shape::Kind::capsule;
        RobotShape rs{b, bodies[b].frame, sh.pose, make_object(make_geometry(sh, fcl_meshes())),
                      Entity{Role::other_arm, b, k}};
        if (p.fingers)
          for (std::size_t f = 0; f < p.fingers->bodies.size(); ++f)
            if (b == p.fingers->bodies[f]) rs.finger_side = p.fingers->side[f];
        oa->shapes.push_back(std::move(rs));
      }
    }
    for (auto& rs : oa->shapes) rs.obj->setUserData(&rs.entity);
    oa->held_entities.reserve(p.objects.size());
    for (std::size_t i = 0; i < p.objects.size(); ++i) {
      oa->held_entities.push_back({Role::other_held, i, k});
      oa->held.push_back(make_object(make_geometry(p.objects[i].shape, fcl_meshes())));
    }
    for (std::size_t i = 0; i < oa->held.size(); ++i) oa->held[i]->setUserData(&oa->held_entities[i]);
    oa->frames.resize(p.robot.dof() + 1);
    if (p.fingers) oa->closing_dir = p.robot.tool_offset().linear() * Eigen::Vector3d::Unit(p.grasp.closing_axis);
    others[k] = std::move(oa);
    return *others[k];
  }

  // Moves another arm of the state to q: its shapes' transforms and the
  // broad phase updated in place (no rebuild), for joint-space planning of
  // two arms at once.
  void move_other(std::size_t arm, std::span<const double> q) {
    auto it = std::find_if(state.others.begin(), state.others.end(), [&](const ArmPose& a) { return a.arm == arm; });
    if (it == state.others.end())
      throw std::invalid_argument("move_other: arm " + std::to_string(arm) + " is not in the world state");
    const World& p = *world.peers[arm];
    if (q.size() != p.robot.dof())
      throw std::invalid_argument("move_other: " + std::to_string(q.size()) + " joint values for arm '" + p.arm_name +
                                  "' of " + std::to_string(p.robot.dof()));
    it->q.assign(q.begin(), q.end());
    place_other(*it, nullptr);
    env.update();
    if (spheres) spheres->move_other(*it);
  }

  // Forward kinematics of another arm into its shapes (fingers at what it
  // holds, or open at rest) and its held object; into objs when given.
  void place_other(const ArmPose& a, std::vector<fcl::CollisionObjectd*>* objs) {
    const World& p = *world.peers[a.arm];
    OtherArm& oa = other_arm(a.arm);
    p.robot.forward(a.q, oa.frames);
    const double open = a.held ? p.holding_opening(*a.held, a.held_grasp) : (p.fingers ? p.fingers->rest_opening : 0.0);
    const double shift = p.fingers ? 0.5 * (open - p.fingers->rest_opening) : 0.0;
    for (auto& rs : oa.shapes) {
      if (rs.finger_side != 0)
        rs.obj->setTransform(p.base_pose * oa.frames[rs.frame] *
                             Eigen::Translation3d(rs.finger_side * shift * oa.closing_dir) * rs.local);
      else
        rs.obj->setTransform(p.base_pose * oa.frames[rs.frame] * rs.local);
      rs.obj->computeAABB();
      if (objs) objs->push_back(rs.obj.get());
    }
    if (a.held) {
      auto& obj = *oa.held[*a.held];
      const Eigen::Isometry3d tool = p.base_pose * oa.frames[p.robot.dof()] * p.robot.tool_offset();
      obj.setTransform(tool * p.held_offset(*a.held, a.held_grasp) * p.objects[*a.held].shape.pose);
      obj.computeAABB();
      if (objs) objs->push_back(&obj);
    }
  }

  // Another arm where it stands, and what it holds, into the environment.
  void pose_other(const ArmPose& a, std::vector<fcl::CollisionObjectd*>& objs) {
    if (a.arm >= world.peers.size() || world.peers[a.arm] == &world || a.arm == world.arm_index)
      throw std::invalid_argument("world state names arm " + std::to_string(a.arm) +
                                  ", which is not another arm of this robot");
    const World& p = *world.peers[a.arm];
    if (a.q.size() != p.robot.dof())
      throw std::invalid_argument("world state gives arm '" + p.arm_name + "' " + std::to_string(a.q.size()) +
                                  " joint values, it has " + std::to_string(p.robot.dof()));
    if (a.held && (*a.held >= world.objects.size() || state.placement[*a.held] != WorldState::nowhere ||
                   (held && *held == *a.held)))
      throw std::invalid_argument("world state has arm '" + p.arm_name + "' hold an object that is unknown, resting or held");
    if (a.held && a.held_grasp >= p.objects[*a.held].grasps.size())
      throw std::invalid_argument("world state has arm '" + p.arm_name + "' hold object '" + p.objects[*a.held].name +
                                  "' with a grasp it does not have");
    place_other(a, &objs);
  }

  struct Query {
    Impl* self;
    const Entity* probe;
    const Entity* hit = nullptr;
  };

  // Broad-phase callback: true stops the traversal.
  static bool on_pair(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
    auto* q = static_cast<Query*>(data);
    const auto* ea = static_cast<const Entity*>(a->getUserData());
    const auto* eb = static_cast<const Entity*>(b->getUserData());
    const Entity* other = ea == q->probe ? eb : ea;
    if (q->probe->role == Role::robot_moving && other->role == Role::robot_static &&
        q->self->skip[q->probe->index][other->index])
      return false;
    if (q->probe->role == Role::held && other->role == Role::object && other->index == q->probe->index)
      return false;
    if (q->probe->role == Role::robot_moving && other->role == Role::other_arm) {
      const auto& mine = q->self->others[other->arm]->mine;
      const std::size_t m = mine[other->index];
      if (m < q->self->cross_skip.size() && q->self->cross_skip[q->probe->index][m]) return false;
    }
    fcl::CollisionResultd result;
    fcl::collide(a, b, q->self->request, result);
    if (result.isCollision()) {
      q->hit = other;
      return true;
    }
    return false;
  }

  std::string name(const Entity& e) const {
    switch (e.role) {
      case Role::robot_static:
      case Role::robot_moving: return "robot:" + world.robot.bodies()[e.index].link;
      case Role::obstacle: return "obstacle:" + world.obstacles[e.index].name;
      case Role::object: return "object:" + world.objects[e.index].name;
      case Role::held: return "held:" + world.objects[e.index].name;
      case Role::other_arm: return "arm:" + world.peers[e.arm]->arm_name + ":" + world.peers[e.arm]->robot.bodies()[e.index].link;
      case Role::other_held: return "arm:" + world.peers[e.arm]->arm_name + ":held:" + world.objects[e.index].name;
    }
    return "?";
  }

  // Forward kinematics into the moving shapes (and the held object).
  void place_robot(std::span<const double> q) {
    if (q.size() != world.robot.dof())
      throw std::invalid_argument("configuration has " + std::to_string(q.size()) + " joints, robot has " +
                                  std::to_string(world.robot.dof()));
    world.robot.forward(q, frames);
    for (auto& rs : moving) place_shape(rs);
    if (held) place_held();
  }

  // A moving shape where frames put it; each finger slides outwards by half
  // the difference to the URDF's gap.
  void place_shape(RobotShape& rs) {
    if (rs.finger_side != 0) {
      const double shift = world.fingers ? 0.5 * (opening - world.fingers->rest_opening) : 0.0;
      rs.obj->setTransform(world.base_pose * frames[rs.frame] *
                           Eigen::Translation3d(rs.finger_side * shift * closing_dir) * rs.local);
    } else {
      rs.obj->setTransform(world.base_pose * frames[rs.frame] * rs.local);
    }
    rs.obj->computeAABB();
  }
  void place_held() {
    auto& obj = *held_objs[*held];
    const Eigen::Isometry3d tool = world.base_pose * frames[world.robot.dof()] * world.robot.tool_offset();
    obj.setTransform(tool * world.held_offset(*held, state.held_grasp) * world.objects[*held].shape.pose);
    obj.computeAABB();
  }

  // Spheres mode: whether FCL (hulls, padded obstacles and objects) finds
  // the pair the spheres found in contact touching, as the whole check
  // would; the robot's shapes are placed when first asked for.
  static bool confirm_pair(void* self, const detail::Who& mine, const detail::Who& other) {
    return static_cast<Impl*>(self)->confirm(mine, other);
  }
  // The FCL objects standing for w, into `out` (kept across calls: no
  // allocation once warm).
  void fcl_of(const detail::Who& w, std::vector<fcl::CollisionObjectd*>& out) {
    using detail::Role;
    if (!frames_ready && (w.role == Role::robot || w.role == Role::held)) {
      world.robot.forward(confirming, frames);
      frames_ready = true;
    }
    out.clear();
    switch (w.role) {
      case Role::robot:
        if (world.robot.bodies()[w.index].frame == 0) {
          for (std::size_t i : fixed_of_body[w.index]) out.push_back(fixed[i].obj.get());
        } else {
          if (!body_placed[w.index]) {
            for (std::size_t i : moving_of_body[w.index]) place_shape(moving[i]);
            body_placed[w.index] = 1;
          }
          for (std::size_t i : moving_of_body[w.index]) out.push_back(moving[i].obj.get());
        }
        break;
      case Role::held:
        if (!held_placed) {
          place_held();
          held_placed = true;
        }
        out.push_back(held_objs[w.index].get());
        break;
      case Role::obstacle: out.push_back(obstacle_objs[w.index].get()); break;
      case Role::object: out.push_back(object_objs[w.index].get()); break;
      case Role::other_arm:
        for (auto& rs : others[w.arm]->shapes)
          if (rs.body == w.index) out.push_back(rs.obj.get());
        break;
      case Role::other_held: out.push_back(others[w.arm]->held[w.index].get()); break;
    }
  }
  std::vector<fcl::CollisionObjectd*> confirm_a, confirm_b;
  bool confirm(const detail::Who& mine, const detail::Who& other) {
    fcl_of(mine, confirm_a);
    fcl_of(other, confirm_b);
    for (auto* x : confirm_a)
      for (auto* y : confirm_b) {
        if (!x->getAABB().overlap(y->getAABB())) continue;
        fcl::CollisionResultd result;
        if (fcl::collide(x, y, request, result) > 0) return true;
      }
    return false;
  }

  bool sphere_hit(std::span<const double> q) {
    if (q.size() != world.robot.dof())
      throw std::invalid_argument("configuration has " + std::to_string(q.size()) + " joints, robot has " +
                                  std::to_string(world.robot.dof()));
    return spheres->check(q, opening).has_value();
  }

  // What FCL checks meshes as (the hulls in spheres mode).
  MeshCheck fcl_meshes() const { return meshes == MeshCheck::spheres ? MeshCheck::convex : meshes; }

  std::optional<Contact> check(std::span<const double> q, bool want_names) {
    ++check_count;
    // Spheres mode: what the spheres call free is free (they hold the
    // robot's hulls, the obstacles are themselves), and each pair they find
    // touching FCL decides, so that sphere overshoot never refuses a
    // configuration the hulls allow; the search goes on past a pair FCL
    // finds apart.
    if (spheres) {
      if (q.size() != world.robot.dof())
        throw std::invalid_argument("configuration has " + std::to_string(q.size()) + " joints, robot has " +
                                    std::to_string(world.robot.dof()));
      frames_ready = held_placed = false;
      std::fill(body_placed.begin(), body_placed.end(), 0);
      confirming = q;
      const auto c = spheres->check(q, opening, &Impl::confirm_pair, this);
      if (!c) return std::nullopt;
      if (!want_names) return Contact{};
      return Contact{spheres->name(c->first), spheres->name(c->second)};
    }
    place_robot(q);
    auto hit = [&](const Entity& a, const Entity& b) -> std::optional<Contact> {
      if (!want_names) return Contact{};
      return Contact{name(a), name(b)};
    };
    // Self-collision: AABB overlap first, then the narrow phase.
    for (auto [i, j] : self_pairs) {
      auto& a = *moving[i].obj;
      auto& b = *moving[j].obj;
      if (!a.getAABB().overlap(b.getAABB())) continue;
      fcl::CollisionResultd result;
      if (fcl::collide(&a, &b, request, result) > 0) return hit(moving[i].entity, moving[j].entity);
    }
    for (auto& rs : moving) {
      Query qd{this, &rs.entity};
      env.collide(rs.obj.get(), &qd, &Impl::on_pair);
      if (qd.hit) return hit(rs.entity, *qd.hit);
    }
    if (held) {
      const std::size_t o = *held;
      auto& obj = *held_objs[o];
      Entity probe{Role::held, o};
      Query qd{this, &probe};
      env.collide(&obj, &qd, &Impl::on_pair);
      if (qd.hit) return hit(probe, *qd.hit);
      for (std::size_t i : held_vs_moving) {
        auto& b = *moving[i].obj;
        if (!obj.getAABB().overlap(b.getAABB())) continue;
        fcl::CollisionResultd result;
        if (fcl::collide(&obj, &b, request, result) > 0) return hit(probe, moving[i].entity);
      }
      // Static robot parts are in `env` already (never gripper links).
    }
    if (!near_meshes.empty()) {
      auto near = [&](fcl::CollisionObjectd& a, const NearMesh& m) {
        if (a.getAABB().distance(m.obj->getAABB()) >= m.pad) return false;
        fcl::DistanceResultd res;
        return fcl::distance(&a, m.obj, distance_request, res) < m.pad;
      };
      for (const NearMesh& m : near_meshes) {
        if (m.object < state.placement.size() && (state.placement[m.object] < 0 || (held && *held == m.object)))
          continue;  // an object that is not resting anywhere
        for (auto& rs : moving)
          if (near(*rs.obj, m)) return hit(rs.entity, *m.entity);
        if (held && *held != m.object && near(*held_objs[*held], m)) return hit(Entity{Role::held, *held}, *m.entity);
      }
    }
    return std::nullopt;
  }

  std::vector<Contact> self_contacts(std::span<const double> q) {
    place_robot(q);
    std::vector<Contact> out;
    for (auto [i, j] : self_pairs) {
      auto& a = *moving[i].obj;
      auto& b = *moving[j].obj;
      if (!a.getAABB().overlap(b.getAABB())) continue;
      fcl::CollisionResultd result;
      if (fcl::collide(&a, &b, request, result) > 0) out.push_back({name(moving[i].entity), name(moving[j].entity)});
    }
    for (auto& m : moving)
      for (auto& f : fixed) {
        if (skip[m.body][f.body] || !m.obj->getAABB().overlap(f.obj->getAABB())) continue;
        fcl::CollisionResultd result;
        if (fcl::collide(m.obj.get(), f.obj.get(), request, result) > 0) out.push_back({name(m.entity), name(f.entity)});
      }
    return out;
  }

  std::optional<Clearance> clearance(std::span<const double> q, double horizon) {
    place_robot(q);
    std::optional<Clearance> best;
    double limit = horizon;
    fcl::DistanceRequestd req;
    auto probe = [&](fcl::CollisionObjectd& a, const Entity& ea, fcl::CollisionObjectd& b, const Entity& eb) {
      // The AABBs' distance is a lower bound of the shapes'.
      if (a.getAABB().distance(b.getAABB()) >= limit) return;
      fcl::DistanceResultd res;
      double d = fcl::distance(&a, &b, req, res);
      if (d < 0.0) d = 0.0;  // FCL reports overlap as a negative value
      if (d < limit) {
        limit = d;
        best = Clearance{d, Contact{name(ea), name(eb)}};
      }
    };
    auto against_world = [&](fcl::CollisionObjectd& a, const Entity& ea, std::optional<std::size_t> skip_object) {
      for (std::size_t i = 0; i < exact_obstacles.size(); ++i)
        // Padding 0: a support, contact allowed. A point cloud: FCL's
        // distance to an octree takes seconds a query (its collision check
        // stays exact); clearance leaves clouds out.
        if (world.obstacles[i].padding.value_or(1.0) > 0.0 && world.obstacles[i].shape.kind != Shape::Kind::points)
          probe(a, ea, *exact_obstacles[i], obstacle_entities[i]);
      for (std::size_t o = 0; o < state.placement.size(); ++o)
        if (state.placement[o] >= 0 && !(held && *held == o) && skip_object != o)
          probe(a, ea, *exact_objects[o], object_entities[o]);
    };
    for (auto& rs : moving) against_world(*rs.obj, rs.entity, std::nullopt);
    if (held) {
      const Entity e{Role::held, *held};
      against_world(*held_objs[*held], e, *held);
    }
    return best;
  }
};

CollisionScene::CollisionScene(const World& world) : CollisionScene(world, world.padding, world.collision) {}
CollisionScene::CollisionScene(const World& world, double padding)
    : CollisionScene(world, padding, world.collision) {}
CollisionScene::CollisionScene(const World& world, double padding, MeshCheck meshes)
    : impl_(std::make_unique<Impl>(world, padding, meshes)) {
  impl_->apply(world.initial, /*validate=*/world.initial.placement.size() == world.objects.size());
}
CollisionScene::CollisionScene(const World& world, double padding, MeshCheck meshes, bool exact_gripper)
    : impl_(std::make_unique<Impl>(world, padding, meshes, exact_gripper)) {
  impl_->apply(world.initial, /*validate=*/world.initial.placement.size() == world.objects.size());
}
CollisionScene::~CollisionScene() = default;
CollisionScene::CollisionScene(CollisionScene&&) noexcept = default;
CollisionScene& CollisionScene::operator=(CollisionScene&&) noexcept = default;

void CollisionScene::set_state(const WorldState& state) { impl_->apply(state, true); }
void CollisionScene::move_other(std::size_t arm, std::span<const double> q) { impl_->move_other(arm, q); }
const WorldState& CollisionScene::state() const { return impl_->state; }
const World& CollisionScene::world() const { return impl_->world; }
std::vector<Contact> CollisionScene::self_contacts(std::span<const double> q) {
  if (q.size() != impl_->world.robot.dof())
    throw std::invalid_argument("configuration has " + std::to_string(q.size()) + " values, the robot " +
                                std::to_string(impl_->world.robot.dof()) + " joints");
  return impl_->self_contacts(q);
}

void CollisionScene::set_opening(double gap) {
  if (!(gap >= 0.0) || !std::isfinite(gap)) throw std::invalid_argument("finger opening must be >= 0 m");
  impl_->opening = gap;
}
double CollisionScene::opening() const { return impl_->opening; }

bool CollisionScene::in_collision(std::span<const double> q) {
  return impl_->check(q, false).has_value();
}

std::optional<Contact> CollisionScene::first_contact(std::span<const double> q) {
  return impl_->check(q, true);
}

bool CollisionScene::valid(std::span<const double> q) {
  return impl_->world.robot.within_limits(q) && !in_collision(q);
}

std::optional<bool> CollisionScene::sphere_free(std::span<const double> q) {
  if (!impl_->spheres) return std::nullopt;
  return !impl_->sphere_hit(q);
}

std::optional<Contact> CollisionScene::sphere_contact(std::span<const double> q) {
  if (!impl_->spheres) return std::nullopt;
  impl_->sphere_hit(q);  // checks the joint count
  const auto c = impl_->spheres->check(q, impl_->opening);
  if (!c) return std::nullopt;
  return Contact{impl_->spheres->name(c->first), impl_->spheres->name(c->second)};
}

std::size_t CollisionScene::sphere_count() const { return impl_->spheres ? impl_->spheres->robot_spheres() : 0; }
double CollisionScene::sphere_overshoot() const { return impl_->spheres ? impl_->spheres->overshoot() : 0.0; }

std::size_t CollisionScene::checks() const { return impl_->check_count; }
double CollisionScene::padding() const { return impl_->padding; }
MeshCheck CollisionScene::meshes() const { return impl_->meshes; }

std::optional<CollisionScene::Clearance> CollisionScene::clearance(std::span<const double> q, double horizon) {
  return impl_->clearance(q, horizon);
}

}  // namespace ltlmp::motion
