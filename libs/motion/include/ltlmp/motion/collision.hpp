#pragma once
// Collision checking on FCL: robot links against static obstacles and resting
// objects (a dynamic AABB tree broad phase), self-collision with the skip
// list, and the held object attached to the tool, checked against everything
// but the gripper. One CollisionScene is not thread-safe (it caches link
// transforms); make one per thread. The World must outlive it.
//
// Safety padding: obstacles and resting objects are inflated by `padding`
// (boxes grow by it on every side, cylinders in radius and at both ends,
// spheres and capsules in radius), so a configuration is valid only when the
// robot and the held object keep at least that distance from them (more near
// box edges and corners). Self-collision and the held object against the
// arm are checked without padding. clearance() measures the exact distance.
//
// Meshes: checked as their convex hulls (MeshCheck::convex; a padded hull is
// the hull of its vertices moved by +-padding along each axis, a superset of
// everything within the padding) or as triangle BVHs (MeshCheck::exact; a
// padded mesh obstacle or object is then also checked by an exact distance
// query against the padding). FCL geometry is built once per mesh and shared.
//
// MeshCheck::spheres: the robot's and the held object's conservative sphere
// sets are checked first, against the obstacles and resting objects as they
// are (boxes, cylinders, ...; a mesh as its hull), every padded one grown by
// its padding exactly (docs/spheres.md). What they call free is free (for
// FCL with hulls or exact meshes, at least the padding from every padded
// obstacle and object); what they call blocked, FCL with the hulls decides,
// so spheres mode refuses no configuration that convex mode allows and
// costs an FCL check only near contact. self_contacts and clearance are FCL's.
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "ltlmp/motion/world.hpp"

namespace ltlmp::motion {

// How the controller's straight lines (approach, lift, handoff) are checked
// when the planner checks with `planning`: the same, but FCL's hulls for
// spheres, whose overshoot would block an object lifted off its surface or
// fingers closing around it (the lines run in contact by design).
[[nodiscard]] inline MeshCheck line_check(MeshCheck planning) {
  return planning == MeshCheck::spheres ? MeshCheck::convex : planning;
}

struct Contact {
  std::string first;   // "robot:<link>", "held:<object>"
  std::string second;  // "robot:<link>", "obstacle:<name>", "object:<name>"
};

class CollisionScene {
 public:
  // With the world's padding (World::padding, what the planner uses) ...
  explicit CollisionScene(const World& world);
  // ... or another one (0: no padding) ...
  CollisionScene(const World& world, double padding);
  // ... and meshes checked as their hulls or exactly (World::collision is
  // what the planner uses; validate checks MeshCheck::exact, no padding).
  CollisionScene(const World& world, double padding, MeshCheck meshes);
  // ... with the gripper's links (World::gripper_body, the fingers) checked
  // as their exact meshes whatever `meshes` says (a concave gripper's hull
  // fills its own jaws): the controller's lines at load time.
  CollisionScene(const World& world, double padding, MeshCheck meshes, bool exact_gripper);
  ~CollisionScene();
  CollisionScene(CollisionScene&&) noexcept;
  CollisionScene& operator=(CollisionScene&&) noexcept;
  CollisionScene(const CollisionScene&) = delete;
  CollisionScene& operator=(const CollisionScene&) = delete;

  // Places the resting objects and attaches the held one. Throws
  // std::invalid_argument on a malformed state.
  void set_state(const WorldState& state);
  // Several arms: moves arm `arm` of the state's `others` to q (what it
  // holds stays), updating the broad phase in place: a check of two arms
  // moving at once costs a forward kinematics, not a rebuild. Throws
  // std::invalid_argument for an arm not in the state or a wrong joint count.
  void move_other(std::size_t arm, std::span<const double> q);
  [[nodiscard]] const WorldState& state() const;
  [[nodiscard]] const World& world() const;
  // The gap between the fingers (World::fingers; no effect without them):
  // set_state makes it the held object's width, or the rest opening when
  // nothing is held; set_opening overrides that until the next set_state
  // (the approach and retreat lines are checked with the fingers open).
  void set_opening(double gap);
  [[nodiscard]] double opening() const;

  // True when q collides (limits are not looked at); throws
  // std::invalid_argument when q.size() is not the robot's dof.
  [[nodiscard]] bool in_collision(std::span<const double> q);
  // The first contact found, for diagnostics and tests.
  [[nodiscard]] std::optional<Contact> first_contact(std::span<const double> q);
  // Joint limits and no collision.
  [[nodiscard]] bool valid(std::span<const double> q);

  // Every pair of the robot's links in contact at q (moving links with each
  // other and with the static parts, the pairs that are checked): what
  // MoveIt's Setup Assistant counts to find the pairs to disable.
  [[nodiscard]] std::vector<Contact> self_contacts(std::span<const double> q);

  // Spheres mode only (nullopt otherwise): whether the sphere sets alone
  // call q free (no FCL; a free answer is a proof, a blocked one may be the
  // spheres' overshoot), the first pair they find in contact, and how many
  // spheres cover the robot's links and their largest overshoot (m).
  [[nodiscard]] std::optional<bool> sphere_free(std::span<const double> q);
  [[nodiscard]] std::optional<Contact> sphere_contact(std::span<const double> q);
  [[nodiscard]] std::size_t sphere_count() const;
  [[nodiscard]] double sphere_overshoot() const;

  [[nodiscard]] std::size_t checks() const;  // in_collision calls so far
  [[nodiscard]] double padding() const;
  [[nodiscard]] MeshCheck meshes() const;

  // The exact distance (no padding) from the robot's moving links and the
  // held object to the nearest static obstacle or resting object, and which
  // pair it is; nullopt when nothing is nearer than `horizon`. 0 when they
  // touch or overlap. Robot self-distances and point clouds are not looked at.
  struct Clearance {
    double distance = 0.0;
    Contact pair;
  };
  [[nodiscard]] std::optional<Clearance> clearance(std::span<const double> q, double horizon);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ltlmp::motion
