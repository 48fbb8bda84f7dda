#pragma once
// Internal: IK pre-/post-images of GRASP and PLACE for every (location, object).
#include <memory>
#include <string>
#include <vector>

#include "ltlmp/motion/collision.hpp"
#include "ltlmp/motion/reach.hpp"
#include "ltlmp/motion/world.hpp"

namespace ltlmp::motion::detail {

// The scenes images are checked in: the world's padding and mesh check for
// the pre- and post-images, exact shapes without padding for the
// controller's lines (which touch the object by design).
struct ImageScenes {
  explicit ImageScenes(const World& w);
  CollisionScene padded, contact;
};

// The images of (l, o) into im: up to max_solutions per grasp, candidate by
// candidate. With `records`, one ReachRecord per grasp of the object is
// appended (the cause that killed the grasp's furthest candidate).
// Returns the number of candidates tried.
std::size_t images_at(const World& w, ImageScenes& s, std::size_t l, std::size_t o, GraspImages& im,
                      std::vector<ReachRecord>* records);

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
