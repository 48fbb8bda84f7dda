#pragma once
// Internal: IK pre-/post-images of GRASP and PLACE for every (location, object).
#include <string>

#include "ltlmp/motion/world.hpp"

namespace ltlmp::motion::detail {

// Fills w.images and w.unreachable (the pairs without a collision-free
// pre-image); throws GeometryError naming the first location that has none
// for every object.
void compute_images(World& w, const std::string& file);

}  // namespace ltlmp::motion::detail
