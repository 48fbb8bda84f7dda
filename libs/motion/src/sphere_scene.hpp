#pragma once
// Collision checking with conservative sphere sets (collision: spheres,
// docs/spheres.md): the robot's links and the held object as the spheres of
// sphere_set(), the obstacles and resting objects as themselves (boxes,
// cylinders, spheres, capsules; a mesh as its hull's face planes), so that a
// configuration free here is free for FCL with the exact meshes, at least
// the padding away from every padded obstacle and object. CollisionScene
// holds one when its mode is MeshCheck::spheres and answers in_collision
// and first_contact with it; FCL stays the judge in validate.
//
// Each link's spheres sit in one chain frame with a bounding sphere: a check
// transforms the bounding spheres, and a link's own spheres only where its
// bounding sphere reaches something. One SphereScene is not thread-safe
// (scratch space); CollisionScene makes one per scene.
#include <Eigen/Geometry>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "ltlmp/motion/world.hpp"

namespace ltlmp::motion::detail {

// What a sphere group or primitive stands for.
enum class Role { robot, obstacle, object, held, other_arm, other_held };
struct Who {
  Role role = Role::robot;
  std::size_t index = 0;  // robot body (this arm's or, for other_arm, the other's), obstacle or object
  std::size_t arm = 0;    // other_arm, other_held: World::peers index
};

// Asked of each pair the spheres find in contact: true when it is a
// contact (CollisionScene asks FCL's hulls of that pair alone), false to
// look on. Called with the robot's or the held object's side first.
using Confirm = bool (*)(void* context, const Who& mine, const Who& other);

class SphereScene {
 public:
  // exact_gripper: the gripper's links (World::gripper_body) covered as their
  // triangles, not their hulls (the controller's lines at load time).
  SphereScene(const World& world, double padding, bool exact_gripper);
  ~SphereScene();
  SphereScene(SphereScene&&) noexcept;
  SphereScene& operator=(SphereScene&&) noexcept;

  // The resting objects and the other arms where they stand (a state
  // CollisionScene has checked already).
  void set_state(const WorldState& state);
  // Another arm of the state moved to q (its entry in `state.others` updated).
  void move_other(const ArmPose& arm);

  // The first pair found in contact at q with the fingers `opening` apart
  // (and confirmed, with a `confirm`), or nullopt.
  [[nodiscard]] std::optional<std::pair<Who, Who>> check(std::span<const double> q, double opening,
                                                         Confirm confirm = nullptr, void* context = nullptr);
  // Contact's names: "robot:<link>", "obstacle:<name>", ...
  [[nodiscard]] std::string name(const Who& who) const;

  // How many spheres cover the robot's checked links (and their largest
  // overshoot, m): for messages and benchmarks.
  [[nodiscard]] std::size_t robot_spheres() const;
  [[nodiscard]] double overshoot() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ltlmp::motion::detail
