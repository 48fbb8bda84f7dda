#pragma once
// Duplicate mapping keys in a YAML document (issue 35). YAML 1.2 requires a
// mapping's keys to be unique; yaml-cpp keeps every entry and its lookup
// answers the first, so a scenario with `objects:` twice would silently
// plan with the first list. Every reader of ours (scenario, geometry,
// sweep) walks what it loaded with find_duplicate_key() and refuses the
// file naming the line and the key.
//
// Header-only and internal (not installed): the libraries link it as a
// build-time interface, so each stays a standalone target.

#include <map>
#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

namespace ltlmp::detail {

struct DuplicateKey {
  std::string path;   // the key's place, e.g. "geometry.locations.T1" or "objects"
  int line = 0;       // 1-based line of the second occurrence (0: unknown)
  int first_line = 0; // 1-based line of the first
  // "line 12: duplicate key 'objects' (first at line 9): a key may appear
  // once in a mapping"
  std::string message() const {
    std::string m;
    if (line > 0) m = "line " + std::to_string(line) + ": ";
    m += "duplicate key '" + path + "'";
    if (first_line > 0) m += " (first at line " + std::to_string(first_line) + ")";
    return m + ": a key may appear once in a mapping";
  }
};

// The first duplicate key in document order, depth first; `prefix` is
// prepended to the path (a geometry file's keys are under "geometry").
inline std::optional<DuplicateKey> find_duplicate_key(const YAML::Node& node, const std::string& prefix = "") {
  if (node.IsMap()) {
    std::map<std::string, int> seen;  // key -> 1-based line
    for (const auto& kv : node) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : YAML::Dump(kv.first);
      const std::string path = prefix.empty() ? key : prefix + "." + key;
      const int line = kv.first.Mark().is_null() ? 0 : kv.first.Mark().line + 1;
      const auto [it, fresh] = seen.emplace(key, line);
      if (!fresh) return DuplicateKey{path, line, it->second};
      if (auto d = find_duplicate_key(kv.second, path)) return d;
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      if (auto d = find_duplicate_key(node[i], prefix + "[" + std::to_string(i) + "]")) return d;
  }
  return std::nullopt;
}

}  // namespace ltlmp::detail
