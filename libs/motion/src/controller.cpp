#include "ltlmp/motion/controller.hpp"

namespace ltlmp::motion {

std::optional<Contact> controller_contact(CollisionScene& scene, std::size_t location,
                                          std::size_t object, std::size_t image, const WorldState& state) {
  const World& w = scene.world();
  const GraspImages& im = w.images.at(location).at(object);
  const auto& approach = im.approach.at(image);
  const auto& lift = im.lift.at(image);
  const std::size_t grasp = w.image_grasp(location, object, image);
  // The two states the lines run in, whichever the step starts from.
  WorldState resting = state, holding = state;
  resting.held.reset();
  resting.held_grasp = 0;
  resting.placement.at(object) = static_cast<int>(location);
  holding.placement.at(object) = WorldState::nowhere;
  holding.held = object;
  holding.held_grasp = grasp;
  scene.set_state(resting);
  scene.set_opening(w.approach_opening(object, grasp));
  for (const auto& q : approach)
    if (auto c = scene.first_contact(q)) return c;
  scene.set_state(holding);
  for (const auto& q : lift)
    if (auto c = scene.first_contact(q)) return c;
  return std::nullopt;
}

std::optional<Contact> handoff_contact(CollisionScene& receiver_scene, CollisionScene& giver_scene,
                                       const HandoffImages& images, std::size_t object, std::size_t giver,
                                       std::size_t receiver, std::size_t image, const WorldState& state) {
  const auto& approach = images.approach.at(image);
  const auto& retreat = images.retreat.at(image);
  WorldState base = state;
  base.held.reset();
  base.held_grasp = 0;
  base.placement.at(object) = WorldState::nowhere;
  std::erase_if(base.others, [&](const ArmPose& a) { return a.arm == giver || a.arm == receiver; });
  // Handoffs hold the object from the side (compute_handoffs).
  const std::size_t grasp = receiver_scene.world().side_grasp(object).value_or(0);
  WorldState r = base;
  r.others.push_back({giver, images.giver.at(image), object, grasp});
  receiver_scene.set_state(r);
  receiver_scene.set_opening(receiver_scene.world().approach_opening(object, grasp));
  for (const auto& q : approach)
    if (auto c = receiver_scene.first_contact(q)) return c;
  WorldState g = base;
  g.others.push_back({receiver, approach.back(), object, grasp});
  giver_scene.set_state(g);
  giver_scene.set_opening(giver_scene.world().approach_opening(object, grasp));
  for (const auto& q : retreat)
    if (auto c = giver_scene.first_contact(q)) return c;
  return std::nullopt;
}

}  // namespace ltlmp::motion
