#pragma once
// LTL -> minimal DFA (docs/automata.md).
//
// Co-safe semantics: the minimal complete DFA of the formula's good prefixes
// (thesis Sec. 2.1); accepting states are absorbing. LTLf semantics: the
// minimal complete DFA of the formula's finite models (non-empty words).
// Construction: symbolic formula progression with states as BDDs over the
// formula's temporal obligations, then partition-refinement minimisation.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <ltlmp/automaton/dfa.hpp>
#include <ltlmp/ltl/formula.hpp>

namespace ltlmp::automaton {

// What the explicit tier may build before it stops (the other tiers do not
// stop: auto falls back to the on-the-fly tier at its own, smaller limits,
// and the on-the-fly tier builds states as a search reaches them). States
// are counted before minimisation; memory is the progression's tables (its
// states, their edges and the decision diagram), in bytes.
struct TranslateBudget {
  std::size_t max_states = std::size_t{1} << 20;
  std::size_t max_memory = std::size_t{1} << 30;
};

struct TranslateResult {
  std::optional<Dfa> dfa;
  std::string error;   // set when dfa is empty: what is wrong with the formula, or the budget passed
  // Set when the explicit translation stopped at its budget (the formula is
  // fine): "states" or "memory"; error then says which limit and what to do.
  std::string budget;
  explicit operator bool() const noexcept { return dfa.has_value(); }
};

// Refuses (with an error naming the offending sub-formula) a formula that is
// not syntactically co-safe under Semantics::CoSafe, and formulas with more
// than kMaxAps propositions; stops (TranslateResult::budget) past the
// default TranslateBudget. Never throws for bad input.
TranslateResult translate(ltl::Formula f, Semantics semantics = Semantics::CoSafe);

// Parses then translates: the error carries the parser's report.
TranslateResult translate(std::string_view formula, Semantics semantics = Semantics::CoSafe);

// Which tier of automaton to build (dfa.hpp). Explicit: the minimal DFA,
// whole. Lazy: the on-the-fly progression, states built when a search steps
// into them (same language, not minimised). Auto: explicit when the
// translation stays small, else lazy: a formula whose structure promises
// more than kAutoMaxStates states (a conjunction multiplies its operands'
// counts) goes to the lazy tier at once, and an explicit attempt is
// abandoned as soon as it passes kAutoMaxRawStates states before
// minimisation, kAutoMaxEdges edges or kAutoMaxDiagram BDD nodes.
enum class Tier : std::uint8_t { Explicit, Lazy, Auto };
inline constexpr std::size_t kAutoMaxStates = std::size_t{1} << 8;
inline constexpr std::size_t kAutoMaxRawStates = std::size_t{1} << 10;
inline constexpr std::size_t kAutoMaxEdges = std::size_t{1} << 21;
inline constexpr std::size_t kAutoMaxDiagram = std::size_t{1} << 21;
std::string_view to_string(Tier t) noexcept;
// "explicit", "lazy", "auto"; std::nullopt for anything else.
std::optional<Tier> parse_tier(std::string_view name) noexcept;

// The two-argument forms are the explicit tier under the default budget.
TranslateResult translate(ltl::Formula f, Semantics semantics, Tier tier, const TranslateBudget& budget = {});
TranslateResult translate(std::string_view formula, Semantics semantics, Tier tier,
                          const TranslateBudget& budget = {});

}  // namespace ltlmp::automaton
