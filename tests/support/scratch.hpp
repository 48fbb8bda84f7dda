#pragma once
// Test helpers for files: a fresh scratch folder under the build tree, and a
// file's whole contents.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ltlmp::test {

// LTLMP_BINARY_DIR/<group>/<name>, emptied and created.
inline std::filesystem::path scratch_dir(const std::string& group, const std::string& name) {
  const std::filesystem::path d = std::filesystem::path(LTLMP_BINARY_DIR) / group / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace ltlmp::test
