#pragma once
// Internal: IK pre-/post-images of GRASP and PLACE for every (location, object).
#include <string>

#include "ltlmp/motion/world.hpp"

namespace ltlmp::motion::detail {

// Fills w.images; throws GeometryError naming the first location that has no
// collision-free pre-image for some object.
void compute_images(World& w, const std::string& file);

}  // namespace ltlmp::motion::detail
