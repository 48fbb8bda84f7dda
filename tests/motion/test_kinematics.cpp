#include <catch2/catch.hpp>
#include <algorithm>
#include <random>

#include "ltlmp/motion/errors.hpp"
#include "ltlmp/motion/ik.hpp"
#include "ltlmp/motion/robot_model.hpp"
#include "support.hpp"

using namespace ltlmp::motion;
using ltlmp::motion::test::source;

namespace {
RobotModel baxter_to(const std::string& tip) {
  return RobotModel::load(source("data/robots/baxter_right_arm.urdf"), "base", tip);
}
}  // namespace

TEST_CASE("Baxter forward kinematics at q = 0 matches robots.md", "[motion][fk]") {
  const auto r = baxter_to("right_gripper");
  REQUIRE(r.dof() == 7);
  const Configuration q(7, 0.0);
  const Eigen::Vector3d p = r.tool_pose(q).translation();
  CHECK(p.x() == Approx(0.8151).margin(5e-4));
  CHECK(p.y() == Approx(-1.0101).margin(5e-4));
  CHECK(p.z() == Approx(0.3210).margin(5e-4));
  // The tool point sits 0.1577 m beyond right_hand, 0.1327 m beyond right_gripper.
  const auto tool = baxter_to("right_gripper_tool");
  CHECK((tool.tool_pose(q).translation() - p).norm() == Approx(0.1327).margin(1e-6));
}

TEST_CASE("PR2 forward kinematics at q = 0 matches robots.md", "[motion][fk]") {
  const auto r = RobotModel::load(source("data/robots/pr2_right_arm.urdf"), "torso_lift_link", "r_gripper_tool_frame");
  REQUIRE(r.dof() == 7);
  const Eigen::Vector3d p = r.tool_pose(Configuration(7, 0.0)).translation();
  CHECK(p.x() == Approx(1.001).margin(1e-6));
  CHECK(p.y() == Approx(-0.188).margin(1e-6));
  CHECK(p.z() == Approx(0.0).margin(1e-6));
  // The whole model: the base joint along y, the torso frozen by fixed_joints.
  const auto full = RobotModel::load(source("data/robots/pr2_right_arm.urdf"), "world", "r_gripper_tool_frame",
                                     {{"torso_lift_joint", 0.2}});
  REQUIRE(full.dof() == 8);
  CHECK(full.joints().front().name == "base_y_joint");
  Configuration q(8, 0.0);
  q[0] = 1.5;
  const Eigen::Vector3d pw = full.tool_pose(q).translation();
  CHECK(pw.x() == Approx(-0.05 + 1.001).margin(1e-6));
  CHECK(pw.y() == Approx(1.5 - 0.188).margin(1e-6));
  CHECK(pw.z() == Approx(0.051 + 0.739675 + 0.2).margin(1e-6));
}

TEST_CASE("Frames and tool pose and Jacobian agree", "[motion][fk]") {
  const auto r = baxter_to("right_gripper_tool");
  std::mt19937_64 rng(7);
  std::vector<Eigen::Isometry3d> frames(r.dof() + 1);
  Eigen::MatrixXd jac(6, static_cast<Eigen::Index>(r.dof()));
  for (int t = 0; t < 20; ++t) {
    auto q = ltlmp::motion::test::random_configuration(r, rng);
    const Eigen::Isometry3d tool = r.tool_jacobian(q, frames, jac);
    CHECK((tool.matrix() - r.tool_pose(q).matrix()).norm() < 1e-12);
    CHECK(((frames.back() * r.tool_offset()).matrix() - tool.matrix()).norm() < 1e-12);
    for (std::size_t i = 0; i < r.dof(); ++i) {
      auto qh = q;
      qh[i] += 1e-6;
      const Eigen::Vector3d dp = (r.tool_pose(qh).translation() - tool.translation()) / 1e-6;
      CHECK((dp - jac.block<3, 1>(0, static_cast<Eigen::Index>(i))).norm() < 1e-4);
    }
  }
}

TEST_CASE("Every link's frame gives its pose: the tool link's is the tool pose", "[motion][fk]") {
  // The chain to right_gripper_tool; right_hand is on it (rigid to the last
  // frame), right_upper_shoulder early on it.
  const auto r = baxter_to("right_gripper_tool");
  std::mt19937_64 rng(11);
  std::vector<Eigen::Isometry3d> frames(r.dof() + 1);
  for (int t = 0; t < 10; ++t) {
    const auto q = ltlmp::motion::test::random_configuration(r, rng);
    r.forward(q, frames);
    for (const char* link : {"right_gripper_tool", "right_hand", "right_upper_shoulder"}) {
      const auto lf = r.link_frame(link);
      REQUIRE(lf);
      // The same pose as the chain that ends there.
      const auto to = baxter_to(link);
      std::vector<double> head(q.begin(), q.begin() + static_cast<std::ptrdiff_t>(to.dof()));
      CHECK(((frames[lf->frame] * lf->pose).matrix() - to.tool_pose(head).matrix()).norm() < 1e-12);
    }
  }
  CHECK(r.link_frame("base")->frame == 0);
  CHECK(!r.link_frame("no_such_link"));
  const auto names = r.link_names();
  CHECK(std::is_sorted(names.begin(), names.end()));
  CHECK(std::find(names.begin(), names.end(), "right_hand") != names.end());
}

TEST_CASE("IK round trips FK(IK(pose)) = pose within 1e-4 m", "[motion][ik]") {
  struct Case {
    RobotModel robot;
    bool orientation;
  };
  std::vector<Case> cases;
  cases.push_back({baxter_to("right_gripper_tool"), true});
  cases.push_back({RobotModel::load(source("data/robots/pr2_right_arm.urdf"), "world", "r_gripper_tool_frame",
                                    {{"torso_lift_joint", 0.2}}),
                   true});
  cases.push_back({RobotModel::load(source("data/robots/planar3.urdf"), "base", "tool"), false});
  for (const auto& c : cases) {
    std::mt19937_64 rng(11);
    IkOptions o;
    o.orientation = c.orientation;
    o.max_solutions = 3;
    int solved = 0;
    const int trials = 40;
    for (int t = 0; t < trials; ++t) {
      const auto q = ltlmp::motion::test::random_configuration(c.robot, rng);
      const Eigen::Isometry3d target = c.robot.tool_pose(q);
      o.seed = static_cast<std::uint64_t>(t + 1);
      const auto sols = solve_ik(c.robot, target, o);
      if (!sols.empty()) ++solved;
      for (const auto& s : sols) {
        REQUIRE(c.robot.within_limits(s));
        const Eigen::Isometry3d got = c.robot.tool_pose(s);
        CHECK((got.translation() - target.translation()).norm() < 1e-4);
        if (c.orientation) CHECK(Eigen::AngleAxisd(got.linear() * target.linear().transpose()).angle() < 1e-3);
      }
      // Several solutions are distinct.
      for (std::size_t a = 0; a < sols.size(); ++a)
        for (std::size_t b = a + 1; b < sols.size(); ++b) {
          double d = 0;
          for (std::size_t k = 0; k < sols[a].size(); ++k) d = std::max(d, std::abs(sols[a][k] - sols[b][k]));
          CHECK(d > o.min_separation);
        }
    }
    INFO("robot " << c.robot.name());
    CHECK(solved >= trials * 9 / 10);
  }
}

TEST_CASE("IK with a free turn reaches a five-joint arm's poses turned about an axis", "[motion][ik]") {
  // A pose the five-joint arm reaches, turned about a vertical line through
  // a point near it: the exact IK cannot reach the turned pose (five joints
  // hold only some turns), the free-turn IK finds a turn it reaches — and
  // that is the reached pose turned back about the same line.
  const RobotModel r = RobotModel::load(source("tests/sceneinit/data/five_joint_arm.urdf"), "base", "hand");
  REQUIRE(r.dof() == 5);
  std::mt19937_64 rng(5);
  int exact = 0, turned_ok = 0;
  const int trials = 30;
  for (int t = 0; t < trials; ++t) {
    const auto q = ltlmp::motion::test::random_configuration(r, rng);
    const Eigen::Isometry3d reached = r.tool_pose(q);
    const FreeTurn free{reached.translation() + Eigen::Vector3d(0.01, -0.02, 0.0), Eigen::Vector3d::UnitZ()};
    const Eigen::Isometry3d target = turned(reached, free, 0.7);
    IkOptions o;
    o.seed = static_cast<std::uint64_t>(t + 1);
    o.restarts = 10;
    if (!solve_ik(r, target, o).empty()) ++exact;
    const auto sols = solve_ik_turn(r, target, free, o);
    if (sols.empty()) continue;
    ++turned_ok;
    for (const auto& s : sols) {
      REQUIRE(r.within_limits(s.q));
      const Eigen::Isometry3d want = turned(target, free, s.turn), got = r.tool_pose(s.q);
      CHECK((got.translation() - want.translation()).norm() < 1e-4);
      CHECK(Eigen::AngleAxisd(got.linear() * want.linear().transpose()).angle() < 1e-3);
      // The turned pose keeps the approach's tilt from the axis (a turn about z).
      CHECK(std::abs(got.linear().col(0).z() - target.linear().col(0).z()) < 1e-3);
    }
  }
  CHECK(exact <= trials / 10);
  CHECK(turned_ok >= trials * 8 / 10);
}

TEST_CASE("Robot loading errors name the problem", "[motion][errors]") {
  auto expect = [](auto&& f, const std::string& needle) {
    try {
      f();
      FAIL("no error for " << needle);
    } catch (const GeometryError& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find(needle) != std::string::npos);
    }
  };
  expect([] { (void)RobotModel::load("/nonexistent/robot.urdf", "a", "b"); }, "not found");
  expect([] { (void)baxter_to("right_elbow_nothing"); }, "right_elbow_nothing");
  expect([] { (void)RobotModel::load(source("data/robots/baxter_right_arm.urdf"), "right_hand", "base"); }, "not below");
  expect([] { (void)RobotModel::load(source("data/robots/baxter_right_arm.urdf"), "base", "right_hand", {{"nojoint", 0.0}}); },
         "nojoint");
  const auto bad = ltlmp::motion::test::write_temp("garbage.urdf", "<robot name='x'><link name='a'></robot");
  expect([&] { (void)RobotModel::load(bad, "a", "a"); }, "is not XML: line 1");
  const auto mesh = ltlmp::motion::test::write_temp(
      "mesh.urdf",
      "<robot name='m'><link name='a'/><link name='b'><collision><geometry><mesh filename='x.stl'/></geometry>"
      "</collision></link><joint name='j' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 0 1'/>"
      "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint></robot>");
  expect([&] { (void)RobotModel::load(mesh, "a", "b"); }, "mesh");
}
