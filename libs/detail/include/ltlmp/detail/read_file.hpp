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

// parse(text, path) of the file's text, or a result R whose `error` says
// "cannot read WHAT 'PATH'" (the readers whose results carry an error
// string: plan files, formula files).
template <class R, class Parse>
R parse_file(const std::filesystem::path& path, const char* what, Parse&& parse) {
  if (auto text = read_file(path)) return parse(*text, path.string());
  R r;
  r.error = std::string("cannot read ") + what + " '" + path.string() + "'";
  return r;
}

}  // namespace ltlmp::detail
