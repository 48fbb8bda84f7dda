#pragma once
// Plans for the viewer tests, made by the real CLI once per process and
// cached in the build tree.
#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace ltlmp::test {

inline std::string scenario_path(const std::string& f) {
  return std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/" + f;
}

inline std::filesystem::path viewer_tmp(const std::string& f) {
  auto dir = std::filesystem::path(LTLMP_BINARY_DIR) / "viewer_test";
  std::filesystem::create_directories(dir);
  return dir / f;
}

// `ltlmp ARGS --json FILE` into viewer_tmp(name); throws unless it exits 0.
inline std::filesystem::path make_plan(const std::string& name, const std::string& args) {
  const auto file = viewer_tmp(name);
  const auto r = run_ltlmp(args + " -q --json " + file.string());
  if (r.rc != 0) throw std::runtime_error("ltlmp " + args + " failed (" + std::to_string(r.rc) + "): " + r.out);
  return file;
}

// A pose as the page writes it, [x, y, z, qx, qy, qz, qw], as an isometry.
inline Eigen::Isometry3d page_pose(const nlohmann::json& p) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
  out.linear() = Eigen::Quaterniond(p[6].get<double>(), p[3].get<double>(), p[4].get<double>(), p[5].get<double>())
                     .normalized()
                     .toRotationMatrix();
  return out;
}

}  // namespace ltlmp::test
