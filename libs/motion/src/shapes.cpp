#include "ltlmp/motion/shapes.hpp"

#include "ltlmp/motion/mesh.hpp"
#include "ltlmp/motion/point_cloud.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ltlmp::motion {

Shape Shape::box(double x, double y, double z) {
  Shape s;
  s.kind = Kind::box;
  s.size = Eigen::Vector3d(x, y, z);
  return s;
}

Shape Shape::cylinder(double radius, double length) {
  Shape s;
  s.kind = Kind::cylinder;
  s.size = Eigen::Vector3d(radius, length, 0.0);
  return s;
}

Shape Shape::sphere(double radius) {
  Shape s;
  s.kind = Kind::sphere;
  s.size = Eigen::Vector3d(radius, 0.0, 0.0);
  return s;
}

namespace {
// A shape of `kind` sized by its geometry's bounds (a mesh's, a cloud's).
Shape with_bounds(Shape::Kind kind, const Eigen::AlignedBox3d& bounds) {
  Shape s;
  s.kind = kind;
  s.size = bounds.sizes();
  return s;
}
}  // namespace

Shape Shape::from_mesh(std::shared_ptr<const Mesh> mesh) {
  Shape s = with_bounds(Kind::mesh, mesh->bounds);
  s.mesh = std::move(mesh);
  return s;
}

Shape Shape::from_cloud(std::shared_ptr<const PointCloud> cloud) {
  Shape s = with_bounds(Kind::points, cloud->bounds);
  s.cloud = std::move(cloud);
  return s;
}

double Shape::height() const {
  switch (kind) {
    case Kind::box: return size.z();
    case Kind::cylinder: return size.y();
    case Kind::capsule: return size.y() + 2.0 * size.x();
    case Kind::sphere: return 2.0 * size.x();
    case Kind::mesh:
    case Kind::points: return size.z();
  }
  return 0.0;
}

const char* to_string(Shape::Kind kind) {
  switch (kind) {
    case Shape::Kind::box: return "box";
    case Shape::Kind::cylinder: return "cylinder";
    case Shape::Kind::sphere: return "sphere";
    case Shape::Kind::capsule: return "capsule";
    case Shape::Kind::mesh: return "mesh";
    case Shape::Kind::points: return "points";
  }
  return "?";
}

std::pair<double, double> extent_along(const Shape& s, const Eigen::Isometry3d& pose, const Eigen::Vector3d& d) {
  const Eigen::Matrix3d r = pose.linear();
  const double centre = pose.translation().dot(d);
  double half = 0.0;
  switch (s.kind) {
    case Shape::Kind::box:
      for (int i = 0; i < 3; ++i) half += std::abs(r.col(i).dot(d)) * 0.5 * s.size[i];
      break;
    case Shape::Kind::cylinder:
    case Shape::Kind::capsule: {
      const double along = std::abs(r.col(2).dot(d));
      half = along * 0.5 * s.size.y() + s.size.x() * std::sqrt(std::max(0.0, 1.0 - along * along));
      if (s.kind == Shape::Kind::capsule) half += along * s.size.x();
      break;
    }
    case Shape::Kind::sphere: half = s.size.x(); break;
    case Shape::Kind::points: {
      // Its voxels' bounding box, placed: the box's extent.
      const Eigen::AlignedBox3d& b = s.cloud->bounds;
      const Eigen::Vector3d c = pose * b.center();
      double h = 0.0;
      for (int i = 0; i < 3; ++i) h += std::abs(r.col(i).dot(d)) * 0.5 * b.sizes()[i];
      return {c.dot(d) - h, c.dot(d) + h};
    }
    case Shape::Kind::mesh: {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      const auto& vs = s.mesh->hull_vertices.empty() ? s.mesh->vertices : s.mesh->hull_vertices;
      for (const auto& v : vs) {
        const double x = (pose * v).dot(d);
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
      return {lo, hi};
    }
  }
  return {centre - half, centre + half};
}

const char* to_string(MeshCheck m) {
  switch (m) {
    case MeshCheck::convex: return "convex";
    case MeshCheck::exact: return "exact";
    case MeshCheck::spheres: return "spheres";
  }
  return "?";
}

std::optional<MeshCheck> parse_mesh_check(std::string_view text) {
  for (auto m : {MeshCheck::convex, MeshCheck::exact, MeshCheck::spheres})
    if (text == to_string(m)) return m;
  return std::nullopt;
}

Eigen::Isometry3d pose_from_xyz_rpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = xyz;
  t.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

}  // namespace ltlmp::motion
