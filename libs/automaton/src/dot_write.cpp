#include <map>
#include <string>

#include <ltlmp/automaton/io.hpp>

#include "cube_text.hpp"

namespace ltlmp::automaton {

std::string to_dot(const Dfa& dfa, std::string_view name) {
  auto esc = [](std::string_view s) {
    std::string o;
    for (char c : s) {
      if (c == '"' || c == '\\') o += '\\';
      o += c;
    }
    return o;
  };
  std::string out = "digraph \"" + esc(name.empty() ? "dfa" : name) + "\" {\n";
  out += "  rankdir=LR;\n  node [shape=circle];\n  init [shape=point];\n";
  out += "  init -> " + std::to_string(dfa.initial()) + ";\n";
  for (State s = 0; s < dfa.num_states(); ++s) {
    out += "  " + std::to_string(s) + " [label=\"" + std::to_string(s) + "\"";
    if (dfa.accepting(s)) out += ", shape=doublecircle";
    if (dfa.is_sink(s)) out += ", style=dashed";
    out += "];\n";
  }
  for (State s = 0; s < dfa.num_states(); ++s) {
    // One arrow per target; its label is the disjunction of the cubes.
    std::map<State, std::string> labels;
    for (const Edge& e : dfa.edges(s)) {
      std::string& l = labels[e.target];
      if (!l.empty()) l += " | ";
      l += detail::cube_text(e.cube, &dfa.aps());
    }
    for (const auto& [t, l] : labels)
      out += "  " + std::to_string(s) + " -> " + std::to_string(t) + " [label=\"" + esc(l) + "\"];\n";
  }
  out += "}\n";
  return out;
}

}  // namespace ltlmp::automaton
