#pragma once
// Symbolic formula progression (private to the automaton library): the
// engine under both tiers of automata. The explicit translator
// (translate.cpp) expands every state and minimises; the on-the-fly tier
// (a lazy Dfa) expands a state when a search first steps from it.
//
// A state is a positive boolean function over *obligations* (sub-formulas
// that must hold from the next position on), kept as a BDD: canonical, so a
// state is its BDD node. Reading a letter unfolds every obligation one step
// (F a = a | X F a, a U b = b | (a & X(a U b)), ...): composing the state
// with the unfoldings gives a BDD over the propositions (ordered first) and
// the next position's obligations. Each path through the proposition levels
// is an edge (a cube), and the sub-diagram where it leaves those levels is
// the successor state. Letters are never enumerated.
//
// Co-safe semantics: a prefix is good when every continuation reaches the
// state `true`; a state is good when all its infinite paths do. LTLf
// semantics: obligations remember whether they came from a weak next (G, R,
// W, X: satisfied when the word ends) or a strong one (F, U, M, X[!]); a
// state accepts when the word may end there.
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <ltlmp/automaton/dfa.hpp>
#include <ltlmp/ltl/formula.hpp>

#include "dd.hpp"

namespace ltlmp::automaton::detail {

class Progression {
 public:
  Progression(ltl::Formula f, Semantics sem);

  const std::vector<std::string>& aps() const noexcept { return aps_; }
  Semantics semantics() const noexcept { return sem_; }

  // States in the order they were discovered; the initial one is 0.
  std::size_t num_states() const noexcept { return states_.size(); }
  std::size_t num_expanded_edges() const noexcept { return num_edges_; }
  bool expanded(State s) const noexcept { return expanded_[s] != 0; }
  // The edges of state s: disjoint cubes covering all letters (memoised;
  // discovers their targets).
  const std::vector<Edge>& edges(State s);
  bool is_true(State s) const noexcept { return states_[s] == kTrue; }
  std::optional<State> false_state() const noexcept {
    auto it = state_id_.find(kFalse);
    return it == state_id_.end() ? std::nullopt : std::optional<State>(it->second);
  }
  // States built so far known to accept (co-safe: decided good; LTLf: all
  // that accept).
  std::size_t num_known_accepting() const noexcept;
  bool is_false(State s) const noexcept { return states_[s] == kFalse; }
  // Co-safe: every infinite path from s reaches `true` (memoised; expands
  // what it needs). LTLf: the word may end in s.
  bool accepting(State s);
  // Propositions every word accepted from s makes true at some later
  // position (sound: a subset of those; all of them for an unsatisfiable s).
  Letter mandatory(State s);
  // Propositions that occur positively in s's obligations: the only ones
  // whose becoming true can matter from s on.
  Letter possible(State s);
  // Disjunctive landmarks: sets of propositions at least one of which every
  // accepted word from s makes true at some later position (sound; the
  // empty set when s is unsatisfiable for the extraction; at most
  // kMaxClauses, none a superset of another; unit clauses are mandatory()).
  const std::vector<Letter>& clauses(State s);
  static constexpr std::size_t kMaxClauses = 64;
  // BDD nodes built so far (the engine's memory).
  std::size_t diagram_nodes() const noexcept { return dd_.size(); }
  // Refuse (throw TooLarge) once the diagram holds `n` nodes: how the
  // automatic tier choice stops an explicit translation that would be huge.
  void limit_diagram(std::size_t n) noexcept { dd_.set_limit(n); }
  // The explicit tier's budget: throw TooLarge (States) before the
  // `max_states`+1st state is made, TooLarge (Memory) once the tables
  // (bytes()) and the edges of the state being expanded pass `max_bytes`.
  void set_budget(std::size_t max_states, std::size_t max_bytes) noexcept {
    max_states_ = max_states;
    max_bytes_ = max_bytes;
    dd_.set_limit(max_bytes / Diagram::kBytesPerNode);
  }

  // --- on-the-fly tier ------------------------------------------------------
  // The successor of s for one letter, computed for that letter alone: every
  // obligation is unfolded with the propositions fixed by l, so no edge (and
  // no BDD over the propositions) is ever built. Memoised per (s, l
  // restricted to s's support).
  State step(State s, Letter l);
  // Propositions occurring in s's obligations: the letters that agree on
  // them lead to the same successor.
  Letter support(State s);
  // accepting() for the on-the-fly tier: co-safe states are first refuted
  // cheaply by the word of empty letters (a cycle or `false` before `true`
  // proves s not good), then decided exactly by accepting().
  bool accepting_on_the_fly(State s);
  // Bytes of the engine's tables (states, step cache, diagram).
  std::size_t bytes() const noexcept;

 private:
  struct Obligation {
    ltl::Formula formula;
    bool weak;
  };

  State state_of(Ref r);
  void cut(Ref r, Cube cube, std::vector<Edge>& out);
  Ref next(ltl::Formula f, bool weak);
  Ref unfold(ltl::Formula f);
  Ref compose(Ref r);
  bool good(State s);
  Letter mandatory_of(ltl::Formula f);
  Letter positive_of(ltl::Formula f);
  Letter aps_of(ltl::Formula f);
  const std::vector<Letter>& clauses_of(ltl::Formula f);
  const std::vector<Letter>& clauses_of(Ref r);
  Ref unfold_at(ltl::Formula f, Letter l);
  Ref or_absorbing(Ref u, Ref x);
  bool implies(ltl::Formula f, ltl::Formula g);
  Ref compose_at(Ref r, Letter l);
  State step_uncached(State s, Letter l);

  Semantics sem_;
  Diagram dd_;
  std::vector<std::string> aps_;
  std::uint32_t n_ = 0;
  ltl::Formula root_;
  std::unordered_map<std::uint32_t, std::uint32_t> ap_var_;
  std::vector<Obligation> obligations_;
  std::unordered_map<std::uint64_t, std::uint32_t> obligation_var_;
  std::unordered_map<std::uint32_t, Ref> unfold_memo_;
  std::unordered_map<Ref, Ref> compose_memo_;
  std::vector<Ref> states_;
  std::unordered_map<Ref, State> state_id_;
  std::vector<std::vector<Edge>> edges_;
  std::vector<std::uint8_t> expanded_;
  std::size_t num_edges_ = 0;               // over the expanded states
  std::size_t max_states_ = ~std::size_t{0}, max_bytes_ = ~std::size_t{0};  // set_budget()
  std::vector<std::uint8_t> good_;          // 0 unknown, 1 good, 2 not good
  std::unordered_map<Ref, Letter> mandatory_memo_, possible_memo_;
  std::unordered_map<std::uint32_t, Letter> formula_mandatory_, formula_positive_, formula_aps_;
  std::vector<std::uint8_t> on_stack_;      // good()'s depth-first search
  std::unordered_map<std::uint32_t, std::vector<Letter>> formula_clauses_;
  std::unordered_map<Ref, std::vector<Letter>> ref_clauses_;
  // On-the-fly tier: per-letter memos (cleared for every new letter), the
  // support of each state (~0: not computed), and the step cache.
  // Per-letter memos as flat arrays stamped with the step they belong to
  // (formula ids and diagram nodes are small dense integers): a step clears
  // nothing and allocates only when the arrays grow.
  struct Memo {
    std::vector<Ref> value;
    std::vector<std::uint32_t> stamp;
    const Ref* find(std::uint32_t key, std::uint32_t now) const {
      return key < stamp.size() && stamp[key] == now ? &value[key] : nullptr;
    }
    void put(std::uint32_t key, Ref r, std::uint32_t now) {
      if (key >= stamp.size()) {
        const std::size_t n = std::max<std::size_t>(key + 1, stamp.size() * 2);
        stamp.resize(n, 0);
        value.resize(n, 0);
      }
      stamp[key] = now;
      value[key] = r;
    }
  };
  Memo unfold_at_memo_, compose_at_memo_;
  std::uint32_t step_stamp_ = 0;
  std::unordered_map<std::uint64_t, bool> implies_memo_;
  std::vector<Letter> support_;
  struct StepSlot {
    Letter letter = 0;
    State from = ~State{0};
    State to = 0;
  };
  std::vector<StepSlot> step_cache_ = std::vector<StepSlot>(1024);
  std::size_t step_cache_size_ = 0;
};

}  // namespace ltlmp::automaton::detail
