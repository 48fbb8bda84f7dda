#pragma once
// Cubes as text, for the HOA and DOT writers.
#include <string>
#include <vector>

#include <ltlmp/automaton/dfa.hpp>

namespace ltlmp::automaton::detail {

// "t", or literals joined by '&': HOA style uses AP indices ("0&!1"), DOT
// style uses names ("a & !b").
inline std::string cube_text(const Cube& c, const std::vector<std::string>* names) {
  if (c.care == 0) return names ? "true" : "t";
  std::string out;
  for (unsigned i = 0; i < 64; ++i) {
    const Letter bit = Letter{1} << i;
    if (!(c.care & bit)) continue;
    if (!out.empty()) out += names ? " & " : "&";
    if (!(c.value & bit)) out += '!';
    out += names ? (*names)[i] : std::to_string(i);
  }
  return out;
}

}  // namespace ltlmp::automaton::detail
