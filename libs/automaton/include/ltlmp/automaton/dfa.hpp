#pragma once
// The explicit DFA (states, symbolic edges, accepting set, distance to
// acceptance) and its allocation-free step function.
//
// A letter is a bitset over the DFA's propositions: bit i is set when aps()[i]
// holds. Edges are cubes over those bits: the cubes leaving a state are
// disjoint and cover every letter (the DFA is complete). step() uses a dense
// table indexed by the bits a state actually reads (its support), so it costs
// a few instructions and never allocates; states that read very many
// propositions fall back to a compact decision diagram.

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ltlmp::automaton {

using State = std::uint32_t;
using Letter = std::uint64_t;
inline constexpr unsigned kMaxAps = 64;
inline constexpr std::uint32_t kUnreachable = std::numeric_limits<std::uint32_t>::max();

enum class Semantics : std::uint8_t { CoSafe, Ltlf };
std::string_view to_string(Semantics s) noexcept;

// The set of letters l with (l & care) == value.
struct Cube {
  Letter care = 0;
  Letter value = 0;
  bool contains(Letter l) const noexcept { return (l & care) == value; }
  friend bool operator==(const Cube&, const Cube&) = default;
};

struct Edge {
  Cube cube;
  State target = 0;
};

namespace detail {
class Progression;
}

class Dfa {
 public:
  // Builds a DFA from explicit parts. `edges[s]` must be disjoint cubes that
  // cover all letters over aps.size() bits; throws std::invalid_argument
  // otherwise (callers that read user input validate first and report).
  Dfa(std::vector<std::string> aps, State initial, std::vector<bool> accepting,
      std::vector<std::vector<Edge>> edges);

  const std::vector<std::string>& aps() const noexcept { return aps_; }
  std::optional<unsigned> ap_index(std::string_view name) const noexcept;

  // Built on the fly (Tier::Lazy) rather than explicitly.
  bool on_the_fly() const noexcept { return lz_ != nullptr; }

  State initial() const noexcept { return initial_; }
  // On the fly: the states built so far.
  std::size_t num_states() const noexcept { return lz_ ? lazy_num_states() : accepting_.size(); }
  // On the fly: the edges of the states whose edges were asked for.
  std::size_t num_edges() const noexcept { return lz_ ? lazy_num_edges() : edge_list_.size(); }
  // On the fly: among the states built, those known to accept.
  std::size_t num_accepting() const noexcept;
  bool accepting(State s) const {
    if (lz_) [[unlikely]] return lazy_accepting(s);
    return accepting_[s] != 0;
  }

  // A rejecting state that every letter maps to itself (at most one in a
  // minimal DFA). On the fly: the obligation `false`, once built.
  std::optional<State> sink() const noexcept;
  bool is_sink(State s) const noexcept {
    if (lz_) [[unlikely]] return lazy_is_sink(s);
    return sink_ && *sink_ == s;
  }

  // Fewest letters that lead from `s` to an accepting state (0 when `s`
  // accepts; kUnreachable when none does). On the fly this is only a lower
  // bound (0 or 1): the exact value would need the states beyond s.
  std::uint32_t distance(State s) const;

  // The propositions state `s` reads: letters that agree on them step alike.
  Letter support(State s) const;

  // Propositions that every word accepted from s (the letters after the one
  // that led to s) makes true at some position: exact on an explicit DFA
  // (computed for every state at the first call), a sound subset read off
  // the progressed obligation on the fly. 0 for accepting states.
  Letter mandatory(State s) const;
  // Disjunctive landmarks: sets of propositions at least one of which every
  // word accepted from s makes true at some position (at most 64, none a
  // superset of another). On the fly: read off the obligation (a
  // disjunction gives the unions of its operands' clauses); explicit: the
  // unit clauses of mandatory(s). An empty set (0) means s accepts nothing.
  // Empty for accepting states.
  std::vector<Letter> clauses(State s) const;

  std::span<const Edge> edges(State s) const {
    if (lz_) [[unlikely]] return lazy_edges(s);
    return {edge_list_.data() + edge_begin_[s], edge_list_.data() + edge_begin_[s + 1]};
  }

  State step(State s, Letter l) const {
    if (lz_) [[unlikely]] return lazy_step(s, l);
    const Stepper& st = steppers_[s];
    if (st.table_offset != kNoTable) [[likely]]
      return table_[st.table_offset + compress(l, st.support)];
    return step_slow(s, l);
  }

  // Bytes of the automaton's tables (on the fly: of the states built so far).
  std::size_t bytes() const noexcept;

 private:
  static constexpr std::uint32_t kNoTable = std::numeric_limits<std::uint32_t>::max();
  struct Stepper {
    Letter support = 0;
    std::uint32_t table_offset = kNoTable;
  };

  static std::uint64_t compress(Letter l, Letter mask) noexcept {
#if defined(__BMI2__)
    return __builtin_ia32_pext_di(l, mask);
#else
    std::uint64_t out = 0;
    unsigned bit = 0;
    for (Letter m = mask; m != 0; m &= m - 1, ++bit)
      out |= static_cast<std::uint64_t>((l & m & (~m + 1)) != 0) << bit;
    return out;
#endif
  }
  State step_slow(State s, Letter l) const noexcept;
  friend Dfa make_on_the_fly(std::shared_ptr<detail::Progression>);
  Dfa() = default;
  std::size_t lazy_num_states() const noexcept;
  std::size_t lazy_num_edges() const noexcept;
  bool lazy_accepting(State s) const;
  bool lazy_is_sink(State s) const noexcept;
  std::span<const Edge> lazy_edges(State s) const;
  State lazy_step(State s, Letter l) const;
  void build_steppers();
  void compute_distances();
  void find_sink();

  std::vector<std::string> aps_;
  State initial_ = 0;
  std::vector<std::uint8_t> accepting_;
  std::vector<std::uint32_t> edge_begin_;
  std::vector<Edge> edge_list_;
  std::vector<std::uint32_t> distance_;
  std::optional<State> sink_;
  std::vector<Stepper> steppers_;
  std::vector<State> table_;
  mutable std::vector<Letter> mandatory_;   // explicit: filled at the first mandatory()
  std::shared_ptr<detail::Progression> lazy_;
  detail::Progression* lz_ = nullptr;       // lazy_.get(), tested on the hot path
};

// An on-the-fly Dfa over a progression (translate.cpp).
Dfa make_on_the_fly(std::shared_ptr<detail::Progression> p);

}  // namespace ltlmp::automaton
