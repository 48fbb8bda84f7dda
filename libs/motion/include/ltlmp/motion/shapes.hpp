#pragma once
// Collision primitives shared by robot links, obstacles and objects.
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace ltlmp::motion {

struct Mesh;
struct PointCloud;

struct Shape {
  enum class Kind { box, cylinder, sphere, capsule, mesh, points };
  Kind kind = Kind::box;
  // box: full extents x, y, z; cylinder/capsule: radius, length (along local
  // z, centred; a capsule's length excludes its end caps); sphere: radius;
  // mesh: the extents of its bounding box (information only: the triangles
  // are in `mesh`, in the shape's own frame, which `pose` places); points
  // (an obstacle only): the extents of its voxels, which are in `cloud`.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // in the owner's frame
  std::shared_ptr<const Mesh> mesh;  // Kind::mesh only; shared by every shape of the same file
  std::shared_ptr<const PointCloud> cloud;  // Kind::points only (point_cloud.hpp)

  static Shape box(double x, double y, double z);
  static Shape cylinder(double radius, double length);
  static Shape sphere(double radius);
  static Shape from_mesh(std::shared_ptr<const Mesh> mesh);
  static Shape from_cloud(std::shared_ptr<const PointCloud> cloud);

  // Extent of the shape along its local z axis (height of a resting object).
  [[nodiscard]] double height() const;
};

// The extent [lo, hi] of shape s, placed at `pose`, along the unit
// direction d (a mesh: of its hull's vertices).
[[nodiscard]] std::pair<double, double> extent_along(const Shape& s, const Eigen::Isometry3d& pose,
                                                     const Eigen::Vector3d& d);

// How the planner checks collisions (geometry key `collision`, plan
// --collision): FCL with meshes as their convex hull (the default: fast, and
// hull-free implies mesh-free) or as the triangles themselves (a BVH), or
// the robot and the held object as conservative sphere sets against the
// obstacles and objects themselves (docs/spheres.md: spheres-free implies
// free for FCL with exact meshes; the fastest).
enum class MeshCheck { convex, exact, spheres };
[[nodiscard]] const char* to_string(MeshCheck m);
// "convex", "exact" or "spheres"; nullopt for anything else.
[[nodiscard]] std::optional<MeshCheck> parse_mesh_check(std::string_view text);

[[nodiscard]] const char* to_string(Shape::Kind kind);

// Pose from xyz and roll-pitch-yaw (URDF convention: R = Rz(y) Ry(p) Rx(r)).
[[nodiscard]] Eigen::Isometry3d pose_from_xyz_rpy(const Eigen::Vector3d& xyz,
                                                  const Eigen::Vector3d& rpy);

}  // namespace ltlmp::motion
