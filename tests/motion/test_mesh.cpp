// Mesh files (assimp) and convex hulls (qhull): real robot meshes read in
// metres, Collada units and axes handled as ROS does, hulls that contain
// their points with outward triangles, the cache, and the errors.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <unistd.h>  // getpid

#include "ltlmp/motion/errors.hpp"
#include "ltlmp/motion/mesh.hpp"

using Catch::Matchers::Contains;
using ltlmp::motion::convex_hull;
using ltlmp::motion::GeometryError;
using ltlmp::motion::load_mesh;
using ltlmp::motion::Mesh;
using ltlmp::motion::meshes_read;

namespace {

namespace fs = std::filesystem;
using Triangles = std::vector<std::array<std::uint32_t, 3>>;

const fs::path robots = fs::path(LTLMP_SOURCE_DIR) / "data/robots/example-robot-data/robots";

// A fresh directory for this process's files, removed at exit.
const fs::path& temp_dir() {
  struct Dir {
    fs::path path;
    Dir() {
      path = fs::temp_directory_path() / ("ltlmp_test_mesh_" + std::to_string(::getpid()));
      fs::remove_all(path);
      fs::create_directories(path);
    }
    ~Dir() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static const Dir dir;
  return dir.path;
}

fs::path write_file(const std::string& name, const std::string& bytes) {
  const fs::path p = temp_dir() / name;
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

// A binary STL of `tris` (three corners each).
std::string binary_stl(const std::vector<std::array<std::array<float, 3>, 3>>& tris) {
  std::string s(80, '\0');
  auto put = [&s](const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); };
  const auto count = static_cast<std::uint32_t>(tris.size());
  put(&count, 4);
  for (const auto& t : tris) {
    const float normal[3] = {0.0f, 0.0f, 0.0f};
    put(normal, sizeof normal);
    for (const auto& corner : t) put(corner.data(), 12);
    const std::uint16_t attributes = 0;
    put(&attributes, 2);
  }
  return s;
}

// The four faces of the tetrahedron (0,0,0) (1,0,0) (0,2,0) (0,0,3) as an
// ASCII STL.
std::string ascii_tetrahedron() {
  const char* faces[4][3] = {{"0 0 0", "0 2 0", "1 0 0"},
                             {"0 0 0", "1 0 0", "0 0 3"},
                             {"0 0 0", "0 0 3", "0 2 0"},
                             {"1 0 0", "0 2 0", "0 0 3"}};
  std::string s = "solid tetra\n";
  for (const auto& f : faces) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (const char* v : f) s += std::string("   vertex ") + v + "\n";
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid tetra\n";
}

// A Collada file with one tetrahedron, in millimetres, placed by two nested
// nodes (translate 10 0 0; then translate 0 0 5 and a quarter turn about z).
// Expected in metres, for every up axis: (0.01 0 0.005), (0.01 0.1 0.005),
// (-0.19 0 0.005), (0.01 0 0.305).
std::string collada_tetrahedron(const std::string& up_axis) {
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="millimetre" meter="0.001"/><up_axis>)" +
         up_axis + R"(</up_axis></asset>
  <library_geometries>
    <geometry id="g" name="g"><mesh>
      <source id="g-pos"><float_array id="g-pos-arr" count="12">0 0 0 100 0 0 0 200 0 0 0 300</float_array>
        <technique_common><accessor source="#g-pos-arr" count="4" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="g-vtx"><input semantic="POSITION" source="#g-pos"/></vertices>
      <triangles count="4"><input semantic="VERTEX" source="#g-vtx" offset="0"/><p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="S" name="S">
    <node id="a" name="a" type="NODE"><translate>10 0 0</translate>
      <node id="b" name="b" type="NODE"><translate>0 0 5</translate><rotate>0 0 1 90</rotate>
        <instance_geometry url="#g"/></node>
    </node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#S"/></scene>
</COLLADA>
)";
}

bool has_vertex(const Mesh& m, const Eigen::Vector3d& p, double tol = 1e-7) {
  return std::any_of(m.vertices.begin(), m.vertices.end(), [&](const auto& v) { return (v - p).norm() < tol; });
}

void check_bounds(const Eigen::AlignedBox3d& b, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double tol) {
  INFO("bounds " << b.min().transpose() << " .. " << b.max().transpose());
  for (int k = 0; k < 3; ++k) {
    CHECK(b.min()[k] == Approx(lo[k]).margin(tol));
    CHECK(b.max()[k] == Approx(hi[k]).margin(tol));
  }
}

// Signed volume enclosed by outward triangles (positive when outward).
double volume(const std::vector<Eigen::Vector3d>& v, const Triangles& t) {
  double sum = 0.0;
  for (const auto& f : t) sum += v[f[0]].dot(v[f[1]].cross(v[f[2]]));
  return sum / 6.0;
}

// The hull is a closed convex surface, outward, over compact vertex ids, and
// every point is inside or on it.
void check_hull(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& hv,
                const Triangles& ht) {
  REQUIRE(hv.size() >= 4);
  REQUIRE(ht.size() >= 4);
  std::vector<int> used(hv.size(), 0);
  for (const auto& t : ht)
    for (const auto i : t) {
      REQUIRE(i < hv.size());
      ++used[i];
    }
  CHECK(std::count(used.begin(), used.end(), 0) == 0);

  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& v : hv) centre += v;
  centre /= static_cast<double>(hv.size());
  std::size_t outside = 0, inward = 0;
  for (const auto& t : ht) {
    const Eigen::Vector3d n = (hv[t[1]] - hv[t[0]]).cross(hv[t[2]] - hv[t[0]]).normalized();
    if (n.dot(hv[t[0]] - centre) <= 0.0) ++inward;
    for (const auto& p : points)
      if (n.dot(p - hv[t[0]]) > 1e-9) ++outside;
  }
  CHECK(inward == 0);
  CHECK(outside == 0);
  CHECK(volume(hv, ht) > 0.0);

  // Closed and consistently oriented: each directed edge once, and its
  // reverse once.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& t : ht)
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  std::size_t unmatched = 0;
  for (const auto& [e, n] : edges)
    if (n != 1 || edges.count({e.second, e.first}) == 0 || edges.at({e.second, e.first}) != 1) ++unmatched;
  CHECK(unmatched == 0);
}

void check_mesh(const Mesh& m) {
  REQUIRE(!m.vertices.empty());
  REQUIRE(!m.triangles.empty());
  for (const auto& t : m.triangles)
    for (const auto i : t) REQUIRE(i < m.vertices.size());
  Eigen::AlignedBox3d b;
  b.setEmpty();
  for (const auto& v : m.vertices) b.extend(v);
  CHECK(b.isApprox(m.bounds));
  check_hull(m.vertices, m.hull_vertices, m.hull_triangles);
}

std::vector<Eigen::Vector3d> unit_cube_corners() {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < 8; ++i) p.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  return p;
}

}  // namespace

TEST_CASE("mesh: Panda link0 (binary STL) is read in metres", "[mesh]") {
  const auto m = load_mesh(robots / "panda_description/meshes/collision/link0.stl");
  check_mesh(*m);
  // The base casting: 0.14 m tall, 0.23 m long, 0.19 m wide, standing on z = 0.
  check_bounds(m->bounds, {-0.15408, -0.09461, -0.00003}, {0.07157, 0.09467, 0.14000}, 1e-4);
  CHECK(m->source == fs::weakly_canonical(robots / "panda_description/meshes/collision/link0.stl").string());
  // Joined: the 200 triangles share their corners.
  CHECK(m->triangles.size() == 200);
  CHECK(m->vertices.size() < 200);
}

TEST_CASE("mesh: every Panda, UR5 and PR2 collision mesh loads, inside its hull", "[mesh]") {
  std::vector<fs::path> files;
  for (const auto* dir :
       {"panda_description/meshes/collision", "ur_description/meshes/ur5/collision", "pr2_description/meshes"})
    for (const auto& e : fs::recursive_directory_iterator(robots / dir))
      if (e.is_regular_file() && e.path().extension() == ".stl") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  CHECK(files.size() == 9 + 7 + 16);
  for (const auto& f : files) {
    INFO(f.string());
    const auto m = load_mesh(f);
    check_mesh(*m);
    // Metres: every robot link is between 2 cm and 1 m across.
    const double size = m->bounds.sizes().maxCoeff();
    CHECK(size > 0.02);
    CHECK(size < 1.0);
  }
}

TEST_CASE("mesh: Baxter Collada meshes keep their z-up axes and metre unit", "[mesh]") {
  // robots.md: the torso as a box 0.40 x 0.36 x 0.94 centred (-0.01, 0, 0.406)
  // (its y leaves out the arm mounts, which the mesh's bounds include); the
  // pedestal 0.92 x 0.83 x 0.86 centred (-0.04, 0, -0.49), the floor at
  // z = -0.93. Had the up axis been applied, y and z would be swapped.
  const auto torso = load_mesh(robots / "baxter_description/meshes/torso/base_link_collision.DAE");
  check_mesh(*torso);
  CHECK(torso->bounds.sizes().x() == Approx(0.40).margin(0.02));
  CHECK(torso->bounds.sizes().z() == Approx(0.94).margin(0.02));
  CHECK(torso->bounds.center().x() == Approx(-0.01).margin(0.02));
  CHECK(torso->bounds.center().y() == Approx(0.0).margin(0.02));
  CHECK(torso->bounds.center().z() == Approx(0.406).margin(0.02));
  check_bounds(torso->bounds, {-0.21778, -0.33557, -0.06152}, {0.19951, 0.33513, 0.87525}, 1e-4);

  const auto pedestal = load_mesh(robots / "baxter_description/meshes/base/pedestal_link_collision.DAE");
  check_mesh(*pedestal);
  const Eigen::Vector3d size = pedestal->bounds.sizes(), centre = pedestal->bounds.center();
  CHECK(size.x() == Approx(0.92).margin(0.02));
  CHECK(size.y() == Approx(0.83).margin(0.02));
  CHECK(size.z() == Approx(0.86).margin(0.02));
  CHECK(centre.x() == Approx(-0.04).margin(0.02));
  CHECK(centre.y() == Approx(0.0).margin(0.02));
  CHECK(centre.z() == Approx(-0.49).margin(0.02));
  CHECK(pedestal->bounds.min().z() == Approx(-0.93).margin(0.01));
  check_bounds(pedestal->bounds, {-0.50197, -0.41566, -0.92418}, {0.41707, 0.41566, -0.06152}, 1e-4);
  // The torso stands on the pedestal.
  CHECK(torso->bounds.min().z() == Approx(pedestal->bounds.max().z()).margin(1e-6));
}

TEST_CASE("mesh: a Collada unit is applied once, node transforms fully, the up axis not", "[mesh]") {
  for (const std::string up : {"Y_UP", "Z_UP", "X_UP"}) {
    INFO(up);
    const auto m = load_mesh(write_file("tetra_" + up + ".dae", collada_tetrahedron(up)));
    REQUIRE(m->vertices.size() == 4);
    REQUIRE(m->triangles.size() == 4);
    CHECK(has_vertex(*m, {0.01, 0.0, 0.005}));
    CHECK(has_vertex(*m, {0.01, 0.1, 0.005}));
    CHECK(has_vertex(*m, {-0.19, 0.0, 0.005}));
    CHECK(has_vertex(*m, {0.01, 0.0, 0.305}));
    check_bounds(m->bounds, {-0.19, 0.0, 0.005}, {0.01, 0.1, 0.305}, 1e-7);
    check_mesh(*m);
  }
  // Scale on top of the unit, per axis.
  const auto m = load_mesh(temp_dir() / "tetra_Z_UP.dae", Eigen::Vector3d(2.0, 1.0, 0.5));
  check_bounds(m->bounds, {-0.38, 0.0, 0.0025}, {0.02, 0.1, 0.1525}, 1e-7);
  // Upper-case extension, as Baxter's files have.
  fs::copy_file(temp_dir() / "tetra_Z_UP.dae", temp_dir() / "TETRA.DAE");
  check_bounds(load_mesh(temp_dir() / "TETRA.DAE")->bounds, {-0.19, 0.0, 0.005}, {0.01, 0.1, 0.305}, 1e-7);
}

TEST_CASE("mesh: ASCII STL, upper-case .STL, binary STL and OBJ, scaled per axis", "[mesh]") {
  const Eigen::Vector3d lo(0, 0, 0), hi(1, 2, 3);
  for (const std::string name : {"tetra_ascii.stl", "TETRA_ASCII.STL"}) {
    INFO(name);
    const auto m = load_mesh(write_file(name, ascii_tetrahedron()));
    CHECK(m->vertices.size() == 4);
    CHECK(m->triangles.size() == 4);
    check_bounds(m->bounds, lo, hi, 1e-12);
    check_mesh(*m);
    CHECK(volume(m->hull_vertices, m->hull_triangles) == Approx(1.0));
  }

  const auto bin = load_mesh(write_file("TETRA_BINARY.STL", binary_stl({{{{0, 0, 0}, {0, 2, 0}, {1, 0, 0}}},
                                                                        {{{0, 0, 0}, {1, 0, 0}, {0, 0, 3}}},
                                                                        {{{0, 0, 0}, {0, 0, 3}, {0, 2, 0}}},
                                                                        {{{1, 0, 0}, {0, 2, 0}, {0, 0, 3}}}})));
  CHECK(bin->vertices.size() == 4);
  check_bounds(bin->bounds, lo, hi, 1e-12);

  // OBJ: a unit cube of quads (triangulated), with a line and a point that
  // are dropped.
  const std::string obj =
      "# cube\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\nl 1 7\np 2\n";
  const auto cube = load_mesh(write_file("cube.obj", obj));
  CHECK(cube->triangles.size() == 12);
  CHECK(cube->vertices.size() == 8);
  check_bounds(cube->bounds, {0, 0, 0}, {1, 1, 1}, 1e-12);
  check_mesh(*cube);
  CHECK(volume(cube->vertices, cube->triangles) == Approx(1.0));

  const auto scaled = load_mesh(temp_dir() / "cube.obj", Eigen::Vector3d(2.0, 1.0, 0.5));
  CHECK(scaled != cube);
  check_bounds(scaled->bounds, {0, 0, 0}, {2, 1, 0.5}, 1e-12);
  check_mesh(*scaled);
  CHECK(volume(scaled->hull_vertices, scaled->hull_triangles) == Approx(1.0));
}

TEST_CASE("mesh: one read per canonical path and scale, shared across threads", "[mesh]") {
  const fs::path file = write_file("cache_cube.obj",
                                   "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                                   "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  const std::size_t before = meshes_read();
  const auto a = load_mesh(file);
  CHECK(meshes_read() == before + 1);
  // The same file by another spelling of its path.
  const auto b = load_mesh(temp_dir() / "." / ".." / temp_dir().filename() / "cache_cube.obj");
  CHECK(b == a);
  CHECK(meshes_read() == before + 1);
  // Another scale is another mesh; the same scale again is shared.
  const auto c = load_mesh(file, Eigen::Vector3d(1.0, 1.0, 2.0));
  CHECK(c != a);
  CHECK(meshes_read() == before + 2);
  CHECK(load_mesh(file, Eigen::Vector3d(1.0, 1.0, 2.0)) == c);
  CHECK(meshes_read() == before + 2);

  // Threads loading one new file all get one mesh.
  const fs::path shared = write_file("cache_tetra.stl", ascii_tetrahedron());
  std::vector<std::shared_ptr<const Mesh>> got(8);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < got.size(); ++i) threads.emplace_back([&, i] { got[i] = load_mesh(shared); });
  for (auto& t : threads) t.join();
  for (const auto& g : got) CHECK(g == got.front());
  CHECK(load_mesh(shared) == got.front());
}

TEST_CASE("mesh: file errors name the file", "[mesh]") {
  const fs::path missing = temp_dir() / "no_such_mesh.stl";
  CHECK_THROWS_MATCHES(load_mesh(missing), GeometryError,
                       Catch::Matchers::Message("mesh file '" + missing.string() + "' not found"));

  auto check_error = [](const fs::path& f, const std::string& part,
                        const Eigen::Vector3d& scale = Eigen::Vector3d::Ones()) {
    INFO(f.string() << " scale " << scale.transpose());
    try {
      (void)load_mesh(f, scale);
      FAIL("no GeometryError");
    } catch (const GeometryError& e) {
      const std::string message = e.what();
      CHECK_THAT(message, Contains("'" + f.string() + "'"));
      CHECK_THAT(message, Contains(part));
      CHECK(message.find('\n') == std::string::npos);
    }
  };
  std::mt19937 random(7);
  std::string garbage(300, '\0');
  for (auto& ch : garbage) ch = static_cast<char>(random() & 0xff);
  check_error(write_file("garbage.stl", garbage), "could not be read");
  check_error(write_file("garbage.dae", "this is not a mesh\n"), "could not be read");
  check_error(write_file("garbage.xyz", "this is not a mesh\n"), "could not be read");
  check_error(write_file("empty.stl", ""), "could not be read");
  check_error(write_file("empty_binary.stl", binary_stl({})), "could not be read");
  check_error(write_file("empty_ascii.stl", "solid empty\nendsolid empty\n"), "");
  check_error(write_file("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\np 1\n"), "has no triangles");
  // Triangles that are all slivers (a repeated corner) are no triangles.
  check_error(write_file("slivers.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2\nf 1 3 3\n"), "has no triangles");
  check_error(temp_dir(), "is not a regular file");
  // One triangle has no solid hull... thickened; three points have none.
  check_error(write_file("triangle.stl", binary_stl({{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}}})), "4 distinct points");

  const fs::path tetra = write_file("scale_tetra.stl", ascii_tetrahedron());
  for (const Eigen::Vector3d& bad :
       {Eigen::Vector3d(0, 1, 1), Eigen::Vector3d(1, 1, std::nan("")),
        Eigen::Vector3d(std::numeric_limits<double>::infinity(), 1, 1)})
    check_error(tetra, "must be finite and non-zero", bad);
  CHECK_NOTHROW(load_mesh(tetra, Eigen::Vector3d(1e-3, 1e-3, 1e-3)));
  // A negative factor mirrors (TIAGo++ mirrors one arm's meshes for the
  // other): the vertices mirrored, the triangles still facing outwards.
  const auto plain = load_mesh(tetra), mirrored = load_mesh(tetra, Eigen::Vector3d(1, -1, -1));
  REQUIRE(mirrored->vertices.size() == plain->vertices.size());
  for (std::size_t i = 0; i < plain->vertices.size(); ++i)
    CHECK(mirrored->vertices[i].isApprox(plain->vertices[i].cwiseProduct(Eigen::Vector3d(1, -1, -1))));
  auto outward = [](const Mesh& m) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& v : m.vertices) c += v;
    c /= static_cast<double>(m.vertices.size());
    for (const auto& t : m.triangles) {
      const Eigen::Vector3d n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
      if (n.dot(m.vertices[t[0]] - c) <= 0.0) return false;
    }
    return true;
  };
  CHECK(outward(*plain));
  CHECK(outward(*mirrored));
  // A mirror in one axis only (an odd number) flips too; two (even) rotate.
  CHECK(outward(*load_mesh(tetra, Eigen::Vector3d(-2, 1, 1))));
  const auto mirrored_y = load_mesh(tetra, Eigen::Vector3d(1, -1, 1));
  CHECK(mirrored_y->bounds.min().y() == Approx(-plain->bounds.max().y()));
  CHECK(mirrored_y->hull_triangles.size() == plain->hull_triangles.size());
}

TEST_CASE("convex hull: a cube with interior points", "[mesh]") {
  std::vector<Eigen::Vector3d> points = unit_cube_corners();
  std::mt19937 random(1);
  std::uniform_real_distribution<double> inside(0.01, 0.99);
  for (int i = 0; i < 200; ++i) points.emplace_back(inside(random), inside(random), inside(random));
  // Points on the faces and duplicates of corners are no vertices either.
  points.emplace_back(0.5, 0.5, 0.0);
  points.emplace_back(1.0, 0.3, 0.7);
  points.emplace_back(1.0, 1.0, 1.0);
  std::shuffle(points.begin(), points.end(), random);

  std::vector<Eigen::Vector3d> hv;
  Triangles ht;
  convex_hull(points, hv, ht, "cube");
  CHECK(hv.size() == 8);
  CHECK(ht.size() == 12);
  // Its vertices are the corners, exactly.
  for (const auto& v : hv) CHECK((v.array() == 0.0 || v.array() == 1.0).all());
  check_hull(points, hv, ht);
  CHECK(volume(hv, ht) == Approx(1.0));
  // Outward: each triangle's normal points away from the centre.
  for (const auto& t : ht) {
    const Eigen::Vector3d n = (hv[t[1]] - hv[t[0]]).cross(hv[t[2]] - hv[t[0]]);
    const Eigen::Vector3d mid = (hv[t[0]] + hv[t[1]] + hv[t[2]]) / 3.0;
    CHECK(n.dot(mid - Eigen::Vector3d(0.5, 0.5, 0.5)) > 0.0);
  }

  // The output vectors are replaced, not appended to.
  convex_hull(unit_cube_corners(), hv, ht, "cube");
  CHECK(hv.size() == 8);
  CHECK(ht.size() == 12);
}

TEST_CASE("convex hull: a flat set is thickened by 1e-6 m, or refused", "[mesh]") {
  // A square tilted out of every coordinate plane.
  const Eigen::Matrix3d r =
      (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY())).matrix();
  const Eigen::Vector3d normal = r.col(2), origin(0.2, -0.1, 0.4);
  std::vector<Eigen::Vector3d> square;
  for (const auto& [x, y] : {std::pair{0.0, 0.0}, {0.3, 0.0}, {0.3, 0.3}, {0.0, 0.3}, {0.15, 0.1}})
    square.push_back(origin + r * Eigen::Vector3d(x, y, 0.0));

  std::vector<Eigen::Vector3d> hv;
  Triangles ht;
  convex_hull(square, hv, ht, "square");
  CHECK(hv.size() == 8);
  CHECK(ht.size() == 12);
  check_hull(square, hv, ht);
  double lo = 1.0, hi = -1.0;
  for (const auto& v : hv) {
    lo = std::min(lo, normal.dot(v - origin));
    hi = std::max(hi, normal.dot(v - origin));
  }
  CHECK(lo == Approx(-1e-6).margin(1e-9));
  CHECK(hi == Approx(1e-6).margin(1e-9));
  CHECK(volume(hv, ht) == Approx(0.09 * 2e-6).epsilon(1e-6));

  CHECK_THROWS_MATCHES(convex_hull(square, hv, ht, "the square", false), GeometryError,
                       Catch::Matchers::Message("the square: convex hull of a flat point set"));

  // A flat mesh file gets the thin solid too.
  const auto plate = load_mesh(write_file("plate.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"));
  CHECK(plate->triangles.size() == 2);
  CHECK(plate->hull_vertices.size() == 8);
  check_hull(plate->vertices, plate->hull_vertices, plate->hull_triangles);
}

TEST_CASE("convex hull: too few distinct points, collinear or non-finite points are refused", "[mesh]") {
  std::vector<Eigen::Vector3d> hv;
  Triangles ht;
  const std::vector<Eigen::Vector3d> three{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  CHECK_THROWS_MATCHES(convex_hull(three, hv, ht, "three"), GeometryError,
                       Catch::Matchers::Message("three: convex hull needs 4 distinct points, has 3"));
  const std::vector<Eigen::Vector3d> repeated{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 0}};
  CHECK_THROWS_MATCHES(convex_hull(repeated, hv, ht, "repeated"), GeometryError,
                       Catch::Matchers::Message("repeated: convex hull needs 4 distinct points, has 3"));
  CHECK_THROWS_AS(convex_hull({}, hv, ht, "none"), GeometryError);
  const std::vector<Eigen::Vector3d> line{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {-1, -1, -1}};
  CHECK_THROWS_MATCHES(convex_hull(line, hv, ht, "line"), GeometryError,
                       Catch::Matchers::Message("line: convex hull of points on a line"));
  std::vector<Eigen::Vector3d> bad = unit_cube_corners();
  bad.emplace_back(std::nan(""), 0.0, 0.0);
  CHECK_THROWS_WITH(convex_hull(bad, hv, ht, "nan"), Contains("nan: ") && Contains("not finite"));
}
