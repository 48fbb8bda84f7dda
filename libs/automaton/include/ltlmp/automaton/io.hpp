#pragma once
// Export (HOA v1, Graphviz DOT, JSON statistics) and HOA import.

#include <optional>
#include <string>
#include <string_view>

#include <ltlmp/automaton/dfa.hpp>

namespace ltlmp::automaton {

// HOA v1 as Spot's autfilt reads it: state-based Buchi acceptance,
// deterministic, complete; accepting states of a co-safe DFA are absorbing
// with a [t] self-loop so that the Buchi reading accepts the formula's models.
std::string to_hoa(const Dfa& dfa, std::string_view name = {});
std::string to_dot(const Dfa& dfa, std::string_view name = {});

struct HoaImport {
  std::optional<Dfa> dfa;
  std::string error;   // "line L: ..." when dfa is empty
  explicit operator bool() const noexcept { return dfa.has_value(); }
};

// Reads a deterministic automaton in HOA v1 (as `ltl2tgba -D` writes it:
// state- or transition-based Buchi, explicit labels). A finite word is
// accepted when every infinite continuation of the run is accepted, i.e. the
// result is the DFA of good prefixes, minimised.
HoaImport from_hoa(std::string_view text);

}  // namespace ltlmp::automaton
