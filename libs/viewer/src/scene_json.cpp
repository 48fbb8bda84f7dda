// The static parts of the 3D replay's scene (scene_json.hpp).
#include "scene_json.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <ltlmp/motion/ik.hpp>
#include <ltlmp/motion/mesh.hpp>
#include <ltlmp/motion/point_cloud.hpp>

#include "base64.hpp"

namespace ltlmp::viewer::detail {

nlohmann::json pose_json(const Eigen::Isometry3d& p) {
  const Eigen::Quaterniond q(p.rotation());
  auto r = [](double v) { return std::round(v * 1e6) / 1e6; };
  return {r(p.translation().x()), r(p.translation().y()), r(p.translation().z()),
          r(q.x()), r(q.y()), r(q.z()), r(q.w())};
}

std::size_t MeshTable::add(const motion::Mesh& m) {
  const auto [it, fresh] = index.try_emplace(&m, entries.size());
  if (!fresh) return it->second;
  const bool hull = m.triangles.size() > max_triangles && !m.hull_triangles.empty();
  const auto& vertices = hull ? m.hull_vertices : m.vertices;
  const auto& triangles = hull ? m.hull_triangles : m.triangles;
  std::vector<std::uint8_t> vb, ib;
  vb.reserve(vertices.size() * 12);
  for (const auto& v : vertices)
    for (int k = 0; k < 3; ++k) append_le(vb, static_cast<float>(v[k]));
  const bool wide = vertices.size() > 65536;
  ib.reserve(triangles.size() * 3 * (wide ? 4 : 2));
  for (const auto& t : triangles)
    for (const std::uint32_t i : t) {
      if (wide) append_le(ib, i);
      else append_le(ib, static_cast<std::uint16_t>(i));
    }
  entries.push_back({{"name", std::filesystem::path(m.source).filename().string()},
                     {"hull", hull},
                     {"vertex_count", vertices.size()},
                     {"triangle_count", triangles.size()},
                     {"index", wide ? "uint32" : "uint16"},
                     {"vertices", base64(vb)},
                     {"indices", base64(ib)}});
  return it->second;
}

nlohmann::json shape_json(const motion::Shape& sh, MeshTable& meshes) {
  nlohmann::json j{{"kind", motion::to_string(sh.kind)},
                   {"size", {sh.size.x(), sh.size.y(), sh.size.z()}},
                   {"pose", pose_json(sh.pose)}};
  if (sh.kind == motion::Shape::Kind::mesh && sh.mesh) j["mesh"] = meshes.add(*sh.mesh);
  if (sh.kind == motion::Shape::Kind::points && sh.cloud) {
    // Its voxels' centres, at most 60,000 (every k-th beyond): float32 x, y, z.
    const auto& v = sh.cloud->voxels;
    const std::size_t step = std::max<std::size_t>(1, (v.size() + 59'999) / 60'000);
    std::vector<unsigned char> b;
    for (std::size_t i = 0; i < v.size(); i += step)
      for (int c = 0; c < 3; ++c) append_le(b, static_cast<float>(v[i][c]));
    j["points"] = base64(b);
    j["resolution"] = sh.cloud->resolution;
  }
  return j;
}

void add_world_parts(nlohmann::json& sc, const motion::World& w, MeshTable& meshes) {
  auto& obstacles = sc["obstacles"] = nlohmann::json::array();
  for (const auto& ob : w.obstacles) {
    auto j = shape_json(ob.shape, meshes);
    j["name"] = ob.name;
    obstacles.push_back(std::move(j));
  }
  auto& locs = sc["locations"] = nlohmann::json::array();
  for (const auto& l : w.locations) locs.push_back({{"name", l.name}, {"pose", pose_json(l.pose)}});
  auto& objs = sc["objects"] = nlohmann::json::array();
  for (std::size_t o = 0; o < w.objects.size(); ++o) {
    nlohmann::json jo{{"name", w.objects[o].name}, {"held", pose_json(w.held_offset(o))}};
    // Its pose in the tool frame for each way of holding it (samples.grasp picks one).
    auto& grasps = jo["grasps"] = nlohmann::json::array();
    for (std::size_t g = 0; g < w.objects[o].grasps.size(); ++g) grasps.push_back(pose_json(w.held_offset(o, g)));
    // The shape in the object's frame (a mesh object's is recentred on its
    // bounds' centre by shape.pose).
    auto js = shape_json(w.objects[o].shape, meshes);
    for (const char* key : {"kind", "size", "pose", "mesh"})
      if (js.contains(key)) jo[key] = js[key];
    auto& rest = jo["rest"] = nlohmann::json::array();
    for (std::size_t l = 0; l < w.locations.size(); ++l) rest.push_back(pose_json(w.resting_pose(l, o)));
    objs.push_back(std::move(jo));
  }
}

// The configuration with the tool at the contact pose of a GRASP (forward
// along the approach axis) or a PLACE (down by lift), from `pre`.
motion::Configuration contact(const motion::World& w, bool grasp, const motion::Configuration& pre,
                              const motion::Configuration& post) {
  const Eigen::Isometry3d tool = w.base_pose * w.robot.tool_pose(pre);
  Eigen::Isometry3d target;
  if (grasp)
    target = tool * Eigen::Translation3d(Eigen::Vector3d::Unit(w.grasp.approach_axis) * w.grasp.pregrasp_distance);
  else
    target = Eigen::Translation3d(0, 0, -w.grasp.lift) * tool;
  motion::IkOptions o;
  o.restarts = 0;
  if (auto c = motion::ik_descend(w.robot, w.to_base(target), pre, o)) return *c;
  motion::Configuration mid(pre.size());
  w.robot.interpolate(pre, post, 0.5, mid);  // the short way round for a continuous joint
  return mid;
}

}  // namespace ltlmp::viewer::detail
