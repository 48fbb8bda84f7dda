#pragma once
// A complete deterministic automaton before minimisation, as the translator
// and the HOA reader produce it. Private to the automaton library.
#include <cstdint>
#include <string>
#include <vector>

#include <ltlmp/automaton/dfa.hpp>

namespace ltlmp::automaton::detail {

struct RawDfa {
  std::vector<std::string> aps;
  State initial = 0;
  std::vector<std::uint8_t> accepting;
  std::vector<std::vector<Edge>> edges;  // disjoint cubes covering all letters
};

// Minimal complete DFA of the same language (reachable part), states
// numbered breadth-first from the initial state.
Dfa minimize_raw(const RawDfa& raw);

// Number of distinct languages among the reachable states.
std::size_t count_classes(const RawDfa& raw);

}  // namespace ltlmp::automaton::detail
