#pragma once
// Shared fixtures for the motion tests: worlds are loaded once per process
// (computing the pre-images takes a moment).
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>

#include <catch2/catch.hpp>

#include "ltlmp/motion/backend.hpp"
#include "ltlmp/motion/world.hpp"

namespace ltlmp::motion::test {

inline std::filesystem::path source(const std::string& rel) { return std::filesystem::path(LTLMP_SOURCE_DIR) / rel; }

inline std::shared_ptr<const World> baxter() {
  static auto w = load_world(source("tests/motion/data/baxter.yaml"));
  return w;
}
inline std::shared_ptr<const World> pr2() {
  static auto w = load_world(source("tests/motion/data/pr2.yaml"));
  return w;
}
inline std::shared_ptr<const World> planar() {
  static auto w = load_world(source("tests/motion/data/planar_pocket.yaml"));
  return w;
}

// Writes `text` to a fresh file in the temp directory and returns its path.
inline std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  auto dir = std::filesystem::temp_directory_path() / "ltlmp_motion_test";
  std::filesystem::create_directories(dir);
  auto p = dir / name;
  std::ofstream(p) << text;
  return p;
}

inline Configuration random_configuration(const RobotModel& r, std::mt19937_64& rng) {
  Configuration q;
  for (const auto& j : r.joints()) q.push_back(std::uniform_real_distribution<double>(j.lower, j.upper)(rng));
  return q;
}

// On the planar pocket scene (`q` a good query from home): a start in the
// post, a goal in the post and a start of the wrong size are reported as
// such, whichever backend mode answers.
inline void check_bad_queries(MotionBackend& b, const MotionQuery& q) {
  MotionQuery bad = q;
  bad.start = {-0.5236, 0.0, 0.0};  // in the post
  auto r = b.plan(bad, StopCondition::within(1.0));
  CHECK(r.status == MotionStatus::invalid_start);
  CHECK_THAT(r.message, Catch::Contains("post_up"));
  bad = q;
  bad.goals = {{0.5236, 0.0, 0.0}};
  CHECK(b.plan(bad, StopCondition::within(1.0)).status == MotionStatus::invalid_goal);
  bad = q;
  bad.start = {0.0};
  CHECK(b.plan(bad, StopCondition::within(1.0)).status == MotionStatus::invalid_query);
}

// The HOLD segment carrying `object`, grasped at `from` with image `image`,
// to the place pre-images at `to`; the other objects where they start.
inline MotionQuery carry(const World& w, std::size_t from, std::size_t to, std::size_t object, std::size_t image) {
  MotionQuery hold;
  hold.start = w.post_images(Action::grasp, from, object).at(image);
  hold.state = w.initial;
  hold.state.placement[object] = WorldState::nowhere;
  hold.state.held = object;
  hold.goals = w.pre_images(Action::place, to, object);
  hold.segment = {from, to, object};
  return hold;
}

}  // namespace ltlmp::motion::test
