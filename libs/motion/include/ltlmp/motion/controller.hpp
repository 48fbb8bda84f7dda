#pragma once
// The GRASP and PLACE controllers' own motions (thesis Sec. 4.2.1: a
// controller takes the robot from a pre-image to its post-image): for image
// i at (location, object) the approach line from GRASP pre-image i to the
// grasp with the fingers open, and the lift line from the grasp to GRASP
// post-image i with the object held; PLACE runs them backwards (lower, open,
// retreat). World computes the lines with only that object in the scene;
// here they are checked in the world state of an actual step, where other
// objects may stand in the way.
#include <cstddef>
#include <optional>

#include "ltlmp/motion/collision.hpp"
#include "ltlmp/motion/world.hpp"

namespace ltlmp::motion {

// `state` is the world at the step: for GRASP the object rests at the
// location, for PLACE it is held (PLACE runs the same lines backwards, so one
// check serves both). `scene` should check exact shapes
// (CollisionScene(world, 0.0)): the lines touch the object's surroundings by
// design. The first contact on either line, or nothing when both are free.
// Throws std::out_of_range for an image that does not exist.
[[nodiscard]] std::optional<Contact> controller_contact(CollisionScene& scene, std::size_t location,
                                                        std::size_t object, std::size_t image,
                                                        const WorldState& state);

// A handoff's lines in the world of an actual step (`state`: the objects
// resting there, `others` the arms taking no part): the receiver's approach
// (its fingers open, the giver holding the object at giver[image]) in
// `receiver_scene` (the receiver's World), then the giver's retreat (fingers
// open, the receiver holding it at the end of the approach) in
// `giver_scene`. Exact shapes, as above. The first contact, or nothing.
[[nodiscard]] std::optional<Contact> handoff_contact(CollisionScene& receiver_scene, CollisionScene& giver_scene,
                                                     const HandoffImages& images, std::size_t object,
                                                     std::size_t giver, std::size_t receiver, std::size_t image,
                                                     const WorldState& state);

}  // namespace ltlmp::motion
