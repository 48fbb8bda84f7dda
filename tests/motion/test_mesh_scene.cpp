// Mesh obstacles and objects in a scene: a mesh is checked where the same
// solid as a primitive is (hull and exact modes, with and without padding),
// a concave mesh's hull is a superset of it, and a mesh object rests,
// is held and is grasped like a primitive one.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "ltlmp/motion/collision.hpp"
#include "ltlmp/motion/mesh.hpp"
#include "ltlmp/motion/world.hpp"
#include "support.hpp"

using namespace ltlmp::motion;
namespace fs = std::filesystem;

namespace {

// OBJ text of axis-aligned boxes (centre, full size), each closed, in one file.
std::string boxes_obj(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& boxes) {
  std::ostringstream os;
  int base = 1;
  for (const auto& [c, s] : boxes) {
    for (int k = 0; k < 8; ++k)
      os << "v " << c.x() + ((k & 1) ? 0.5 : -0.5) * s.x() << " " << c.y() + ((k & 2) ? 0.5 : -0.5) * s.y() << " "
         << c.z() + ((k & 4) ? 0.5 : -0.5) * s.z() << "\n";
    // Outward faces of the cube with corners numbered by their bits (x=1, y=2, z=4).
    const int f[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : f) os << "f " << base + q[0] << " " << base + q[1] << " " << base + q[2] << " " << base + q[3] << "\n";
    base += 8;
  }
  return os.str();
}

// The planar arm (x-z plane) with one obstacle described by `obstacle`.
std::shared_ptr<const World> planar_with(const std::string& name, const std::string& obstacle,
                                         const std::string& extra = "") {
  const std::string urdf = test::source("data/robots/planar3.urdf").string();
  return load_world(test::write_temp(name, "name: m\nlocations:\n  - {name: spot}\nobjects: []\ngeometry:\n"
                                           "  robot: {urdf: " + urdf +
                                               ", base_link: base, tool_link: tool, home: [-1.57, 0.0, 0.0]}\n"
                                               "  obstacles:\n    - " + obstacle + "\n" + extra +
                                               "  locations:\n    spot: {xyz: [0.5, 0.0, 0.0]}\n"));
}

}  // namespace

TEST_CASE("mesh scene: a cube mesh is checked as the box it is, hull or exact, padded or not", "[motion][mesh]") {
  const auto cube = test::write_temp("mesh_scene_cube.obj", boxes_obj({{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.2, 0.3, 0.2)}}));
  const std::string at = "xyz: [0.45, 0.0, 0.30], rpy: [0.0, 0.3, 0.0]";
  const auto box = planar_with("mesh_scene_box.yaml", "{name: b, box: [0.2, 0.3, 0.2], " + at + "}", "  padding: 0.03\n");
  const auto mesh = planar_with("mesh_scene_mesh.yaml", "{name: b, mesh: " + cube.string() + ", " + at + "}",
                                "  padding: 0.03\n");
  REQUIRE(mesh->obstacles.at(0).shape.kind == Shape::Kind::mesh);
  CollisionScene box_exact(*box, 0.0), box_padded(*box);
  CollisionScene hull_exact(*mesh, 0.0, MeshCheck::convex), hull_padded(*mesh, 0.03, MeshCheck::convex);
  CollisionScene tri_exact(*mesh, 0.0, MeshCheck::exact), tri_padded(*mesh, 0.03, MeshCheck::exact);
  std::mt19937_64 rng(11);
  std::size_t hits = 0, padded_only = 0;
  for (int i = 0; i < 4000; ++i) {
    const auto q = test::random_configuration(box->robot, rng);
    const bool e = box_exact.in_collision(q), p = box_padded.in_collision(q);
    // Unpadded: the same solid three ways.
    CHECK(hull_exact.in_collision(q) == e);
    CHECK(tri_exact.in_collision(q) == e);
    // Padded hull: the hull grown by a cube of the padding is the grown box.
    CHECK(hull_padded.in_collision(q) == p);
    // Padded exact mesh: exactly "nearer than the padding" (the box grows
    // more at its corners, so it blocks at least as much).
    const bool t = tri_padded.in_collision(q);
    if (!e) {
      const auto c = box_exact.clearance(q, 1.0);
      REQUIRE(c);
      if (std::abs(c->distance - 0.03) > 1e-4) CHECK(t == (c->distance < 0.03));
    }
    if (t) CHECK(p);
    hits += e;
    padded_only += p && !e;
  }
  CHECK(hits > 100);
  CHECK(padded_only > 10);
}

TEST_CASE("mesh scene: a concave mesh checked exactly lets the arm into it, its hull does not", "[motion][mesh]") {
  // A U-shaped bracket open towards the arm: two jaws and a back wall.
  const auto u = test::write_temp(
      "mesh_scene_u.obj", boxes_obj({{Eigen::Vector3d(0.0, 0.0, 0.12), Eigen::Vector3d(0.3, 0.3, 0.04)},
                                     {Eigen::Vector3d(0.0, 0.0, -0.12), Eigen::Vector3d(0.3, 0.3, 0.04)},
                                     {Eigen::Vector3d(0.13, 0.0, 0.0), Eigen::Vector3d(0.04, 0.3, 0.2)}}));
  const auto w = planar_with("mesh_scene_u.yaml", "{name: u, mesh: " + u.string() + ", xyz: [0.80, 0.0, 0.0]}");
  const auto& m = *w->obstacles.at(0).shape.mesh;
  CHECK(m.triangles.size() == 36);
  CHECK(m.hull_vertices.size() == 8);
  // The arm straight out along x: its tip (0.9 m) is inside the bracket's
  // mouth (x 0.6 .. 0.86 between the jaws), touching nothing.
  const Configuration reach{0.0, 0.0, 0.0};
  CollisionScene exact(*w, 0.0, MeshCheck::exact), hull(*w, 0.0, MeshCheck::convex);
  CHECK_FALSE(exact.in_collision(reach));
  CHECK(hull.in_collision(reach));
  // validate's scene (exact) is never stricter than the planner's hulls.
  std::mt19937_64 rng(5);
  for (int i = 0; i < 2000; ++i) {
    const auto q = test::random_configuration(w->robot, rng);
    if (exact.in_collision(q)) CHECK(hull.in_collision(q));
  }
}

TEST_CASE("mesh scene: a mesh object rests on its bounds' centre and is carried like a box", "[motion][mesh]") {
  // A 4 x 4 x 6 cm block written off-centre in its file: the object frame is
  // the centre of its bounds, so it rests on the surface like the box would.
  const auto block = test::write_temp("mesh_scene_block.obj",
                                      boxes_obj({{Eigen::Vector3d(1.0, 2.0, 3.03), Eigen::Vector3d(0.04, 0.04, 0.06)}}));
  const std::string urdf = test::source("data/robots/planar3.urdf").string();
  auto scenario = [&](const std::string& shape) {
    return "name: m\nlocations:\n  - {name: A}\n  - {name: B}\nobjects:\n  - {name: o, at: A}\ngeometry:\n"
           "  robot: {urdf: " + urdf +
           ", base_link: base, tool_link: tool, gripper_links: [link3], home: [-1.57, 0.0, 0.0]}\n"
           "  objects:\n    o: " + shape +
           "\n  grasp: {approach_axis: x, closing_axis: y, approach_direction: [1, 0], yaw_offsets_deg: [0]}\n"
           "  locations:\n    A: {xyz: [0.75, 0.0, -0.025]}\n    B: {xyz: [0.6, 0.0, 0.25]}\n";
  };
  const auto mesh = load_world(test::write_temp("mesh_scene_obj_mesh.yaml", scenario("{mesh: " + block.string() + "}")));
  const auto box = load_world(test::write_temp("mesh_scene_obj_box.yaml", scenario("{box: [0.04, 0.04, 0.06]}")));
  const Shape& s = mesh->objects.at(0).shape;
  REQUIRE(s.kind == Shape::Kind::mesh);
  CHECK(s.height() == Approx(0.06));
  CHECK(mesh->object_width(0) == Approx(0.04));
  CHECK((mesh->resting_pose(0, 0).translation() - box->resting_pose(0, 0).translation()).norm() < 1e-6);  // the OBJ has 6 digits
  // Same images as the box, and the same collisions resting and held.
  REQUIRE(mesh->images.size() == box->images.size());
  CHECK(mesh->images[0][0].grasp_pre.size() == box->images[0][0].grasp_pre.size());
  CHECK(mesh->unreachable == box->unreachable);
  CollisionScene ms(*mesh), bs(*box);
  std::mt19937_64 rng(3);
  for (const bool held : {false, true}) {
    WorldState st = mesh->initial;
    if (held) {
      st.placement[0] = WorldState::nowhere;
      st.held = 0;
    }
    ms.set_state(st);
    bs.set_state(st);
    for (int i = 0; i < 2000; ++i) {
      const auto q = test::random_configuration(mesh->robot, rng);
      CHECK(ms.in_collision(q) == bs.in_collision(q));
    }
  }
}
