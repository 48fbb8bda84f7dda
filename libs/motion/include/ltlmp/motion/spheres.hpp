#pragma once
// Conservative sphere sets for collision shapes (issue 34, docs/spheres.md):
// a few spheres whose union contains a shape as the collision checker sees
// it, so that a configuration whose spheres touch nothing is free for FCL
// too. Built by splitting the shape, as a convex solid (a primitive, a
// mesh's hull) or as its triangles (a mesh checked exactly), at the middle
// of its longest extent until each piece's bounding sphere overshoots the
// piece by at most `max_overshoot`: a piece of a convex solid cut by a plane
// is the convex hull of its vertices on that side and of its edges' crossings
// of the plane, so each sphere, which holds those points, holds its piece.
#include <Eigen/Geometry>
#include <cstddef>
#include <span>
#include <vector>

#include "ltlmp/motion/shapes.hpp"

namespace ltlmp::motion {

struct Sphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0;
};

struct SphereOptions {
  // Split a piece while its sphere reaches further than this beyond it
  // (metres; the Hausdorff distance from sphere to piece).
  double max_overshoot = 0.01;
  // At most this many spheres per shape: the worst piece is split first,
  // and the split stops here whatever the overshoot.
  std::size_t max_spheres = 32;
  // Every radius grown by this (metres): the union then contains the shape
  // grown by it (its Minkowski sum with a ball).
  double padding = 0;
  // Meshes: their convex hull (what MeshCheck::convex checks) or their
  // triangles (MeshCheck::exact, e.g. a concave gripper, whose hull would
  // fill the space between the fingers).
  MeshCheck meshes = MeshCheck::convex;
};

struct SphereSet {
  std::vector<Sphere> spheres;  // in the frame the shapes' poses are in
  // The largest distance from a point of a sphere to the piece it covers
  // (before padding): the support functions' largest difference over 256
  // directions, to the piece's convex hull.
  double overshoot = 0;
};

// The spheres of one shape (its pose applied). A capsule is covered by
// spheres along its axis, a sphere by itself, a cylinder by its
// circumscribed 16-sided prism, a box and a mesh hull as they are.
[[nodiscard]] SphereSet sphere_set(const Shape& shape, const SphereOptions& options = {});

// The spheres of several shapes (a link's), one after the other; the
// overshoot is the largest of theirs.
[[nodiscard]] SphereSet sphere_set(std::span<const Shape> shapes, const SphereOptions& options = {});

// Whether p lies in some sphere of `set` (within `tolerance`).
[[nodiscard]] bool covers(const SphereSet& set, const Eigen::Vector3d& p, double tolerance = 1e-9);

}  // namespace ltlmp::motion
