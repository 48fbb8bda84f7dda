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

class Dfa {
 public:
  // Builds a DFA from explicit parts. `edges[s]` must be disjoint cubes that
  // cover all letters over aps.size() bits; throws std::invalid_argument
  // otherwise (callers that read user input validate first and report).
  Dfa(std::vector<std::string> aps, State initial, std::vector<bool> accepting,
      std::vector<std::vector<Edge>> edges);

  const std::vector<std::string>& aps() const noexcept { return aps_; }
  std::optional<unsigned> ap_index(std::string_view name) const noexcept;

  State initial() const noexcept { return initial_; }
  std::size_t num_states() const noexcept { return accepting_.size(); }
  std::size_t num_edges() const noexcept { return edge_list_.size(); }
  std::size_t num_accepting() const noexcept;
  bool accepting(State s) const noexcept { return accepting_[s] != 0; }

  // A rejecting state that every letter maps to itself (at most one in a
  // minimal DFA).
  std::optional<State> sink() const noexcept { return sink_; }
  bool is_sink(State s) const noexcept { return sink_ && *sink_ == s; }

  // Fewest letters that lead from `s` to an accepting state (0 when `s`
  // accepts; kUnreachable when none does).
  std::uint32_t distance(State s) const noexcept { return distance_[s]; }

  // The propositions state `s` reads: letters that agree on them step alike.
  Letter support(State s) const noexcept { return steppers_[s].support; }

  std::span<const Edge> edges(State s) const noexcept {
    return {edge_list_.data() + edge_begin_[s], edge_list_.data() + edge_begin_[s + 1]};
  }

  State step(State s, Letter l) const noexcept {
    const Stepper& st = steppers_[s];
    if (st.table_offset != kNoTable) [[likely]]
      return table_[st.table_offset + compress(l, st.support)];
    return step_slow(s, l);
  }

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
};

}  // namespace ltlmp::automaton
