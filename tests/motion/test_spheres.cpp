// Sphere sets (spheres.hpp): every point of a shape lies in some sphere
// (random points inside the solid, on a mesh's triangles, and grown by the
// padding), the counts stay within the cap, and the reported overshoot agrees
// with one measured independently (points on the spheres, their exact
// distance to a box).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include <ltlmp/motion/mesh.hpp>
#include <ltlmp/motion/spheres.hpp>

using namespace ltlmp::motion;

namespace {

const std::filesystem::path kPandaMeshes =
    std::filesystem::path(LTLMP_SOURCE_DIR) / "data/robots/example-robot-data/robots/panda_description/meshes/collision";

Eigen::Vector3d sphere_test_in_box(std::mt19937& rng, const Eigen::Vector3d& half) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return {u(rng) * half.x(), u(rng) * half.y(), u(rng) * half.z()};
}

Eigen::Vector3d sphere_test_unit(std::mt19937& rng) {
  std::normal_distribution<double> n;
  Eigen::Vector3d v(n(rng), n(rng), n(rng));
  return v.normalized();
}

// Distance from p to an axis-aligned box of half-extents h centred at 0.
double sphere_test_box_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& h) {
  return (p.cwiseAbs() - h).cwiseMax(0.0).norm();
}

}  // namespace

TEST_CASE("sphere sets: a box is covered, within the cap, and its overshoot is what it is", "[motion][spheres]") {
  const Eigen::Vector3d size(0.40, 0.10, 0.06);
  Shape box = Shape::box(size.x(), size.y(), size.z());
  // A piece a x b x c overshoots by its half-diagonal less half its
  // thinnest side: 16 pieces of 5 x 5 x 6 cm, 2.1 cm.
  SphereOptions o;
  o.max_overshoot = 0.025;
  const SphereSet set = sphere_set(box, o);
  INFO(set.spheres.size() << " spheres, overshoot " << set.overshoot);
  CHECK(set.spheres.size() <= o.max_spheres);
  CHECK(set.spheres.size() > 1);
  CHECK(set.overshoot <= o.max_overshoot);
  std::mt19937 rng(1);
  const Eigen::Vector3d half = size / 2;
  for (int i = 0; i < 20000; ++i) REQUIRE(covers(set, sphere_test_in_box(rng, half)));
  for (int k = 0; k < 8; ++k)
    CHECK(covers(set, Eigen::Vector3d((k & 1) ? half.x() : -half.x(), (k & 2) ? half.y() : -half.y(),
                                      (k & 4) ? half.z() : -half.z())));
  // Independently: points on the spheres and their exact distance to the box.
  double measured = 0;
  for (const auto& s : set.spheres)
    for (int i = 0; i < 2000; ++i) measured = std::max(measured, sphere_test_box_distance(s.center + s.radius * sphere_test_unit(rng), half));
  CHECK(measured <= set.overshoot + 1e-4);
  CHECK(measured >= set.overshoot - 1e-3);

  SECTION("a tighter overshoot takes more spheres, and the cap holds") {
    o.max_overshoot = 0.002;
    o.max_spheres = 8;
    const SphereSet few = sphere_set(box, o);
    CHECK(few.spheres.size() <= 8);
    CHECK(few.overshoot > 0.002);  // the cap stopped it
    for (int i = 0; i < 5000; ++i) REQUIRE(covers(few, sphere_test_in_box(rng, half)));
    o.max_spheres = 256;
    const SphereSet many = sphere_set(box, o);
    CHECK(many.spheres.size() > set.spheres.size());
    CHECK(many.overshoot < set.overshoot);
  }
  SECTION("padding: the box grown by it is covered") {
    o.padding = 0.02;
    const SphereSet padded = sphere_set(box, o);
    for (int i = 0; i < 20000; ++i) {
      // A point of the box, moved up to the padding in any direction.
      const Eigen::Vector3d p = sphere_test_in_box(rng, half) + 0.02 * std::cbrt(std::uniform_real_distribution<>(0, 1)(rng)) * sphere_test_unit(rng);
      REQUIRE(covers(padded, p));
    }
  }
  SECTION("a placed box: the spheres move with its pose") {
    box.pose = Eigen::Translation3d(0.3, -0.2, 1.0) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
    const SphereSet moved = sphere_set(box, o);
    for (int i = 0; i < 5000; ++i) REQUIRE(covers(moved, box.pose * sphere_test_in_box(rng, half)));
  }
}

TEST_CASE("sphere sets: cylinders, capsules and spheres are covered", "[motion][spheres]") {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double r = 0.05, len = 0.3;
  SphereOptions o;
  o.max_overshoot = 0.005;
  auto in_disc = [&] {
    const double a = 2 * std::numbers::pi * u(rng), rho = r * std::sqrt(u(rng));
    return Eigen::Vector2d(rho * std::cos(a), rho * std::sin(a));
  };
  const SphereSet cyl = sphere_set(Shape::cylinder(r, len), o);
  CHECK(cyl.spheres.size() <= o.max_spheres);
  for (int i = 0; i < 20000; ++i) {
    const auto d = in_disc();
    REQUIRE(covers(cyl, Eigen::Vector3d(d.x(), d.y(), (u(rng) - 0.5) * len)));
  }
  // The rim, where the circumscribed prism is tightest.
  for (int i = 0; i < 360; ++i) {
    const double a = i * std::numbers::pi / 180;
    CHECK(covers(cyl, Eigen::Vector3d(r * std::cos(a), r * std::sin(a), len / 2)));
  }

  Shape cap = Shape::cylinder(r, len);
  cap.kind = Shape::Kind::capsule;
  const SphereSet caps = sphere_set(cap, o);
  CHECK(caps.overshoot <= o.max_overshoot + 1e-12);
  for (int i = 0; i < 20000; ++i) {
    // A point of the capsule: a segment point and a ball of radius r around it.
    const double z = (u(rng) - 0.5) * len;
    const Eigen::Vector3d p = Eigen::Vector3d(0, 0, z) + r * std::cbrt(u(rng)) * sphere_test_unit(rng);
    REQUIRE(covers(caps, p));
  }

  const SphereSet ball = sphere_set(Shape::sphere(0.07), o);
  REQUIRE(ball.spheres.size() == 1);
  CHECK(ball.spheres[0].radius == Approx(0.07));
  CHECK(ball.overshoot == 0);
}

TEST_CASE("sphere sets: a Panda link's hull, and its triangles when checked exactly", "[motion][spheres]") {
  const auto mesh = load_mesh(kPandaMeshes / "link4.stl");
  const Shape link = Shape::from_mesh(mesh);
  SphereOptions o;
  o.max_overshoot = 0.01;
  const SphereSet hull = sphere_set(link, o);
  INFO(hull.spheres.size() << " spheres, overshoot " << hull.overshoot);
  CHECK(hull.spheres.size() <= o.max_spheres);
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::size_t> pick(0, mesh->hull_vertices.size() - 1);
  std::gamma_distribution<double> g(1.0);
  for (const auto& v : mesh->vertices) REQUIRE(covers(hull, v));
  for (int i = 0; i < 20000; ++i) {
    // A random point of the hull: a convex combination of four of its vertices.
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    double total = 0;
    for (int k = 0; k < 4; ++k) {
      const double w = g(rng);
      p += w * mesh->hull_vertices[pick(rng)];
      total += w;
    }
    REQUIRE(covers(hull, p / total));
  }

  o.meshes = MeshCheck::exact;
  const SphereSet tri = sphere_set(link, o);
  CHECK(tri.spheres.size() <= o.max_spheres);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const auto& t : mesh->triangles) {
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Eigen::Vector3d p = mesh->vertices[t[0]] + a * (mesh->vertices[t[1]] - mesh->vertices[t[0]]) +
                              b * (mesh->vertices[t[2]] - mesh->vertices[t[0]]);
    REQUIRE(covers(tri, p));
  }
}

TEST_CASE("sphere sets: bad options are refused", "[motion][spheres]") {
  SphereOptions o;
  o.max_overshoot = 0;
  CHECK_THROWS_WITH(sphere_set(Shape::box(1, 1, 1), o), Catch::Contains("overshoot must be positive"));
  o.max_overshoot = 0.01;
  o.padding = -1;
  CHECK_THROWS_WITH(sphere_set(Shape::box(1, 1, 1), o), Catch::Contains("padding not negative"));
}
