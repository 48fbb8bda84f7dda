#pragma once
// Scenario files (YAML, contracts §4; docs/scenarios.md). Loading never
// throws for bad input and never returns a half-loaded scenario: either the
// whole file is valid, or `error` says which key, which value and what would
// be valid.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::scene {

struct LoadResult {
  std::optional<Scenario> scenario;
  std::string error;    // "FILE: key: message" when scenario is empty
  explicit operator bool() const noexcept { return scenario.has_value(); }
};

LoadResult load_scenario_file(const std::filesystem::path& file);
// `source` names the text in error messages.
LoadResult load_scenario_string(std::string_view yaml, std::string_view source = "<string>");

}  // namespace ltlmp::scene
