#pragma once
// A whole file's bytes, for the readers that parse text they hold in memory
// (scenario, plan and formula files, package manifests, meshes' headers,
// provenance hashes): nullopt when it cannot be opened, so that each caller
// says what it was reading and why that matters.
//
// Header-only and internal (not installed), as yaml_keys.hpp.

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace ltlmp::detail {

inline std::optional<std::string> read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return std::move(buffer).str();
}

}  // namespace ltlmp::detail
