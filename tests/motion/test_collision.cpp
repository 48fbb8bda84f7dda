#include <catch2/catch.hpp>

#include "ltlmp/motion/collision.hpp"
#include "ltlmp/motion/ik.hpp"
#include "support.hpp"

using namespace ltlmp::motion;

namespace {
// A configuration whose tool reaches `tool_world` and that `accept` likes.
Configuration reach(const World& w, const Eigen::Isometry3d& tool_world,
                    const std::function<bool(std::span<const double>)>& accept) {
  IkOptions o;
  o.restarts = 60;
  auto sols = solve_ik(w.robot, w.to_base(tool_world), o, w.home, accept);
  REQUIRE(!sols.empty());
  return sols.front();
}
}  // namespace

TEST_CASE("Held object against the table is found and lifted it is free", "[motion][collision]") {
  const auto w = ltlmp::motion::test::baxter();
  const std::size_t can = *w->object_index("can"), l3 = *w->location_index("L3");
  CollisionScene scene(*w);
  WorldState s = w->initial;
  s.placement[can] = WorldState::nowhere;
  s.held = can;
  scene.set_state(s);
  // The place pre-image (lifted) is free.
  for (const auto& q : w->pre_images(Action::place, l3, can)) CHECK(!scene.in_collision(q));
  // Lowered into the table top where the gripper itself stays clear: only
  // the held can touches the table.
  WorldState empty_hand = s;
  empty_hand.held.reset();
  CollisionScene without(*w);
  without.set_state(empty_hand);
  bool found = false;
  for (std::size_t l = 0; l < w->locations.size() && !found; ++l)
    for (std::size_t k = 0; k < w->grasp.yaw_offsets.size() && !found; ++k)
      for (double drop : {0.02, 0.025, 0.03}) {
        IkOptions o;
        o.restarts = 10;
        auto sols = solve_ik(w->robot, w->to_base(w->grasp_tool_pose(l, can, k, 0.0, -drop)), o, w->home,
                             [&](std::span<const double> c) { return !without.in_collision(c); });
        if (sols.empty()) continue;
        const auto c = scene.first_contact(sols.front());
        REQUIRE(c.has_value());
        CHECK(c->first == "held:can");
        CHECK(c->second == "obstacle:table");
        found = true;
        break;
      }
  CHECK(found);
}

TEST_CASE("The arm against an occupied location is found and empty it is free", "[motion][collision]") {
  const auto w = ltlmp::motion::test::baxter();
  const std::size_t snack = *w->object_index("snack"), l3 = *w->location_index("L3");
  WorldState empty;
  empty.placement.assign(w->objects.size(), WorldState::nowhere);
  WorldState occupied = empty;
  occupied.placement[snack] = static_cast<int>(l3);
  CollisionScene free_scene(*w), busy(*w);
  free_scene.set_state(empty);
  busy.set_state(occupied);
  // The gripper closed around where the snack box stands.
  const auto q = reach(*w, w->grasp_tool_pose(l3, snack, 0, 0.0, 0.0),
                       [&](std::span<const double> c) { return !free_scene.in_collision(c); });
  CHECK(!free_scene.in_collision(q));
  const auto c = busy.first_contact(q);
  REQUIRE(c.has_value());
  CHECK(c->second == "object:snack");
  CHECK(c->first.rfind("robot:", 0) == 0);
}

TEST_CASE("Self-collision respects adjacency and the skip list", "[motion][collision]") {
  const auto w = ltlmp::motion::test::planar();
  CollisionScene scene(*w);
  // Folded: link3 crosses link1 (not adjacent) — found.
  const Configuration folded{1.57, 2.6, 2.6};
  const auto c = scene.first_contact(folded);
  REQUIRE(c.has_value());
  CHECK(((c->first == "robot:link1" && c->second == "robot:link3") ||
         (c->first == "robot:link3" && c->second == "robot:link1")));
  // Stretched out: adjacent links touch at their joints but are never checked.
  CHECK(!scene.in_collision(Configuration{-1.57, 0.0, 0.0}));
  // Baxter's neutral pose is free although its cylinders overlap at the joints.
  const auto b = ltlmp::motion::test::baxter();
  CollisionScene bs(*b);
  CHECK(!bs.first_contact(b->home).has_value());
}

TEST_CASE("Arm against static obstacles and malformed world states", "[motion][collision]") {
  const auto w = ltlmp::motion::test::planar();
  CollisionScene scene(*w);
  // Swinging the first link into a post.
  const auto c = scene.first_contact(Configuration{-0.5236, 0.0, 0.0});
  REQUIRE(c.has_value());
  CHECK(c->second == "obstacle:post_up");
  CHECK(!scene.in_collision(Configuration{0.0, 0.0, 0.0}));
  CHECK(!scene.valid(Configuration{4.0, 0.0, 0.0}));  // outside the limits
  const auto b = ltlmp::motion::test::baxter();
  CollisionScene bs(*b);
  WorldState bad = b->initial;
  bad.placement[1] = bad.placement[0];  // two objects at one location
  CHECK_THROWS_AS(bs.set_state(bad), std::invalid_argument);
  bad = b->initial;
  bad.placement.pop_back();
  CHECK_THROWS_AS(bs.set_state(bad), std::invalid_argument);
  bad = b->initial;
  bad.held = 0;  // held but also resting
  CHECK_THROWS_AS(bs.set_state(bad), std::invalid_argument);
}

TEST_CASE("Cylinders as capsules reach further but the scene stays usable", "[motion][collision]") {
  const auto b = ltlmp::motion::test::baxter();
  World w = *b;
  w.capsules = true;
  CollisionScene capsules(w), cylinders(*b);
  CHECK(!capsules.in_collision(w.home));
  // Conservative: whatever collides with cylinders collides with capsules.
  std::mt19937_64 rng(5);
  int more = 0;
  for (int i = 0; i < 300; ++i) {
    const auto q = ltlmp::motion::test::random_configuration(w.robot, rng);
    const bool cy = cylinders.in_collision(q), ca = capsules.in_collision(q);
    if (cy) CHECK(ca);
    if (ca && !cy) ++more;
  }
  CHECK(more > 0);
}
