#pragma once
// Internal: IK pre-/post-images of GRASP and PLACE for every (location, object).
#include <memory>
#include <string>
#include <vector>

#include "ltlmp/motion/world.hpp"

namespace ltlmp::motion::detail {

// Fills w.images and w.unreachable (the pairs without a collision-free
// pre-image); throws GeometryError naming the first location that has none
// for every object (unless `every_location` is false: an arm of several
// need not reach every location, but some arm must).
void compute_images(World& w, const std::string& file, bool every_location = true);

// Fills owner.handoffs for every (handoff site, object, giver, receiver) of
// `arms` (their Worlds, peers linked): both arms' images by IK at once
// (HandoffImages). A combination without images is no error: the planner
// finds that handoff impossible.
void compute_handoffs(World& owner, const std::vector<std::shared_ptr<World>>& arms, const std::string& file);

}  // namespace ltlmp::motion::detail
