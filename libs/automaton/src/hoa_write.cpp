#include <string>

#include <ltlmp/automaton/io.hpp>

#include "cube_text.hpp"

namespace ltlmp::automaton {
namespace {

std::string quoted(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + '"';
}

}  // namespace

std::string to_hoa(const Dfa& dfa, std::string_view name) {
  std::string out = "HOA: v1\n";
  if (!name.empty()) out += "name: " + quoted(name) + "\n";
  out += "States: " + std::to_string(dfa.num_states()) + "\n";
  out += "Start: " + std::to_string(dfa.initial()) + "\n";
  out += "AP: " + std::to_string(dfa.aps().size());
  for (const auto& a : dfa.aps()) out += " " + quoted(a);
  out += "\nacc-name: Buchi\nAcceptance: 1 Inf(0)\n";
  out += "properties: trans-labels explicit-labels state-acc complete deterministic\n";
  out += "--BODY--\n";
  for (State s = 0; s < dfa.num_states(); ++s) {
    out += "State: " + std::to_string(s) + (dfa.accepting(s) ? " {0}\n" : "\n");
    for (const Edge& e : dfa.edges(s))
      out += "[" + detail::cube_text(e.cube, nullptr) + "] " + std::to_string(e.target) + "\n";
  }
  out += "--END--\n";
  return out;
}

}  // namespace ltlmp::automaton
