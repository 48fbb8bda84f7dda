#pragma once
// Plans for the viewer tests, made by the real CLI once per process and
// cached in the build tree.
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>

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

}  // namespace ltlmp::test
