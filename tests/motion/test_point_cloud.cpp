// Point-cloud obstacles (point_cloud.hpp, docs/point-clouds.md): the same
// points read from PLY (ascii, binary), PCD (ascii, binary) and XYZ give the
// same voxels; every point lies in its voxel; the distance field never
// overstates a distance (brute force); bad files name the file and what is
// wrong; in a scene, what the spheres call free the exact octree does too;
// the depth camera sees a box's top where it is.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <ltlmp/motion/collision.hpp>
#include <ltlmp/motion/depth_camera.hpp>
#include <ltlmp/motion/errors.hpp>
#include <ltlmp/motion/point_cloud.hpp>
#include <ltlmp/motion/world.hpp>

using namespace ltlmp::motion;

namespace {

std::filesystem::path cloud_dir() {
  auto d = std::filesystem::path(LTLMP_BINARY_DIR) / "point_cloud_test";
  std::filesystem::create_directories(d);
  return d;
}

std::vector<Eigen::Vector3d> cloud_sample(std::size_t n) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  std::vector<Eigen::Vector3d> p;
  for (std::size_t i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng), 0.5 * u(rng));
  return p;
}

std::filesystem::path cloud_write(const std::string& name, const std::string& text) {
  const auto f = cloud_dir() / name;
  std::ofstream(f, std::ios::binary) << text;
  return f;
}

std::string cloud_error(const std::filesystem::path& f) {
  try {
    (void)load_point_cloud(f, 0.01);
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("point clouds: PLY, PCD and XYZ of the same points give the same voxels", "[motion][points]") {
  const auto pts = cloud_sample(500);
  std::ostringstream ply_ascii, pcd_ascii, xyz;
  ply_ascii << "ply\nformat ascii 1.0\ncomment test\nelement vertex " << pts.size()
            << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nelement face 0\n"
               "property list uchar int vertex_indices\nend_header\n";
  pcd_ascii << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH "
            << pts.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << pts.size() << "\nDATA ascii\n";
  xyz << "# x y z\n";
  std::string pcd_bin = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " +
                        std::to_string(pts.size()) + "\nHEIGHT 1\nPOINTS " + std::to_string(pts.size()) + "\nDATA binary\n";
  std::vector<Eigen::Vector3d> as_float;
  for (const auto& p : pts) {
    const float f[3] = {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
    as_float.emplace_back(f[0], f[1], f[2]);
    ply_ascii.precision(9);
    pcd_ascii.precision(9);
    xyz.precision(9);
    ply_ascii << f[0] << " " << f[1] << " " << f[2] << " 7\n";
    pcd_ascii << f[0] << " " << f[1] << " " << f[2] << " 0\n";
    xyz << f[0] << " " << f[1] << " " << f[2] << "\n";
    char b[12];
    std::memcpy(b, f, 12);
    pcd_bin.append(b, 12);
  }
  write_ply(cloud_dir() / "binary.ply", pts);
  const auto reference = make_point_cloud(as_float, 0.02, "memory");
  for (const auto& f : {cloud_write("ascii.ply", ply_ascii.str()), cloud_dir() / "binary.ply",
                        cloud_write("ascii.pcd", pcd_ascii.str()), cloud_write("binary.pcd", pcd_bin),
                        cloud_write("points.xyz", xyz.str())}) {
    INFO(f);
    const auto c = load_point_cloud(f, 0.02);
    CHECK(c->points_read == pts.size());
    CHECK(c->voxels == reference->voxels);
  }
  // Down-sampled: fewer voxels than points, each point inside its voxel.
  CHECK(reference->voxels.size() < pts.size());
  for (const auto& p : as_float) {
    bool inside = false;
    for (const auto& v : reference->voxels)
      inside = inside || ((p - v).cwiseAbs().maxCoeff() <= 0.01 + 1e-9);
    REQUIRE(inside);
  }
}

TEST_CASE("point clouds: the distance field never overstates the distance to the voxels", "[motion][points]") {
  const auto c = make_point_cloud(cloud_sample(300), 0.01, "memory");
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  std::size_t near = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d q(u(rng), u(rng), u(rng));
    double truth = std::numeric_limits<double>::infinity();
    for (const auto& v : c->voxels)  // to the voxel's cube
      truth = std::min(truth, ((q - v).cwiseAbs() - Eigen::Vector3d::Constant(0.005)).cwiseMax(0.0).norm());
    const double lb = c->field.lower_bound(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()));
    INFO("query " << q.transpose() << ": bound " << lb << ", distance " << truth);
    REQUIRE(lb <= truth + 1e-6);
    if (truth < 0.1) {
      ++near;
      CHECK(lb >= truth - 0.05);  // and not uselessly low
    }
  }
  CHECK(near > 100);
}

TEST_CASE("point clouds: bad files exit with the file and what is wrong", "[motion][points]") {
  CHECK_THAT(cloud_error(cloud_dir() / "missing.ply"), Catch::Contains("missing.ply") && Catch::Contains("cannot be read"));
  CHECK_THAT(cloud_error(cloud_write("empty.xyz", "# nothing\n\n")), Catch::Contains("empty.xyz") && Catch::Contains("no points"));
  CHECK_THAT(cloud_error(cloud_write("nan.xyz", "0 0 0\n0.1 nan 0\n")),
             Catch::Contains("nan.xyz") && Catch::Contains("point 1 is not finite"));
  CHECK_THAT(cloud_error(cloud_write("word.xyz", "0 0 0\n0.1 x 0\n")), Catch::Contains("line 2"));
  CHECK_THAT(cloud_error(cloud_write("noheader.ply", "ply\nformat ascii 1.0\nelement vertex 1\n")),
             Catch::Contains("end_header"));
  CHECK_THAT(cloud_error(cloud_write("nox.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float a\nend_header\n1\n")),
             Catch::Contains("x, y and z"));
  CHECK_THAT(cloud_error(cloud_write("short.ply",
                                     "ply\nformat binary_little_endian 1.0\nelement vertex 5\nproperty float x\n"
                                     "property float y\nproperty float z\nend_header\nabc")),
             Catch::Contains("ends inside vertex 0"));
  CHECK_THAT(cloud_error(cloud_write("zip.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                                                "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary_compressed\n")),
             Catch::Contains("binary_compressed"));
  CHECK_THROWS_AS(make_point_cloud({Eigen::Vector3d::Zero()}, 0.0, "memory"), GeometryError);
}

namespace {
// The planar arm of tests/motion/data/planar_pocket.yaml with its posts as
// a point cloud (points on their surfaces).
std::string cloud_scene(const std::filesystem::path& ply, const std::string& extra = "") {
  return "name: cloud\nlocations:\n  - {name: left}\n  - {name: right}\nobjects: []\ngeometry:\n  robot:\n"
         "    urdf: " + (std::filesystem::path(LTLMP_SOURCE_DIR) / "data/robots/planar3.urdf").string() +
         "\n    base_link: base\n    tool_link: tool\n    gripper_links: [link3]\n    home: [-1.57, 0.0, 0.0]\n"
         "  obstacles:\n    - {name: posts, points: " + ply.string() + ", resolution: 0.005" + extra + "}\n"
         "  locations:\n    left: {xyz: [0.5, 0.0, -0.025]}\n    right: {xyz: [0.3, 0.0, 0.375]}\n";
}
}  // namespace

TEST_CASE("point clouds in a scene: spheres-free is octree-free, and the keys are checked", "[motion][points]") {
  // Two posts' surfaces (boxes 4 x 20 x 4 cm at x 0.13, z +-0.075), sampled.
  std::vector<Eigen::Vector3d> pts;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double zc : {0.075, -0.075})
    for (int i = 0; i < 4000; ++i) {
      Eigen::Vector3d p(0.02 * u(rng), 0.1 * u(rng), 0.02 * u(rng));
      const int face = i % 3;
      p[face] = (i % 2 ? 1.0 : -1.0) * (face == 1 ? 0.1 : 0.02);
      pts.emplace_back(0.13 + p.x(), p.y(), zc + p.z());
    }
  const auto ply = cloud_dir() / "posts.ply";
  write_ply(ply, pts);
  const auto src = cloud_dir() / "cloud.yaml";
  LoadOptions o;
  o.compute_images = false;
  const auto w = load_world_string(cloud_scene(ply), src, o);
  REQUIRE(w->obstacles.size() == 1);
  CHECK(w->obstacles[0].shape.kind == Shape::Kind::points);
  CollisionScene spheres(*w, w->padding, MeshCheck::spheres), exact(*w, 0.0, MeshCheck::exact),
      hulls(*w, w->padding, MeshCheck::convex);
  CHECK(hulls.in_collision(Configuration{0.5236, 0.0, 0.0}));  // the first link through a post
  CHECK(spheres.in_collision(Configuration{0.5236, 0.0, 0.0}));
  CHECK(exact.in_collision(Configuration{-0.5236, 0.0, 0.0}));
  CHECK_FALSE(spheres.in_collision(w->home));
  std::size_t free = 0;
  for (int i = 0; i < 2000; ++i) {
    const Configuration q{3.0 * u(rng), 2.5 * u(rng), 2.5 * u(rng)};
    if (*spheres.sphere_free(q)) {
      ++free;
      INFO("configuration " << q[0] << " " << q[1] << " " << q[2]);
      REQUIRE_FALSE(exact.in_collision(q));
      REQUIRE_FALSE(hulls.in_collision(q));  // the octree grown by the padding
    }
  }
  CHECK(free > 200);

  auto error = [&](const std::string& yaml) {
    try {
      (void)load_world_string(yaml, src, o);
    } catch (const GeometryError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  CHECK_THAT(error(cloud_scene(ply, ", box: [1, 1, 1]")), Catch::Contains("not both points and box"));
  CHECK_THAT(error(cloud_scene(cloud_dir() / "none.ply")),
             Catch::Contains("geometry.obstacles[0].points") && Catch::Contains("none.ply"));
  CHECK_THAT(error(cloud_scene(ply, ", xyz: [0, 0, 0], pose: {xyz: [0, 0, 0]}")), Catch::Contains("not both"));
  // pose: {xyz, rpy} places it as xyz and rpy do.
  const auto moved = load_world_string(cloud_scene(ply, ", pose: {xyz: [0, 0, 1.0]}"), src, o);
  CHECK(moved->obstacles[0].shape.pose.translation().z() == Approx(1.0));
}

TEST_CASE("the depth camera sees a box's top where it is", "[motion][points]") {
  Obstacle box{"box", Shape::box(0.4, 0.4, 0.2), std::nullopt};
  box.shape.pose.translation() = Eigen::Vector3d(0, 0, 0.1);  // top at z 0.2
  DepthCamera cam;
  cam.position = Eigen::Vector3d(0, 0, 1.0);
  cam.look_at = Eigen::Vector3d::Zero();
  cam.up = Eigen::Vector3d::UnitY();
  cam.width = 40;
  cam.height = 30;
  cam.fov_deg = 25;  // the whole view falls on the top (0.8 tan 12.5 deg < 0.2)
  const auto pts = depth_scan(std::span(&box, 1), cam);
  CHECK(pts.size() == 40U * 30U);
  for (const auto& p : pts) {
    CHECK(p.z() == Approx(0.2).margin(1e-9));
    CHECK(std::abs(p.x()) <= 0.2);
  }
  cam.up = Eigen::Vector3d::UnitZ();  // along the view
  CHECK_THROWS_AS(depth_scan(std::span(&box, 1), cam), std::invalid_argument);
}
