#include <catch2/catch.hpp>
#include <algorithm>
#include <ranges>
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

// The GRASP controller of image i at (l, o): its approach and lift lines are
// straight tool lines from the pre-image through the grasp to the
// post-image, free with exact shapes (fingers open on the approach), and the
// object it carries, lowered by `lift`, is where World::resting_pose puts it
// (a box up to a half turn, its symmetry): after a PLACE the model's object
// is the real one.
void check_controller(const World& w, std::size_t l, std::size_t o, std::size_t i, const WorldState& resting,
                      const WorldState& holding) {
  const auto& im = w.images[l][o];
  REQUIRE(im.approach.size() == im.grasp_pre.size());
  REQUIRE(im.lift.size() == im.grasp_pre.size());
  const auto& ap = im.approach[i];
  const auto& lf = im.lift[i];
  REQUIRE(ap.size() >= 2);
  REQUIRE(lf.size() >= 2);
  CHECK(ap.front() == im.grasp_pre[i]);
  CHECK(lf.front() == ap.back());
  CHECK(lf.back() == im.grasp_post[i]);
  CollisionScene exact(w, 0.0, MeshCheck::exact);
  auto tool_at = [&](const Configuration& q) { return Eigen::Isometry3d(w.base_pose * w.robot.tool_pose(q)); };
  // The image's grasp: the tool point in the object's frame (on its axis).
  const std::size_t g = w.image_grasp(l, o, i);
  const Eigen::Vector3d grasp_point = w.resting_pose(l, o) * w.held_offset(o, g).inverse().translation();
  const Eigen::Vector3d start = tool_at(ap.front()).translation();
  auto off_line = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const Eigen::Vector3d d = (b - a).normalized();
    return (p - a - (p - a).dot(d) * d).norm();
  };
  exact.set_state(resting);
  exact.set_opening(w.approach_opening(o, g));
  for (std::size_t t = 0; t < ap.size(); ++t) {
    CHECK_FALSE(exact.in_collision(ap[t]));
    CHECK(off_line(tool_at(ap[t]).translation(), start, grasp_point) < 1e-3);
    // Continuous: no joint turns more than 0.25 rad between samples, the
    // short way round (a wrist roll may cross the +-pi seam).
    if (t > 0) CHECK(w.robot.max_difference(ap[t], ap[t - 1]) <= 0.25);
  }
  CHECK((tool_at(ap.back()).translation() - grasp_point).norm() < 1e-3);
  exact.set_state(holding);
  for (const auto& q : lf) {
    CHECK_FALSE(exact.in_collision(q));
    CHECK(off_line(tool_at(q).translation(), grasp_point, grasp_point + Eigen::Vector3d(0, 0, 1)) < 1e-3);
  }
  Eigen::Isometry3d carried = tool_at(lf.back()) * w.held_offset(o, g);
  carried.translation().z() -= w.grasp.lift;
  const Eigen::Isometry3d rest = w.resting_pose(l, o);
  CHECK((carried.translation() - rest.translation()).norm() < 1e-3);
  const Eigen::Matrix3d rel = rest.linear().transpose() * carried.linear();
  CHECK(rel(2, 2) > 1.0 - 1e-6);  // upright
  if (w.objects[o].shape.kind == Shape::Kind::box)
    CHECK(std::abs(std::abs(rel(0, 0)) - 1.0) < 1e-5);  // yawed by 0 or a half turn
}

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
      REQUIRE(w.images[l][o].grasp.size() == pre.size());
      const auto candidates = ltlmp::motion::grasp_candidates(w, l, o);
      for (std::size_t i = 0; i < pre.size(); ++i) {
        holding.held_grasp = w.image_grasp(l, o, i);
        scene.set_state(resting);
        CHECK(scene.valid(pre[i]));
        scene.set_state(holding);
        CHECK(scene.valid(post[i]));
        // The pre-image's tool is pregrasp_distance back along the approach
        // of a candidate of its own grasp.
        const Eigen::Isometry3d tool = w.base_pose * w.robot.tool_pose(pre[i]);
        bool matches = false;
        for (const auto& c : candidates) {
          if (c.grasp != holding.held_grasp) continue;
          const auto want = ltlmp::motion::candidate_pose(c, w.grasp.pregrasp_distance, 0.0);
          matches = matches || ((want.translation() - tool.translation()).norm() < 1e-4 &&
                                Eigen::AngleAxisd(want.linear() * tool.linear().transpose()).angle() < 1e-3);
        }
        CHECK(matches);
        const Eigen::Isometry3d lifted = w.base_pose * w.robot.tool_pose(post[i]);
        const double back_z = w.grasp.pregrasp_distance * w.images[l][o].grasp[i].approach.z();
        CHECK(lifted.translation().z() - tool.translation().z() == Approx(w.grasp.lift + back_z).margin(3e-4));
        check_controller(w, l, o, i, resting, holding);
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
  // A location given twice: yaml-cpp would keep the first silently.
  CHECK_THAT(error_of(write_temp("dup_loc.yaml", planar_scenario(ok_locs + "    A: {xyz: [0.3, 0.0, 0.375]}\n"))),
             Catch::Contains("duplicate key 'geometry.locations.A' (first at line"));
  // So is a key of a geometry include file.
  const auto inc = write_temp("dup.geometry.yaml", "robot: {urdf: x.urdf}\nrobot: {urdf: y.urdf}\n");
  CHECK_THAT(error_of(write_temp("dup_inc.yaml", "locations: [{name: A}]\ngeometry: {include: " + inc.string() + "}\n")),
             Catch::Contains("dup.geometry.yaml: line 2: duplicate key 'robot' (first at line 1)"));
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

namespace {
// The Baxter scene with `objects` for its objects block (three objects named
// can, snack, tipjar) and `obstacles` appended to its obstacles, written to
// a temporary file with absolute paths.
std::filesystem::path baxter_variant(const std::string& name, const std::string& objects, const std::string& obstacles = "",
                                     const std::string& fingers = "") {
  std::ifstream in(source("data/scenarios/geometry/baxter.geometry.yaml"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string g = ss.str();
  auto replace = [&](const std::string& a, const std::string& b) {
    const auto at = g.find(a);
    REQUIRE(at != std::string::npos);
    g.replace(at, a.size(), b);
  };
  replace("../../robots/baxter_right_arm.urdf", source("data/robots/baxter_right_arm.urdf").string());
  replace("../../robots/baxter_right_arm.skip.yaml", source("data/robots/baxter_right_arm.skip.yaml").string());
  const auto obj_at = g.find("objects:\n"), grasp_at = g.find("grasp:\n");
  REQUIRE(obj_at != std::string::npos);
  g.replace(obj_at, grasp_at - obj_at, "objects:\n" + objects);
  if (!obstacles.empty()) replace("obstacles:\n", "obstacles:\n" + obstacles);
  if (!fingers.empty()) {
    const auto f = g.find("  fingers:"), e = g.find('\n', f);
    g.replace(f, e - f, fingers);
  }
  std::ifstream task(source("tests/motion/data/baxter.yaml"));
  std::stringstream ts;
  ts << task.rdbuf();
  std::string t = ts.str();
  t = t.substr(0, t.find("geometry:"));
  std::string indented;
  std::istringstream lines(g);
  for (std::string line; std::getline(lines, line);) indented += "  " + line + "\n";
  return write_temp(name, t + "geometry:\n" + indented);
}
}  // namespace

TEST_CASE("An object wider than the fingers open is unreachable everywhere", "[motion][world]") {
  const auto w = load_world(baxter_variant("wide.yaml",
                                           "  can: {cylinder: [0.033, 0.122], grasp_height: 0.08}\n"
                                           "  snack: {box: [0.12, 0.13, 0.16]}\n"    // 0.13 or 0.12 across the fingers
                                           "  tipjar: {cylinder: [0.05, 0.15]}\n"));  // 0.10: fits 0.11
  REQUIRE(w->fingers);
  CHECK(w->fingers->max_opening == 0.11);
  CHECK(w->fingers->rest_opening == Approx(0.075).margin(1e-9));  // the URDF's finger boxes
  const std::size_t snack = *w->object_index("snack");
  CHECK(w->object_width(snack) == 0.13);
  // Every way of holding it is too wide: from the side closing across
  // either axis (the scene takes side grasps only).
  CHECK(w->objects[snack].grasps.size() == 2);
  for (std::size_t g = 0; g < w->objects[snack].grasps.size(); ++g) CHECK(!w->fits(snack, g));
  std::size_t snack_pairs = 0;
  for (const auto& [l, o] : w->unreachable) {
    CHECK(o == snack);
    snack_pairs += o == snack ? 1 : 0;
  }
  CHECK(snack_pairs == w->locations.size());
  check_images(*w);
}

TEST_CASE("Fingers slide apart to the held object's width", "[motion][world]") {
  // A pebble just outside the tip jar's side, where the fingers are when they
  // hold it (0.10 apart) but not where they rest (0.075 apart).
  const auto w0 = ltlmp::motion::test::baxter();
  const std::size_t tipjar = *w0->object_index("tipjar"), l3 = *w0->location_index("L3");
  const Configuration q = w0->post_images(Action::grasp, l3, tipjar).front();
  const Eigen::Isometry3d tool = w0->base_pose * w0->robot.tool_pose(q);
  const Eigen::Vector3d closing = tool.linear().col(w0->grasp.closing_axis);
  // Finger tips: 0.0025 from the tool point along the approach (z) axis,
  // inner face at the object's side, 0.015 thick.
  const Eigen::Vector3d at = tool.translation() + (0.05 + 0.0075) * closing - 0.01 * tool.linear().col(2);
  std::ostringstream pebble;
  pebble << "  - {name: pebble, sphere: 0.003, xyz: [" << at.x() << ", " << at.y() << ", " << at.z() << "], padding: 0}\n";
  const auto w = load_world(baxter_variant("pebble.yaml",
                                           "  can: {cylinder: [0.033, 0.122], grasp_height: 0.08}\n"
                                           "  snack: {box: [0.12, 0.06, 0.16]}\n"
                                           "  tipjar: {cylinder: [0.05, 0.15]}\n",
                                           pebble.str()));
  CollisionScene scene(*w, 0.0);
  WorldState holding;
  holding.placement.assign(w->objects.size(), WorldState::nowhere);
  holding.held = tipjar;
  scene.set_state(holding);
  CHECK(scene.opening() == Approx(0.10));
  const auto c = scene.first_contact(q);
  REQUIRE(c.has_value());
  CHECK(c->first == "robot:right_gripper_l_finger");
  CHECK(c->second == "obstacle:pebble");
  scene.set_opening(w->fingers->rest_opening);  // closed to the URDF's gap: clear of it
  CHECK_FALSE(scene.in_collision(q));
  WorldState empty = holding;
  empty.held.reset();
  scene.set_state(empty);
  CHECK(scene.opening() == Approx(0.075).margin(1e-9));
  CHECK_FALSE(scene.in_collision(q));
}

TEST_CASE("Bad finger declarations name the problem", "[motion][world]") {
  const std::string objects = "  can: {cylinder: [0.033, 0.122]}\n  snack: {box: [0.12, 0.06, 0.16]}\n  tipjar: {cylinder: [0.05, 0.15]}\n";
  auto err = [&](const std::string& fingers) { return error_of(baxter_variant("fingers.yaml", objects, "", fingers)); };
  CHECK_THAT(err("  fingers: {links: [right_gripper_l_finger], max_opening: 0.1}"),
             Catch::Contains("geometry.robot.fingers.links: expected two finger links"));
  // Without max_opening, the fingers' prismatic joints give it: the URDF's
  // gap 0.075 m plus 0.0175 m of travel outwards each.
  {
    const auto w = load_world(baxter_variant("fingers_auto.yaml", objects, "",
                                             "  fingers: {links: [right_gripper_l_finger, right_gripper_r_finger]}"));
    REQUIRE(w->fingers);
    CHECK(w->fingers->max_opening == Approx(0.11).margin(1e-9));
    CHECK(w->fingers->rest_opening == Approx(0.075).margin(1e-9));
  }
  CHECK_THAT(err("  fingers: {links: [right_gripper_l_finger, right_gripper_l_finger], max_opening: 0.1}"),
             Catch::Contains("both fingers are on the same side of the closing axis"));
  CHECK_THAT(err("  fingers: {links: [right_gripper_l_finger, right_upper_shoulder], max_opening: 0.1}"),
             Catch::Contains("finger 'right_upper_shoulder' does not move with the tool"));
  CHECK_THAT(err("  fingers: {links: [right_gripper_l_finger, thumb], max_opening: 0.1}"),
             Catch::Contains("'thumb' is not a link with collision geometry"));
  CHECK_THAT(err("  fingers: {links: [right_gripper_l_finger, right_gripper_r_finger], max_opening: 0.1, grip: 3}"),
             Catch::Contains("unknown key 'grip'"));
}
