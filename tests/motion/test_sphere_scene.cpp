// collision: spheres (CollisionScene with MeshCheck::spheres, docs/spheres.md):
// on real robots (the Panda and the UR5 with their meshes, Baxter), with and
// without a held object, random configurations the sphere sets call free are
// free for FCL with the exact meshes and keep the padding from every padded
// obstacle and object (clearance); the mode's answer never calls blocked what
// FCL's hulls call free; the contact it names is one FCL finds too.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <ltlmp/motion/collision.hpp>
#include <ltlmp/motion/errors.hpp>
#include <ltlmp/motion/world.hpp>

using namespace ltlmp::motion;

namespace {

std::shared_ptr<const World> sphere_scene_world(const std::string& file) {
  LoadOptions o;
  o.compute_images = false;
  return load_world(std::filesystem::path(LTLMP_SOURCE_DIR) / "data/scenarios" / file, o);
}

Configuration sphere_scene_random(const RobotModel& r, std::mt19937_64& rng) {
  Configuration q;
  for (const auto& j : r.joints()) q.push_back(std::uniform_real_distribution<double>(j.lower, j.upper)(rng));
  return q;
}

struct SphereTally {
  std::size_t free = 0, blocked = 0, false_blocked = 0, corner = 0;
};

// n random configurations in `state`: every sphere-free one exact-free and
// clear by the padding; the mode's collisions all FCL hull collisions.
SphereTally sphere_scene_sweep(const World& w, const WorldState& state, std::size_t n) {
  CollisionScene spheres(w, w.padding, MeshCheck::spheres), exact(w, 0.0, MeshCheck::exact),
      hulls(w, w.padding, MeshCheck::convex);
  spheres.set_state(state);
  exact.set_state(state);
  hulls.set_state(state);
  REQUIRE(spheres.sphere_count() > 0);
  std::mt19937_64 rng(11);
  SphereTally t;
  for (std::size_t i = 0; i < n; ++i) {
    const Configuration q = sphere_scene_random(w.robot, rng);
    const bool free = *spheres.sphere_free(q);
    const bool hull_hit = hulls.in_collision(q);
    if (free) {
      ++t.free;
      INFO("configuration " << i << " is free for the spheres");
      const auto c = exact.first_contact(q);
      INFO("exact contact: " << (c ? c->first + " vs " + c->second : std::string("none")));
      REQUIRE_FALSE(c);
      const auto near = exact.clearance(q, w.padding - 1e-4);
      INFO("clearance: " << (near ? near->pair.first + " vs " + near->pair.second + " at " +
                                        std::to_string(near->distance)
                                  : std::string("beyond the padding")));
      REQUIRE_FALSE(near);
      REQUIRE_FALSE(spheres.in_collision(q));
    } else {
      ++t.blocked;
      if (!hull_hit) ++t.false_blocked;
      // The mode's answer: FCL's hulls decide each pair the spheres find
      // touching, so a contact it reports is one the hulls have; the hulls
      // may touch where it does not only within a padded box's corners
      // (FCL grows a box by a cube, the spheres by a ball).
      const auto c = spheres.first_contact(q);
      if (c) REQUIRE(hull_hit);
      if (hull_hit && !c) ++t.corner;
      const auto sc = spheres.sphere_contact(q);
      REQUIRE(sc);
      CHECK_FALSE(sc->first.empty());
    }
  }
  return t;
}

}  // namespace

TEST_CASE("collision: spheres calls free only what FCL's exact meshes call free, padding kept", "[motion][spheres]") {
  for (const char* file : {"panda_table.yaml", "ur5_table.yaml", "baxter_real.yaml"}) {
    DYNAMIC_SECTION(file) {
      const auto w = sphere_scene_world(file);
      const auto t = sphere_scene_sweep(*w, w->initial, 3000);
      INFO(file << ": " << t.free << " free, " << t.blocked << " blocked by spheres, " << t.false_blocked
                << " of them free for the hulls");
      CHECK(t.free > 300);  // the test looks at free configurations, not only collisions
      CHECK(t.false_blocked < t.blocked);
      CHECK(t.corner * 50 <= t.blocked);  // the mode and FCL's hulls agree but for a few corners

      WorldState holding = w->initial;
      holding.placement[0] = WorldState::nowhere;
      holding.held = 0;
      const auto h = sphere_scene_sweep(*w, holding, 1500);
      CHECK(h.free > 100);
    }
  }
}

TEST_CASE("collision: spheres checks another arm where it stands", "[motion][spheres]") {
  LoadOptions o;
  o.compute_images = false;
  const auto w = load_world(std::filesystem::path(LTLMP_SOURCE_DIR) / "data/scenarios/two_arms/baxter_handoff.yaml", o);
  REQUIRE(w->arms.size() == 2);
  const auto left = arm_world(w, 0);
  const auto right = arm_world(w, 1);
  // The right arm stands at random configurations in front of the robot;
  // the left arm's configurations are swept against it.
  std::mt19937_64 rng(5);
  std::size_t meetings = 0;
  for (int k = 0; k < 4; ++k) {
    WorldState s = left->initial;
    s.others.push_back({1, sphere_scene_random(right->robot, rng), std::nullopt});
    const auto t = sphere_scene_sweep(*left, s, 600);
    CHECK(t.free > 30);
    CollisionScene probe(*left, left->padding, MeshCheck::spheres);
    probe.set_state(s);
    std::mt19937_64 r2(17);
    for (int i = 0; i < 600; ++i)
      if (auto c = probe.sphere_contact(sphere_scene_random(left->robot, r2)); c && c->second.rfind("arm:", 0) == 0)
        ++meetings;
  }
  CHECK(meetings > 0);  // the other arm is in the scene, not ignored
}

TEST_CASE("collision: spheres is a scenario and option value, and bad ones say what is allowed", "[motion][spheres]") {
  CHECK(parse_mesh_check("spheres") == MeshCheck::spheres);
  CHECK(parse_mesh_check("convex") == MeshCheck::convex);
  CHECK(parse_mesh_check("exact") == MeshCheck::exact);
  CHECK_FALSE(parse_mesh_check("sphere"));
  CHECK(std::string(to_string(MeshCheck::spheres)) == "spheres");

  LoadOptions o;
  o.compute_images = false;
  o.collision = MeshCheck::spheres;
  const auto w = load_world(std::filesystem::path(LTLMP_SOURCE_DIR) / "data/scenarios/panda_table.yaml", o);
  CHECK(w->collision == MeshCheck::spheres);
  CollisionScene s(*w);
  CHECK(s.meshes() == MeshCheck::spheres);
  CHECK(s.sphere_count() > 100);
  CHECK(s.sphere_overshoot() > 0.0);
  CHECK(s.sphere_overshoot() < 0.05);
  CHECK_FALSE(s.in_collision(w->home));
  CollisionScene hulls(*w, w->padding, MeshCheck::convex);
  CHECK_FALSE(hulls.sphere_free(w->home));
  CHECK_THROWS_AS(s.in_collision(Configuration(3, 0.0)), std::invalid_argument);
}

TEST_CASE("geometry.collision: spheres is read, and a bad value names the three", "[motion][spheres]") {
  const std::filesystem::path file = std::filesystem::path(LTLMP_SOURCE_DIR) / "tests/motion/data/planar_pocket.yaml";
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string yaml = text.str();
  const auto at = yaml.find("  obstacles:");
  REQUIRE(at != std::string::npos);
  auto with = [&](const std::string& value) {
    return yaml.substr(0, at) + "  collision: " + value + "\n" + yaml.substr(at);
  };
  LoadOptions o;
  o.compute_images = false;
  const auto w = load_world_string(with("spheres"), file, o);
  CHECK(w->collision == MeshCheck::spheres);
  // The planar arm beside its posts: the home is free, the first link
  // through a post (30 degrees up or down) is not.
  CollisionScene s(*w);
  CHECK_FALSE(s.in_collision(w->home));
  CHECK(s.in_collision(Configuration{0.5236, 0.0, 0.0}));
  CHECK(s.in_collision(Configuration{-0.5236, 0.0, 0.0}));
  CHECK_FALSE(s.in_collision(Configuration{0.0, 0.0, 0.0}));  // in the pocket between them
  try {
    (void)load_world_string(with("balls"), file, o);
    FAIL("no error");
  } catch (const GeometryError& e) {
    CHECK_THAT(e.what(), Catch::Contains("geometry.collision") && Catch::Contains("convex, exact or spheres") &&
                             Catch::Contains("'balls'"));
  }
}
