#pragma once
// Triangle meshes for collision geometry (robot links, obstacles, objects):
// read with assimp (STL binary/ASCII, Collada, OBJ), scaled, and given one
// convex hull each. Planning checks the hull by default (a hull contains its
// mesh, so hull-free implies mesh-free); the exact triangles are used when
// collision is `exact` and always by `ltlmp validate`. Each file is read once
// per (canonical path, scale) and shared.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace ltlmp::motion {

struct Mesh {
  std::string source;  // the file it was read from (as resolved)
  // Every vertex and triangle of every sub-mesh of the file, node transforms
  // applied, in metres, scaled: the frame is the one the URDF <mesh> (or the
  // scenario) places.
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  // Convex hull of `vertices`: its own vertices and outward-facing triangles
  // (counter-clockwise seen from outside).
  std::vector<Eigen::Vector3d> hull_vertices;
  std::vector<std::array<std::uint32_t, 3>> hull_triangles;
  Eigen::AlignedBox3d bounds;  // of `vertices`
  // Every triangle lies on the hull's surface: the mesh is its hull, so
  // an exact check may test the hull (faster, the same answer).
  bool convex = false;
};

// Reads a mesh file, scale applied per axis on top of the file's own units
// (a Collada <unit meter=...> is honoured; the root node's up-axis rotation
// that assimp adds is not, as in ROS/MoveIt). Cached: the same canonical
// path and scale return the same object. A negative factor mirrors the mesh
// (a URDF's scale="1 -1 1"); zero or not finite is an error. Throws
// GeometryError naming the file when it is missing, unreadable, not a mesh,
// or has no triangles.
[[nodiscard]] std::shared_ptr<const Mesh> load_mesh(const std::filesystem::path& file,
                                                    const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

// The same checks and reading, without the cache: each call reads the file
// (for a file that changes under one name, as the fuzz target's does).
[[nodiscard]] std::shared_ptr<const Mesh> read_mesh_file(const std::filesystem::path& file,
                                                         const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

// Convex hull of a point set (qhull): vertices and outward triangles. Throws
// GeometryError (naming `what`) for fewer than 4 points or a flat set; a flat
// set (all points within 1e-9 m of a plane) is thickened by 1e-6 m instead
// when `thicken_flat` is set, so that a planar mesh still has a solid hull.
void convex_hull(std::span<const Eigen::Vector3d> points, std::vector<Eigen::Vector3d>& hull_vertices,
                 std::vector<std::array<std::uint32_t, 3>>& hull_triangles, const std::string& what,
                 bool thicken_flat = true);

// Number of meshes read so far (cache misses), for tests of the sharing.
[[nodiscard]] std::size_t meshes_read();

}  // namespace ltlmp::motion
