// The reachability map of the supporting surfaces (motion/reach_map.hpp) on
// the Panda's table: the surfaces found, the grid and its cap, points near
// the robot reachable, points beyond its reach not, with their causes.
#include <algorithm>
#include <cmath>

#include "ltlmp/motion/reach.hpp"
#include "ltlmp/motion/reach_map.hpp"
#include "support.hpp"

using namespace ltlmp::motion;

namespace {

std::shared_ptr<const World> panda_table() {
  static const auto w = [] {
    LoadOptions lo;
    lo.compute_images = false;
    return load_world(test::source("data/scenarios/panda_table.yaml"), lo);
  }();
  return w;
}

// Under the sanitizers (every IK descent 20-30x slower) the map is a
// coarser grid of the same surface; the counts below scale with it.
#ifdef LTLMP_SANITIZED
constexpr std::size_t kMapPoints = 120;
#else
constexpr std::size_t kMapPoints = 400;
#endif

const ReachMap& panda_map() {
  static const ReachMap m = [] {
    ReachMapOptions o;
    o.max_points = kMapPoints;
    return reach_map(*panda_table(), o);
  }();
  return m;
}

// n of the full map's 400 points, in this map's.
std::size_t scaled(std::size_t n) { return n * kMapPoints / 400; }

double planar(const Eigen::Vector3d& p) { return p.head<2>().norm(); }

}  // namespace

TEST_CASE("reach map: the Panda table's surface is the table top, sampled within the cap", "[reach_map]") {
  const World& w = *panda_table();
  const ReachMap& map = panda_map();
  // The wall's top is 0.04 m wide: the probe (the cup, radius 0.03) does not fit on it.
  REQUIRE(map.surfaces.size() == 1);
  const SupportSurface& s = map.surfaces[0];
  CHECK(s.name == "table");
  CHECK(w.obstacles.at(s.obstacle).name == "table");
  CHECK(std::abs(s.centre.z()) < 1e-9);
  CHECK(std::abs(s.length_u - 1.0) < 1e-9);
  CHECK(std::abs(s.length_v - 1.6) < 1e-9);
  CHECK(map.object == 0);
  CHECK(w.objects[map.object].name == "cup");
  CHECK(std::abs(map.margin - 0.03) < 1e-12);  // the cup's radius
  // 1.0 x 1.6 m at 0.05 m would be 19 x 31 points: coarsened to fit the cap.
  CHECK(s.spacing > 0.05);
  CHECK(s.points <= kMapPoints);
  CHECK(s.points > scaled(250));
  CHECK(s.points == map.points.size());
  INFO("spacing " << s.spacing << ", " << s.points << " points, " << map.seconds << " s");
  for (const auto& p : map.points) {
    CHECK(p.surface == 0);
    CHECK(std::abs(p.xyz.z()) < 1e-9);
    CHECK(p.xyz.x() >= -0.15 + 0.03 - 1e-9);
    CHECK(p.xyz.x() <= 0.85 - 0.03 + 1e-9);
    CHECK(std::abs(p.xyz.y()) <= 0.8 - 0.03 + 1e-9);
    REQUIRE(p.arms.size() == 1);
  }
  // Asked for fewer: coarser still.
  ReachMapOptions few;
  few.max_points = 50;
  const auto coarse = support_surfaces(w, few);
  REQUIRE(coarse.size() == 1);
  CHECK(coarse[0].points <= 50);
  CHECK(coarse[0].spacing > s.spacing);
  // The reach radius bounds the arm: the Panda's is about 1.2 m (its links
  // end to end), its shoulder on the base's axis.
  CHECK(reach_radius(w) > 1.0);
  CHECK(reach_radius(w) < 1.4);
  CHECK(planar(arm_shoulder(w)) < 1e-9);
}

TEST_CASE("reach map: Panda table: near the robot reachable, beyond its reach not, each with its cause",
          "[reach_map]") {
  const World& w = *panda_table();
  const ReachMap& map = panda_map();
  std::size_t near = 0, near_side = 0, far = 0, far_ik = 0, both = 0;
  for (const auto& p : map.points) {
    const ArmReach& a = p.arms[0];
    // The scene allows side grasps of the cup only; the map tries both kinds.
    CHECK(a.side.allowed);
    CHECK_FALSE(a.top.allowed);
    CHECK(a.side.offered);
    CHECK(a.top.offered);
    for (const KindReach* k : {&a.side, &a.top}) {
      INFO(p.name << " " << k->text);
      CHECK(k->reachable == (k->cause == ReachCause::none));
      CHECK_FALSE(k->text.empty());
      CHECK(k->text.rfind(p.name + " cup ", 0) == 0);
      if (!k->reachable) CHECK(k->text.find(std::string(": ") + to_string(k->cause)) != std::string::npos);
    }
    const std::string c = map_class(p);
    CHECK(c == (p.side() && p.top() ? "both" : p.top() ? "top" : p.side() ? "side" : "neither"));
    both += c == "both";
    // In front of the robot, where the scene's locations are (0.3 to 0.7 m).
    if (p.xyz.x() > 0.15 && planar(p.xyz) > 0.35 && planar(p.xyz) < 0.65) {
      ++near;
      near_side += a.side.reachable;
    }
    // Beyond the Panda's reach (0.855 m from its shoulder to the flange):
    // no grasp at all, and the reason is reach, not a collision: no IK
    // solution (or only outside the limits), or, for a side grasp whose
    // pre-grasp pose 0.1 m nearer the robot is still reached, the arm
    // cannot follow the approach line out to the object.
    if (planar(p.xyz) > 0.95) {
      ++far;
      INFO(p.name << ": " << a.side.text << " / " << a.top.text);
      CHECK_FALSE(a.side.reachable);
      CHECK_FALSE(a.top.reachable);
      const bool side_reach = a.side.cause == ReachCause::ik || a.side.cause == ReachCause::joint_limits ||
                              (a.side.cause == ReachCause::approach_line && a.side.record.how != "blocked");
      CHECK(side_reach);
      CHECK((a.top.cause == ReachCause::ik || a.top.cause == ReachCause::joint_limits));
      far_ik += a.side.cause == ReachCause::ik;
    }
  }
  INFO(near << " near, " << near_side << " of them by a side grasp; " << far << " far, " << far_ik << " of them ik");
  REQUIRE(near > scaled(20));
  CHECK(near_side >= near * 8 / 10);
  CHECK(far >= scaled(15));
  CHECK(far_ik > 0);
  CHECK(both > 0);

  // The scene's own locations, by `ltlmp reach`: reachable by a side grasp
  // of the cup; the map's points nearest them agree.
  ReachOptions ro;
  ro.object = 0;
  std::size_t agree = 0;
  for (const auto& r : reach(w, ro)) {
    if (r.cause != ReachCause::none) continue;
    const Eigen::Vector3d at = w.locations[r.location].pose.translation();
    const auto nearest = std::min_element(map.points.begin(), map.points.end(), [&](const MapPoint& a, const MapPoint& b) {
      return (a.xyz - at).norm() < (b.xyz - at).norm();
    });
    agree += nearest->arms[0].side.reachable;
  }
  CHECK(agree >= 7);
}

TEST_CASE("reach map: a point 1.5 m away says ik, the same point twice, any thread count, the same answer",
          "[reach_map]") {
  const World& w = *panda_table();
  const std::vector<Eigen::Vector3d> at{{1.5, 0.0, 0.0}, {0.5, 0.0, 0.0}, {0.45, -0.26, 0.0}, {1.5, 0.0, 0.0}};
  ReachMapOptions one;
  one.threads = 1;
  const auto a = reach_points(w, at, one);
  REQUIRE(a.size() == 4);
  for (const std::size_t k : {std::size_t{0}, std::size_t{3}}) {
    INFO(a[k].arms[0].side.text << " / " << a[k].arms[0].top.text);
    CHECK(a[k].arms[0].side.cause == ReachCause::ik);
    CHECK(a[k].arms[0].top.cause == ReachCause::ik);
    CHECK(a[k].arms[0].side.text.find(": ik: ") != std::string::npos);
    CHECK(std::string(map_class(a[k])) == "neither");
  }
  CHECK(a[0].name == "p.0");
  CHECK(a[1].arms[0].side.reachable);  // T3's neighbourhood
  ReachMapOptions two;
  two.threads = 3;
  const auto b = reach_points(w, at, two);
  for (std::size_t k = 0; k < at.size(); ++k) {
    CHECK(a[k].arms[0].side.cause == b[k].arms[0].side.cause);
    CHECK(a[k].arms[0].top.cause == b[k].arms[0].top.cause);
    CHECK(a[k].arms[0].side.text == b[k].arms[0].side.text);
    CHECK(a[k].arms[0].top.text == b[k].arms[0].top.text);
  }
  // Another probe: by index.
  ReachMapOptions juice;
  juice.object = 2;
  const auto j = reach_points(w, {{0.5, 0.0, 0.0}}, juice);
  CHECK(j[0].arms[0].side.text.find(" juice ") != std::string::npos);
}

TEST_CASE("reach map: bad options are refused", "[reach_map]") {
  const World& w = *panda_table();
  ReachMapOptions o;
  o.spacing = 0;
  CHECK_THROWS_AS(support_surfaces(w, o), std::invalid_argument);
  o = {};
  o.object = 99;
  CHECK_THROWS_AS(reach_points(w, {{0.5, 0, 0}}, o), std::invalid_argument);
  o = {};
  o.max_points = 0;
  CHECK_THROWS_AS(support_surfaces(w, o), std::invalid_argument);
  o = {};
  o.margin = -0.1;
  CHECK_THROWS_AS(support_surfaces(w, o), std::invalid_argument);
}

TEST_CASE("reach map: which faces are surfaces: a floor under the robot's table is left out, a box out of reach and "
          "a tilted one are none",
          "[reach_map]") {
  World w = *panda_table();
  auto box = [](const std::string& name, const Eigen::Vector3d& size, const Eigen::Isometry3d& pose) {
    Obstacle ob;
    ob.name = name;
    ob.shape = Shape::box(size.x(), size.y(), size.z());
    ob.shape.pose = pose;
    return ob;
  };
  // A floor 0.76 m below the table top, 4 m square: the robot stands on it.
  w.obstacles.push_back(box("floor", {4.0, 4.0, 0.02}, Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, -0.77))));
  // A box whose top no arm reaches, and a tilted one within reach.
  w.obstacles.push_back(box("far", {0.3, 0.3, 0.04}, Eigen::Isometry3d(Eigen::Translation3d(1.45, 0.0, -0.02))));
  w.obstacles.push_back(box("tilted", {0.3, 0.3, 0.04},
                            Eigen::Translation3d(0.3, 0.6, 0.2) * Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX())));
  ReachMapOptions o;
  o.max_points = 60;
  const auto candidates = support_surfaces(w, o);
  REQUIRE(candidates.size() == 2);
  CHECK(candidates[0].name == "table");
  CHECK(candidates[0].stands_on);
  CHECK(candidates[1].name == "floor");
  CHECK(candidates[1].stands_on);
  CHECK(std::abs(candidates[1].centre.z() + 0.76) < 1e-9);
  const auto map = reach_map(w, o);
  REQUIRE(map.surfaces.size() == 1);
  CHECK(map.surfaces[0].name == "table");
  CHECK(map.surfaces[0].probed > 0);
  REQUIRE(map.skipped.size() == 1);
  CHECK(map.skipped[0].name == "floor");
  CHECK(map.skipped[0].probed > 0);
  CHECK(map.skipped[0].probed < map.skipped[0].points);
  CHECK(map.points.size() == map.surfaces[0].points);
  for (const auto& p : map.points) {
    CHECK(p.surface == 0);
    CHECK(p.name.rfind("table.", 0) == 0);
  }
}
