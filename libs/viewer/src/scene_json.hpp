#pragma once
// The 3D replay's static scene as JSON, shared by the one-arm and the
// several-arm timelines (internal to ltlmp::viewer).
#include <cstddef>
#include <map>

#include <nlohmann/json.hpp>

#include <ltlmp/motion/world.hpp>

namespace ltlmp::viewer::detail {

nlohmann::json pose_json(const Eigen::Isometry3d& p);

// scene.meshes: each Mesh once per page, however many shapes use it. Its
// exact triangles when it has at most `max_triangles`, else its convex hull;
// vertices as little-endian float32 xyz, triangles as uint16 indices (uint32
// past 65536 vertices), both base64.
struct MeshTable {
  std::size_t max_triangles;
  nlohmann::json entries = nlohmann::json::array();
  std::map<const motion::Mesh*, std::size_t> index;

  std::size_t add(const motion::Mesh& m);
};

nlohmann::json shape_json(const motion::Shape& sh, MeshTable& meshes);

// Obstacles, locations and objects (with their held pose in the first arm's
// tool frame and their resting poses) into sc.
void add_world_parts(nlohmann::json& sc, const motion::World& w, MeshTable& meshes);

// The configuration with the tool at the contact pose of a GRASP (forward
// along the approach axis) or a PLACE (down by lift), from `pre`.
motion::Configuration contact(const motion::World& w, bool grasp, const motion::Configuration& pre,
                              const motion::Configuration& post);

}  // namespace ltlmp::viewer::detail
