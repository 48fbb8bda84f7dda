// Point-cloud files (PLY ascii and binary, PCD ascii and binary, XYZ text;
// docs/point-clouds.md) as a `points:` obstacle loads them: read, checked
// for finite points, down-sampled to voxels, and given a distance field.
// The reader is picked by the file's extension, so the input gets the one
// its first bytes suggest.
#include <ltlmp/motion/errors.hpp>
#include <ltlmp/motion/point_cloud.hpp>

#include "common.hpp"

using namespace ltlmp;

namespace {
std::string extension(std::string_view bytes) {
  if (bytes.substr(0, 3) == "ply") return ".ply";
  if (bytes.find("FIELDS") != std::string_view::npos || bytes.find("VERSION") != std::string_view::npos) return ".pcd";
  return ".xyz";
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto bytes = fuzz::text(data, size);
  const auto file = fuzz::as_file(bytes, "cloud" + extension(bytes));
  try {
    const auto cloud = motion::load_point_cloud(file, 0.01);
    if (cloud->voxels.empty()) fuzz::wrong("a cloud loaded without voxels");
    for (const auto& v : cloud->voxels) {
      if (!v.allFinite()) fuzz::wrong("a voxel centre is not finite");
      // Each voxel's centre is at least its half-side from everything
      // outside it: the field may never call it farther.
      const float lb = cloud->field.lower_bound(static_cast<float>(v.x()), static_cast<float>(v.y()),
                                                static_cast<float>(v.z()));
      if (lb > 0.006F) fuzz::wrong("the distance field puts a voxel's centre away from the voxels");
    }
  } catch (const motion::GeometryError&) {
  }
  return 0;
}
