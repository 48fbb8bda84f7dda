#pragma once
// Internal: locations on the table (layout.cpp).
#include <Eigen/Geometry>
#include <optional>
#include <set>
#include <vector>

#include "draft.hpp"

namespace ltlmp::sceneinit::detail {

// A point of the table's top and how many of the probe grasps reached it.
struct Probe {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  int top = 0, side = 0;
};

// Points of the table top (a grid at half the spacing, a margin from its
// edges) that some grasp of an object like `probe` may reach, most first.
[[nodiscard]] std::vector<Probe> probe_table(const motion::World& w, const Table& t, const Thing& probe,
                                             double spacing);
// At most n of them, each `spacing` from the others, in order.
[[nodiscard]] std::vector<Probe> spread(const std::vector<Probe>& probes, double spacing, std::size_t n);

// For each arm, location and object (index location * objects + object):
// the grasps that have pre-images there (motion::reach).
[[nodiscard]] std::vector<std::vector<std::vector<std::size_t>>> grasps_by_location(const motion::World& world,
                                                                                      std::size_t arms);

// Up to n of the locations (grasps: one arm's, by location * objects +
// object; where: their points), most grasps first, `spacing` apart and from
// `taken`, such that each object keeps a grasp that has pre-images at every
// one chosen (common[o]: those grasps, narrowed as locations are added;
// nullopt: not yet constrained).
[[nodiscard]] std::vector<std::size_t> choose_locations(const std::vector<std::vector<std::size_t>>& grasps,
                                                        std::size_t objects, const std::vector<Eigen::Vector3d>& where,
                                                        double spacing, std::size_t n,
                                                        const std::vector<std::size_t>& taken,
                                                        std::vector<std::optional<std::set<std::size_t>>>& common);

}  // namespace ltlmp::sceneinit::detail
