// Mesh files (STL binary and ASCII, Collada, OBJ; docs/robots.md) as a
// URDF's <mesh> or a scenario's mesh shape load them: read by assimp,
// triangles collected, scaled, and given a convex hull (qhull). assimp picks
// its reader by the file's extension, so the input gets the one its first
// bytes suggest; the cache is bypassed so that every input is read.
#include <ltlmp/motion/errors.hpp>
#include <ltlmp/motion/mesh.hpp>

#include "common.hpp"

using namespace ltlmp;

namespace {
std::string extension(std::string_view bytes) {
  const auto start = bytes.find_first_not_of(" \t\r\n");
  if (start != std::string_view::npos && bytes[start] == '<') return ".dae";   // XML: Collada
  if (bytes.substr(0, 5) == "solid") return ".stl";                            // ASCII STL
  if (bytes.substr(0, 2) == "v " || bytes.find("\nv ") != std::string_view::npos) return ".obj";
  return ".stl";                                                               // binary STL
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto bytes = fuzz::text(data, size);
  const auto file = fuzz::as_file(bytes, "mesh" + extension(bytes));
  try {
    const auto mesh = motion::read_mesh_file(file, Eigen::Vector3d(0.001, 0.001, 0.001));
    for (const auto& t : mesh->triangles)
      for (auto v : t)
        if (v >= mesh->vertices.size()) fuzz::wrong("a triangle names a vertex the mesh does not have");
    for (const auto& t : mesh->hull_triangles)
      for (auto v : t)
        if (v >= mesh->hull_vertices.size()) fuzz::wrong("a hull triangle names a vertex the hull does not have");
  } catch (const motion::GeometryError&) {
  }
  return 0;
}
