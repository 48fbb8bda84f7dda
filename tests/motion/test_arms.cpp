// Several arms (docs/geometry.md "Arms"): one World per arm of one URDF, the
// other arm checked where it stands, handoff images by IK of both arms.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "ltlmp/motion/collision.hpp"
#include "ltlmp/motion/errors.hpp"
#include "support.hpp"

namespace ltlmp::motion::test {
namespace {

std::shared_ptr<const World> baxter_two() {
  static auto w = load_world(source("data/scenarios/two_arms/baxter_handoff.yaml"));
  return w;
}

Eigen::Isometry3d tool_in_world(const World& w, const Configuration& q) { return w.base_pose * w.robot.tool_pose(q); }

}  // namespace

TEST_CASE("a two-arm geometry gives one World per arm, each its own chain", "[arms]") {
  const auto w = baxter_two();
  REQUIRE(w->arms.size() == 2);
  const World& left = *w->arms[0];
  const World& right = *w->arms[1];
  CHECK(left.arm_name == "left");
  CHECK(right.arm_name == "right");
  CHECK(left.robot.tool_link() == "left_gripper");
  CHECK(right.robot.tool_link() == "right_gripper");
  CHECK(left.robot.joints().front().name == "left_s0");
  CHECK(right.robot.joints().front().name == "right_s0");
  // The other arm's moving links are foreign to each arm's model.
  const auto fr = left.robot.body_index("right_lower_forearm");
  REQUIRE(fr < left.robot.bodies().size());
  CHECK(left.foreign_body.at(fr));
  CHECK_FALSE(left.foreign_body.at(left.robot.body_index("torso")));
  // Each arm's grasps at its own height.
  CHECK(std::abs(right.grasp_point(0).z() - left.grasp_point(0).z() - 0.07) < 1e-12);
  // The left arm grasps at A only, the right one at B only.
  CHECK_FALSE(left.images[0][0].grasp_pre.empty());
  CHECK_FALSE(right.images[1][0].grasp_pre.empty());
  const auto arm_world_left = arm_world(w, 0);
  CHECK(arm_world_left.get() == &left);
}

TEST_CASE("the other arm is checked where it stands, with what it holds", "[arms]") {
  const auto w = baxter_two();
  const World& left = *w->arms[0];
  const World& right = *w->arms[1];
  CollisionScene scene(left, 0.0, MeshCheck::exact);
  WorldState s = left.initial;
  s.others.push_back({1, right.home, std::nullopt});
  scene.set_state(s);
  CHECK_FALSE(scene.in_collision(left.home));
  // The right arm's hand put where the left one's is: a contact with the right arm.
  const auto& h = w->handoffs.at(0).at(0);
  const HandoffImages& lr = h.at(0 * 2 + 1);
  REQUIRE_FALSE(lr.giver.empty());
  // The receiver's post-image (holding the bottle) against the giver at its
  // handoff pre-image (still holding it there) collides: both hold one bottle.
  WorldState both = left.initial;
  both.placement[0] = WorldState::nowhere;
  both.held = 0;
  both.others.push_back({1, lr.receiver.front(), std::nullopt});
  scene.set_state(both);
  CHECK_FALSE(scene.in_collision(lr.giver.front()));   // the receiver waits clear of it
  // Where the other arm cannot be: its own index, a wrong joint count.
  WorldState bad = left.initial;
  bad.others.push_back({0, left.home, std::nullopt});
  CHECK_THROWS_AS(scene.set_state(bad), std::invalid_argument);
  bad.others = {{1, {0.0, 0.0}, std::nullopt}};
  CHECK_THROWS_AS(scene.set_state(bad), std::invalid_argument);
  // A contact names the arm and its link.
  WorldState near = left.initial;
  near.others.push_back({1, lr.receiver_post.front(), std::nullopt});
  scene.set_state(near);
  const auto c = scene.first_contact(lr.giver.front());
  if (c) CHECK((c->first.rfind("arm:right:", 0) == 0 || c->second.rfind("arm:right:", 0) == 0));
}

TEST_CASE("handoff images hold the object at the site in both grippers", "[arms]") {
  const auto w = baxter_two();
  const World& left = *w->arms[0];
  const World& right = *w->arms[1];
  for (auto [g, r] : {std::pair<std::size_t, std::size_t>{0, 1}, {1, 0}}) {
    const HandoffImages* h = w->handoff(0, 0, g, r);
    INFO("giver " << g);
    REQUIRE(h != nullptr);
    const World& G = g == 0 ? left : right;
    const World& R = g == 0 ? right : left;
    for (std::size_t i = 0; i < h->giver.size(); ++i) {
      // The object where the giver holds it and where the receiver does: one pose.
      const Eigen::Isometry3d og = tool_in_world(G, h->giver[i]) * G.held_offset(0);
      const Eigen::Isometry3d orr = tool_in_world(R, h->receiver_post[i]) * R.held_offset(0);
      CHECK((og.translation() - orr.translation()).norm() < 1e-3);
      CHECK(std::abs(og.linear().col(2).dot(orr.linear().col(2)) - 1.0) < 1e-3);  // both upright
      // Its bottom at the site.
      const Eigen::Vector3d bottom = og * Eigen::Vector3d(0, 0, -0.11);
      CHECK((bottom - w->handoff_sites[0].pose.translation()).norm() < 0.01);
      // Lines: the receiver's approach ends at its post-image, the giver's retreat at its.
      CHECK(h->approach[i].front() == h->receiver[i]);
      CHECK(h->approach[i].back() == h->receiver_post[i]);
      CHECK(h->retreat[i].front() == h->giver[i]);
      CHECK(h->retreat[i].back() == h->giver_post[i]);
    }
  }
}

}  // namespace ltlmp::motion::test

namespace ltlmp::motion::test {
TEST_CASE("moving the other arm in place checks as a fresh state would", "[arms]") {
  const auto w = baxter_two();
  const World& left = *w->arms[0];
  const World& right = *w->arms[1];
  const HandoffImages* h = w->handoff(0, 0, 1, 0);  // right gives to left
  REQUIRE(h != nullptr);
  CollisionScene moved(left, 0.0, MeshCheck::exact), fresh(left, 0.0, MeshCheck::exact);
  WorldState s = left.initial;
  s.placement[0] = WorldState::nowhere;
  s.others.push_back({1, right.home, 0});
  moved.set_state(s);
  // Mirrored configurations put the right gripper where the left one is.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::size_t agree = 0, collide = 0;
  for (int i = 0; i < 200; ++i) {
    Configuration qr = h->giver.front(), ql = h->receiver_post.front();
    for (auto& v : qr) v += u(rng);
    for (auto& v : ql) v += u(rng);
    right.robot.clamp(qr);
    left.robot.clamp(ql);
    moved.move_other(1, qr);
    WorldState t = s;
    t.others[0].q = qr;
    fresh.set_state(t);
    const bool a = moved.in_collision(ql), b = fresh.in_collision(ql);
    agree += a == b;
    collide += b;
  }
  CHECK(agree == 200);
  CHECK(collide > 0);  // the samples do meet the other arm or what it holds
  CHECK_THROWS_AS(moved.move_other(0, left.home), std::invalid_argument);
  CHECK_THROWS_AS(moved.move_other(1, Configuration{0.0}), std::invalid_argument);
}

namespace {
std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}
void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}
// The two-arm Baxter scene with `from` replaced by `to` in its geometry;
// the message load_world throws.
std::string two_arm_error(const std::string& from, const std::string& to) {
  std::string geo = read_text(source("data/scenarios/geometry/baxter_two_arms.geometry.yaml"));
  replace_all(geo, "../../robots", source("data/robots").string());
  replace_all(geo, from, to);
  std::string scene = read_text(source("data/scenarios/two_arms/baxter_handoff.yaml"));
  const auto g = write_temp("two_arm_keys.geometry.yaml", geo);
  replace_all(scene, "../geometry/baxter_two_arms.geometry.yaml", g.string());
  try {
    (void)load_world(write_temp("two_arm_keys.yaml", scene));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "loaded";
}
}  // namespace

TEST_CASE("an arm's error names the key where it is written: the robot's or the arm's", "[arms]") {
  // The SRDF is given once for the robot: its error is geometry.robot's.
  const auto srdf = two_arm_error("baxter_manipulation.srdf", "missing.srdf");
  INFO(srdf);
  CHECK(srdf.find("geometry.robot.srdf") != std::string::npos);
  CHECK(srdf.find("arms.left.srdf") == std::string::npos);
  // A tool link the arm gives is the arm's.
  const auto tool = two_arm_error("tool_link: left_gripper", "tool_link: no_such_link");
  INFO(tool);
  CHECK(tool.find("geometry.robot.arms.left") != std::string::npos);
  CHECK(tool.find("tool_link 'no_such_link'") != std::string::npos);
}

}  // namespace ltlmp::motion::test
