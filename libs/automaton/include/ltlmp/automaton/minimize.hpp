#pragma once
#include <ltlmp/automaton/dfa.hpp>

namespace ltlmp::automaton {

// The minimal complete DFA of the same language, restricted to reachable
// states; the initial state becomes 0 and states are numbered breadth-first.
Dfa minimize(const Dfa& dfa);

// True when no two distinct states of `dfa` accept the same language.
bool is_minimal(const Dfa& dfa);

}  // namespace ltlmp::automaton
