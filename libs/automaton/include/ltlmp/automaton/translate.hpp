#pragma once
// LTL -> minimal DFA (docs/automata.md).
//
// Co-safe semantics: the minimal complete DFA of the formula's good prefixes
// (thesis Sec. 2.1); accepting states are absorbing. LTLf semantics: the
// minimal complete DFA of the formula's finite models (non-empty words).
// Construction: symbolic formula progression with states as BDDs over the
// formula's temporal obligations, then partition-refinement minimisation.

#include <optional>
#include <string>

#include <ltlmp/automaton/dfa.hpp>
#include <ltlmp/ltl/formula.hpp>

namespace ltlmp::automaton {

struct TranslateResult {
  std::optional<Dfa> dfa;
  std::string error;   // set when dfa is empty: what is wrong with the formula
  explicit operator bool() const noexcept { return dfa.has_value(); }
};

// Refuses (with an error naming the offending sub-formula) a formula that is
// not syntactically co-safe under Semantics::CoSafe, and formulas with more
// than kMaxAps propositions. Never throws for bad input.
TranslateResult translate(ltl::Formula f, Semantics semantics = Semantics::CoSafe);

// Parses then translates: the error carries the parser's report.
TranslateResult translate(std::string_view formula, Semantics semantics = Semantics::CoSafe);

}  // namespace ltlmp::automaton
