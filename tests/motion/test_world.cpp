#include <catch2/catch.hpp>
#include <algorithm>
#include <fstream>
#include <sstream>
#include <utility>

#include "ltlmp/motion/collision.hpp"
#include "ltlmp/motion/errors.hpp"
#include "support.hpp"

using namespace ltlmp::motion;
using ltlmp::motion::test::source;
using ltlmp::motion::test::write_temp;

namespace {

// Every (location, object) but the unreachable ones has collision-free,
// paired pre- and post-images whose tool poses are the grasp convention's;
// the unreachable ones have none.
void check_images(const World& w) {
  CollisionScene scene(w);
  for (std::size_t l = 0; l < w.locations.size(); ++l)
    for (std::size_t o = 0; o < w.objects.size(); ++o) {
      INFO("location " << w.locations[l].name << ", object " << w.objects[o].name);
      const auto& pre = w.pre_images(Action::grasp, l, o);
      const auto& post = w.post_images(Action::grasp, l, o);
      const bool unreachable =
          std::find(w.unreachable.begin(), w.unreachable.end(), std::pair{l, o}) != w.unreachable.end();
      if (unreachable) {
        CHECK(pre.empty());
        CHECK(post.empty());
        continue;
      }
      REQUIRE(!pre.empty());
      REQUIRE(pre.size() == post.size());
      CHECK(w.pre_images(Action::place, l, o) == post);
      CHECK(w.post_images(Action::place, l, o) == pre);
      WorldState resting, holding;
      resting.placement.assign(w.objects.size(), WorldState::nowhere);
      resting.placement[o] = static_cast<int>(l);
      holding.placement.assign(w.objects.size(), WorldState::nowhere);
      holding.held = o;
      for (std::size_t i = 0; i < pre.size(); ++i) {
        scene.set_state(resting);
        CHECK(scene.valid(pre[i]));
        scene.set_state(holding);
        CHECK(scene.valid(post[i]));
        // The pre-image's tool is pregrasp_distance back along the approach.
        const Eigen::Isometry3d tool = w.base_pose * w.robot.tool_pose(pre[i]);
        bool matches = false;
        for (std::size_t k = 0; k < w.grasp.yaw_offsets.size(); ++k) {
          const auto want = w.grasp_tool_pose(l, o, k, w.grasp.pregrasp_distance, 0.0);
          matches = matches || ((want.translation() - tool.translation()).norm() < 1e-4 &&
                                Eigen::AngleAxisd(want.linear() * tool.linear().transpose()).angle() < 1e-3);
        }
        CHECK(matches);
        const Eigen::Isometry3d lifted = w.base_pose * w.robot.tool_pose(post[i]);
        CHECK(lifted.translation().z() - tool.translation().z() == Approx(w.grasp.lift).margin(3e-4));
      }
    }
}

std::string error_of(const std::filesystem::path& file) {
  try {
    (void)load_world(file);
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "(no error)";
}

// A scenario with inline geometry around a planar arm; `extra` replaces parts.
std::string planar_scenario(const std::string& locations_geometry, const std::string& extra = "") {
  return "name: t\nlocations:\n  - {name: A}\n  - {name: B}\nobjects:\n  - {name: box1, at: A}\n"
         "geometry:\n  robot:\n    urdf: " +
         source("data/robots/planar3.urdf").string() +
         "\n    base_link: base\n    tool_link: tool\n    gripper_links: [link3]\n    home: [-1.57, 0.0, 0.0]\n" + extra +
         "  objects:\n    box1: {box: [0.04, 0.04, 0.04]}\n"
         "  grasp: {approach_axis: x, closing_axis: y, approach_direction: [1, 0], yaw_offsets_deg: [0]}\n" +
         "  locations:\n" + locations_geometry;
}

}  // namespace

TEST_CASE("Baxter scene has every pre-image", "[motion][world]") {
  const auto w = ltlmp::motion::test::baxter();
  REQUIRE(w->locations.size() == 6);
  REQUIRE(w->objects.size() == 3);
  CHECK(w->location_index("L3") == 2U);
  CHECK(w->object_index("tipjar") == 2U);
  CHECK(w->initial.placement == std::vector<int>{2, 0, 4});
  CHECK(w->unreachable.empty());
  check_images(*w);
}

TEST_CASE("PR2 scene has every pre-image", "[motion][world]") {
  const auto w = ltlmp::motion::test::pr2();
  REQUIRE(w->robot.dof() == 8);
  REQUIRE(w->locations.size() == 8);
  CHECK(w->unreachable.empty());
  check_images(*w);
}

TEST_CASE("A pair without a pre-image is recorded, not an error", "[motion][world]") {
  // tests/motion/data/planar_shelf.yaml: the bottle cannot be lifted from
  // under the shelf at A; the box can, and every other spot suits both.
  const auto w = load_world(source("tests/motion/data/planar_shelf.yaml"));
  const std::size_t A = *w->location_index("A"), bottle = *w->object_index("bottle");
  CHECK(w->unreachable == std::vector<std::pair<std::size_t, std::size_t>>{{A, bottle}});
  CHECK(w->pre_images(Action::place, A, bottle).empty());
  CHECK(!w->pre_images(Action::grasp, A, *w->object_index("box")).empty());
  check_images(*w);
}

TEST_CASE("A location no object can be grasped at stays an error naming it", "[motion][world][errors]") {
  // The shelf scene with A moved out of the arm's reach (0.9 m): neither
  // object has a pre-image there.
  std::ifstream in(source("tests/motion/data/planar_shelf.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string y = text.str();
  auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = y.find(from);
    REQUIRE(at != std::string::npos);
    y.replace(at, from.size(), to);
  };
  replace("../../../data/robots/planar3.urdf", source("data/robots/planar3.urdf").string());
  replace("A: {xyz: [0.75, 0.0, -0.025]}", "A: {xyz: [2.5, 0.0, -0.025]}");
  const auto msg = error_of(write_temp("shelf_far.yaml", y));
  CHECK_THAT(msg, Catch::Contains("geometry.locations.A: location 'A' is not reachable: no collision-free GRASP "
                                  "pre-image for any object ('box', 'bottle')"));
}

TEST_CASE("Geometry errors name the key or value or location", "[motion][world][errors]") {
  CHECK_THAT(error_of("/nonexistent/scenario.yaml"), Catch::Contains("not found"));
  CHECK_THAT(error_of(write_temp("nogeo.yaml", "locations: [{name: A}]\n")), Catch::Contains("geometry"));
  CHECK_THAT(error_of(write_temp("yaml.yaml", "locations: [{name: A}\n")), Catch::Contains("YAML error"));
  const std::string ok_locs = "    A: {xyz: [0.75, 0.0, -0.025]}\n    B: {xyz: [0.3, 0.0, 0.375]}\n";
  CHECK_THAT(error_of(write_temp("unknown_key.yaml", planar_scenario(ok_locs, "  colour: red\n"))),
             Catch::Contains("unknown key 'colour'"));
  CHECK_THAT(error_of(write_temp("missing_loc.yaml", planar_scenario("    A: {xyz: [0.75, 0.0, -0.025]}\n"))),
             Catch::Contains("geometry.locations.B"));
  CHECK_THAT(error_of(write_temp("extra_loc.yaml", planar_scenario(ok_locs + "    Z: {xyz: [0, 0, 0]}\n"))),
             Catch::Contains("geometry.locations.Z"));
  CHECK_THAT(error_of(write_temp("bad_num.yaml", planar_scenario("    A: {xyz: [0.5, zero, 0.0]}\n    B: {xyz: [0.3, 0.0, 0.375]}\n"))),
             Catch::Contains("geometry.locations.A.xyz"));
  CHECK_THAT(error_of(write_temp("neg.yaml", planar_scenario(ok_locs, "  obstacles:\n    - {name: o, box: [1, -1, 1]}\n"))),
             Catch::Contains("positive"));
  // A location out of the arm's reach (0.9 m) is an error naming it.
  const auto far = error_of(write_temp("far.yaml", planar_scenario("    A: {xyz: [2.5, 0.0, -0.025]}\n    B: {xyz: [0.3, 0.0, 0.375]}\n")));
  CHECK_THAT(far, Catch::Contains("location 'A' is not reachable"));
  // The start configuration must be free.
  CHECK_THAT(error_of(write_temp("home.yaml", planar_scenario(ok_locs, "  obstacles:\n    - {name: wall, box: [0.1, 0.1, 0.1], xyz: [0, 0, 0.4]}\n"))),
             Catch::Contains("obstacle:wall"));
  // A good one loads, with inline geometry.
  const auto w = load_world(write_temp("good.yaml", planar_scenario(ok_locs)));
  CHECK(w->locations.size() == 2);
  CHECK(!w->pre_images(Action::grasp, 0, 0).empty());
}

TEST_CASE("Malformed geometry never crashes but is a GeometryError", "[motion][world][errors]") {
  const std::string head = "locations: [{name: A}]\nobjects: [{name: o, at: A}]\n";
  const std::string urdf = source("data/robots/planar3.urdf").string();
  const std::string robot = "  robot: {urdf: " + urdf + ", base_link: base, tool_link: tool}\n";
  const std::vector<std::string> bodies = {
      "geometry: 5\n",
      "geometry: [1, 2]\n",
      "geometry: {include: nothing.yaml}\n",
      "geometry: {include: [a]}\n",
      "geometry:\n  robot: 3\n",
      "geometry:\n  robot: {urdf: " + urdf + "}\n",
      "geometry:\n  robot: {urdf: " + urdf + ", base_link: base, tool_link: nolink}\n",
      "geometry:\n" + robot + "  locations: 5\n",
      "geometry:\n" + robot + "  locations: {A: 5}\n",
      "geometry:\n" + robot + "  locations: {A: {xyz: 5}}\n",
      "geometry:\n" + robot + "  locations: {A: {xyz: [1, 2]}}\n",
      "geometry:\n" + robot + "  locations: {[x]: {xyz: [1, 2, 3]}}\n",
      "geometry:\n" + robot + "  locations: {A: {xyz: [0.5, 0, 0]}}\n  objects: {o: {cone: 1}}\n",
      "geometry:\n" + robot + "  locations: {A: {xyz: [0.5, 0, 0]}}\n  objects: {o: {sphere: [1]}}\n",
      "geometry:\n" + robot + "  locations: {A: {xyz: [0.5, 0, 0]}}\n  objects: {o: {sphere: 0.01}}\n  grasp: {approach_axis: w}\n",
      "geometry:\n" + robot + "  locations: {A: {xyz: [0.5, 0, 0]}}\n  objects: {o: {sphere: 0.01}}\n  grasp: {approach_axis: x, closing_axis: x}\n",
      "geometry:\n" + robot + "  obstacles: {a: 1}\n",
      "geometry:\n" + robot + "  obstacles: [{name: a, box: [1, 1, 1], sphere: 1}]\n",
      "geometry:\n" + robot + "  obstacles: [{name: a, box: [.nan, 1, 1]}]\n",
  };
  int i = 0;
  for (const auto& b : bodies) {
    const auto file = write_temp("malformed" + std::to_string(i++) + ".yaml", head + b);
    INFO(head + b);
    CHECK_THROWS_AS(load_world(file), GeometryError);
  }
  // Without task-level locations.
  CHECK_THROWS_AS(load_world(write_temp("noloc.yaml", "geometry: {}\n")), GeometryError);
}

TEST_CASE("The case-study scenario files load with their geometry", "[motion][world]") {
  // data/scenarios/{baxter,pr2_1}.yaml include their geometry (docs/geometry.md):
  // names and initial placements agree with the task level, and every
  // object's GRASP pre-image at its initial location is found.
  for (const char* scenario : {"baxter.yaml", "pr2_1.yaml"}) {
    INFO(scenario);
    const auto w = load_world(source(std::string("data/scenarios/") + scenario));
    REQUIRE(!w->objects.empty());
    for (std::size_t o = 0; o < w->objects.size(); ++o) {
      const auto l = static_cast<std::size_t>(w->initial.placement[o]);
      CHECK(!w->pre_images(Action::grasp, l, o).empty());
    }
    CHECK(w->unreachable.empty());   // the thesis case studies plan as before
  }
}
