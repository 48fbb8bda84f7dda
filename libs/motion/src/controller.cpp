#include "ltlmp/motion/controller.hpp"

namespace ltlmp::motion {

std::optional<Contact> controller_contact(CollisionScene& scene, std::size_t location,
                                          std::size_t object, std::size_t image, const WorldState& state) {
  const World& w = scene.world();
  const GraspImages& im = w.images.at(location).at(object);
  const auto& approach = im.approach.at(image);
  const auto& lift = im.lift.at(image);
  // The two states the lines run in, whichever the step starts from.
  WorldState resting = state, holding = state;
  resting.held.reset();
  resting.placement.at(object) = static_cast<int>(location);
  holding.placement.at(object) = WorldState::nowhere;
  holding.held = object;
  scene.set_state(resting);
  scene.set_opening(w.approach_opening(object));
  for (const auto& q : approach)
    if (auto c = scene.first_contact(q)) return c;
  scene.set_state(holding);
  for (const auto& q : lift)
    if (auto c = scene.first_contact(q)) return c;
  return std::nullopt;
}

}  // namespace ltlmp::motion
