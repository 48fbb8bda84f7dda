#include <catch2/catch.hpp>

#include "ltlmp/motion/collision.hpp"
#include "ltlmp/motion/errors.hpp"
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
    for (const auto& cand : ltlmp::motion::grasp_candidates(*w, l, can))
      for (double drop : {0.02, 0.025, 0.03}) {
        if (found || cand.grasp != 0) break;
        IkOptions o;
        o.restarts = 10;
        auto sols = solve_ik(w->robot, w->to_base(ltlmp::motion::candidate_pose(cand, 0.0, -drop)), o, w->home,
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
  const auto q = reach(*w, ltlmp::motion::grasp_candidates(*w, l3, snack).front().tool,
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

namespace {
// The planar arm beside a ball (and a block); `extra` goes under geometry.
// `file` names the scenario written: one per test case, as CTest runs the
// cases in parallel processes.
std::shared_ptr<const World> planar_with_ball(const std::string& file, const std::string& extra, bool block = true) {
  const auto urdf = ltlmp::motion::test::source("data/robots/planar3.urdf").string();
  return load_world(ltlmp::motion::test::write_temp(file, R"(name: padding-ball
locations:
  - {name: spot}
objects: []
geometry:
  robot: {urdf: )" + urdf + R"(, base_link: base, tool_link: tool, home: [-1.57, 0.0, 0.0]}
  obstacles:
    - {name: ball, sphere: 0.05, xyz: [0.45, 0.0, 0.30]}
)" + (block ? "    - {name: block, box: [0.10, 0.30, 0.10], xyz: [0.0, 0.0, -0.55]}\n" : "") + R"(  locations:
    spot: {xyz: [0.5, 0.0, 0.0]}
)" + extra));
}

// Padded and exact scenes of `w`, compared on random collision-free configurations.
template <class F>
void on_random_free(const World& w, F&& f) {
  CollisionScene exact(w, 0.0), padded(w);
  std::mt19937_64 rng(7);
  for (int i = 0; i < 4000; ++i) {
    const Configuration q = ltlmp::motion::test::random_configuration(w.robot, rng);
    if (exact.in_collision(q)) continue;
    const auto c = exact.clearance(q, 1.0);
    REQUIRE(c.has_value());
    INFO(c->pair.first << " to " << c->pair.second << " at " << c->distance);
    f(*c, padded.in_collision(q));
  }
}
}  // namespace

TEST_CASE("Padding keeps exactly the padding from a ball", "[motion][collision]") {
  const auto w = planar_with_ball("padding_ball_only.yaml", "  padding: 0.03\n", false);
  REQUIRE(w->padding == 0.03);
  std::size_t near = 0, far = 0;
  on_random_free(*w, [&](const CollisionScene::Clearance& c, bool blocked) {
    // A sphere grown by p is exactly "within p of the sphere".
    if (std::abs(c.distance - 0.03) < 1e-4) return;
    CHECK(blocked == (c.distance < 0.03));
    (c.distance < 0.03 ? near : far) += 1;
  });
  CHECK(near > 10);  // the sample meets both cases
  CHECK(far > 100);
}

TEST_CASE("Padding keeps at least the padding from a box", "[motion][collision]") {
  const auto w = planar_with_ball("padding_ball_block.yaml", "  padding: 0.03\n");
  std::size_t near_block = 0, free = 0;
  on_random_free(*w, [&](const CollisionScene::Clearance& c, bool blocked) {
    // Nearer than the padding to anything: invalid; farther than a grown
    // box's worst case (a corner: sqrt(3) p): valid.
    if (c.distance < 0.03 - 1e-4) CHECK(blocked);
    if (c.distance > std::sqrt(3.0) * 0.03 + 1e-4) CHECK(!blocked);
    near_block += c.pair.second == "obstacle:block" && c.distance < 0.03 ? 1 : 0;
    free += blocked ? 0 : 1;
  });
  CHECK(near_block > 10);
  CHECK(free > 100);
}

TEST_CASE("Clearance is the exact distance and skips supports with padding 0", "[motion][collision]") {
  const auto w = planar_with_ball("padding_default.yaml", "");
  CHECK(w->padding == 0.01);  // the default
  CollisionScene exact(*w, 0.0);
  // Arm straight along +x (j1 = 0): link boxes 0.04 thick up to x = 0.9 at
  // z = 0; the ball's bottom is at z = 0.25, 0.23 above the links' top face.
  const Configuration q{0.0, 0.0, 0.0};
  const auto c = exact.clearance(q, 1.0);
  REQUIRE(c.has_value());
  CHECK(c->pair.first == "robot:link2");
  CHECK(c->pair.second == "obstacle:ball");
  CHECK(c->distance == Approx(0.23).margin(1e-6));
  CHECK_FALSE(exact.clearance(q, 0.2).has_value());  // nothing within the horizon
  // A support (padding 0) 0.01 below the straight arm: not padded although
  // the world's padding is 0.05, and not reported.
  const auto floor = load_world(ltlmp::motion::test::write_temp("padding_floor.yaml", R"(name: padding-floor
locations:
  - {name: spot}
objects: []
geometry:
  robot: {urdf: )" + ltlmp::motion::test::source("data/robots/planar3.urdf").string() + R"(, base_link: base, tool_link: tool, home: [-1.57, 0.0, 0.0]}
  padding: 0.05
  obstacles:
    - {name: block, box: [0.10, 0.30, 0.10], xyz: [0.45, 0.0, -0.08], padding: 0}
  locations:
    spot: {xyz: [0.5, 0.0, 0.0]}
)"));
  CollisionScene fs(*floor);
  CHECK_FALSE(fs.in_collision(q));
  CHECK_FALSE(fs.clearance(q, 1.0).has_value());
  CHECK(fs.in_collision(Configuration{0.1, 0.0, 0.0}));  // tilted down into it
}

TEST_CASE("Bad paddings are load errors naming the key", "[motion][collision]") {
  const auto err = [](const std::string& extra) {
    try {
      (void)planar_with_ball("padding_bad.yaml", extra);
    } catch (const GeometryError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(err("  padding: -0.01\n"), Catch::Contains("geometry.padding: expected a distance >= 0"));
  CHECK_THAT(err("  padding: wide\n"), Catch::Contains("geometry.padding: expected a number"));
  // The home pose (arm straight up, 0.38 m from the ball) is free exactly but
  // not with a 0.4 m padding.
  CHECK_THAT(err("  padding: 0.4\n"),
             Catch::Contains("geometry.robot.home: the start configuration is closer than the padding (0.4 m)"));
}
