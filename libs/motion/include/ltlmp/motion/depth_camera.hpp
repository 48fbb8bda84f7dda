#pragma once
// A simulated depth camera (docs/point-clouds.md): the points where its
// pixels' rays first meet a scene's obstacles, what a depth sensor returns,
// for point-cloud scenes made from mesh scenes without a download
// (`ltlmp scene scan`).
#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <vector>

#include "ltlmp/motion/world.hpp"

namespace ltlmp::motion {

struct DepthCamera {
  Eigen::Vector3d position = Eigen::Vector3d(1.0, 0.0, 1.0);  // world frame
  Eigen::Vector3d look_at = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  int width = 320, height = 240;  // pixels
  double fov_deg = 60.0;          // horizontal field of view
  double max_range = 5.0;         // m: rays that meet nothing nearer return nothing
  double noise = 0.0;             // m: Gaussian noise along each ray (a sensor's)
  std::uint64_t seed = 1;
};

// The first hit of every pixel's ray with `obstacles` (any shape but a
// point cloud), in the world frame. Throws std::invalid_argument for a
// camera that looks nowhere (look_at at its position, up along the view) or
// has no pixels.
[[nodiscard]] std::vector<Eigen::Vector3d> depth_scan(std::span<const Obstacle> obstacles, const DepthCamera& camera);

// The ray's first hit with the shape (its pose applied) at a distance in
// (0, max], or a negative value.
[[nodiscard]] double ray_hit(const Shape& shape, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                             double max);

}  // namespace ltlmp::motion
