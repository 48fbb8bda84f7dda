#pragma once
// Shared fixtures for the motion tests: worlds are loaded once per process
// (computing the pre-images takes a moment).
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>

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

}  // namespace ltlmp::motion::test
