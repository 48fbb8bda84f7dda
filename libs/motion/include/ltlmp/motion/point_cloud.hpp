#pragma once
// Point-cloud obstacles (geometry.obstacles[].points, docs/point-clouds.md):
// a depth sensor's points read from PLY, PCD or XYZ text, down-sampled on a
// voxel grid of a stated resolution. The obstacle is the union of the
// occupied voxels (cubes of that side): every point read lies in one, so
// what keeps clear of the voxels keeps clear of the points. FCL checks them
// as an octree of those voxels (validate); collision: spheres asks a
// distance field over them for a lower bound of a sphere's distance.
#include <Eigen/Geometry>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace ltlmp::motion {

// A lower bound of the distance from a point to a cloud's voxels, on a grid
// around them (a Euclidean distance transform): O(1) per query.
class DistanceField {
 public:
  DistanceField() = default;
  // Over the voxels' centres `centres` (of side `voxel`), the grid reaching
  // `margin` beyond them, its spacing at least `voxel` (coarser when the
  // grid would pass `max_cells`).
  DistanceField(const std::vector<Eigen::Vector3d>& centres, double voxel, double margin, std::size_t max_cells);
  // At most the distance from p to the nearest voxel (negative never; 0
  // when p may be inside one). Beyond the grid: the margin.
  [[nodiscard]] float lower_bound(float x, float y, float z) const;
  [[nodiscard]] double spacing() const { return static_cast<double>(spacing_); }
  [[nodiscard]] std::size_t cells() const { return dist_.size(); }

 private:
  Eigen::Vector3f origin_ = Eigen::Vector3f::Zero();  // centre of cell (0, 0, 0)
  float spacing_ = 0, inv_spacing_ = 0, slack_ = 0, margin_ = 0;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<float> dist_;  // per cell, metres, less the slack
};

struct PointCloud {
  std::string source;          // the file, as read
  std::size_t points_read = 0;  // before down-sampling
  double resolution = 0.01;     // the voxel side (m)
  // The occupied voxels' centres, in the cloud's own frame (the obstacle's
  // pose places it); voxel (i, j, k) spans [i, i + 1) x resolution per axis.
  std::vector<Eigen::Vector3d> voxels;
  Eigen::AlignedBox3d bounds;   // of the voxels' cubes
  DistanceField field;          // in the cloud's own frame
};

// Reads FILE (.ply ascii or binary, .pcd ascii or binary, otherwise XYZ
// text: three numbers a line, '#' comments) and down-samples it to
// `resolution` (m, > 0). Throws GeometryError naming the file (and the line,
// point or header field) when it is unreadable, malformed, empty, or has a
// point that is not finite.
[[nodiscard]] std::shared_ptr<const PointCloud> load_point_cloud(const std::filesystem::path& file,
                                                                 double resolution);
// The same for points in memory (`source` names them in messages).
[[nodiscard]] std::shared_ptr<const PointCloud> make_point_cloud(const std::vector<Eigen::Vector3d>& points,
                                                                 double resolution, const std::string& source);

// Writes points as a binary little-endian PLY (x, y, z as float).
void write_ply(const std::filesystem::path& file, const std::vector<Eigen::Vector3d>& points);

}  // namespace ltlmp::motion
