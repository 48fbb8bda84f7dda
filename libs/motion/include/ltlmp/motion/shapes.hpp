#pragma once
// Collision primitives shared by robot links, obstacles and objects.
#include <Eigen/Geometry>
#include <string>

namespace ltlmp::motion {

struct Shape {
  enum class Kind { box, cylinder, sphere, capsule };
  Kind kind = Kind::box;
  // box: full extents x, y, z; cylinder/capsule: radius, length (along local
  // z, centred; a capsule's length excludes its end caps); sphere: radius.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // in the owner's frame

  static Shape box(double x, double y, double z);
  static Shape cylinder(double radius, double length);
  static Shape sphere(double radius);

  // Extent of the shape along its local z axis (height of a resting object).
  [[nodiscard]] double height() const;
};

[[nodiscard]] const char* to_string(Shape::Kind kind);

// Pose from xyz and roll-pitch-yaw (URDF convention: R = Rz(y) Ry(p) Rx(r)).
[[nodiscard]] Eigen::Isometry3d pose_from_xyz_rpy(const Eigen::Vector3d& xyz,
                                                  const Eigen::Vector3d& rpy);

}  // namespace ltlmp::motion
