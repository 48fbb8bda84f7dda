#pragma once
// What the heuristics read of the task, once and without the abstraction's
// type (docs/search.md): the DFA, each object's propositions and the
// letters of its locations, whether a cube allows an object at a location,
// the DFA's entering edges and the backward search to acceptance over the
// edges a test keeps. CarryHeuristic, MandatoryHeuristic and
// RolloutHeuristic build their tables from these, in non-template code
// (src/carry_tables.cpp), instead of each re-deriving them once per
// abstraction and node width.

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include <ltlmp/automaton/dfa.hpp>
#include <ltlmp/product/product.hpp>

namespace ltlmp::product {

class TaskTables {
 public:
  // `masks`: [o * locations + l], the propositions true when object o rests
  // at l (Product::masks); kept by reference.
  TaskTables(const automaton::Dfa& dfa, const std::vector<Letter>& masks, std::uint32_t objects,
             std::uint32_t locations, std::uint32_t nodes);

  const automaton::Dfa& dfa() const noexcept { return *dfa_; }
  std::uint32_t objects() const noexcept { return objects_; }
  std::uint32_t locations() const noexcept { return locations_; }
  std::uint32_t nodes() const noexcept { return nodes_; }

  Letter mask(std::uint32_t o, std::uint32_t l) const noexcept { return (*masks_)[std::size_t{o} * locations_ + l]; }
  // Object o's propositions (the union of its masks).
  Letter bits(std::uint32_t o) const noexcept { return bits_[o]; }
  // Whether cube c's literals on object o hold with o's propositions `m`
  // (mask(o, l) for o resting at l; 0 for o held or elsewhere).
  bool allowed_letter(std::uint32_t o, const automaton::Cube& c, Letter m) const noexcept {
    return (m & c.care & bits_[o]) == (c.value & bits_[o]);
  }
  bool allowed(std::uint32_t o, const automaton::Cube& c, std::uint32_t l) const noexcept {
    return allowed_letter(o, c, mask(o, l));
  }
  // Whether c needs o resting somewhere (a positive literal on it), and
  // whether it says anything about o at all.
  bool needs(std::uint32_t o, const automaton::Cube& c) const noexcept { return (c.value & bits_[o]) != 0; }
  bool constrains(std::uint32_t o, const automaton::Cube& c) const noexcept { return (c.care & bits_[o]) != 0; }

  // Each DFA state's entering edges from another state, the sink's left out.
  using Into = std::vector<std::vector<std::pair<automaton::State, const automaton::Cube*>>>;
  const Into& into() const;
  // ok[q]: acceptance is reachable from q along edges whose cubes `keep`
  // (backward from the accepting states; `ok` is resized).
  void reach_acceptance(const std::function<bool(const automaton::Cube&)>& keep, std::vector<bool>& ok) const;

 private:
  const automaton::Dfa* dfa_;
  const std::vector<Letter>* masks_;
  std::uint32_t objects_, locations_, nodes_;
  std::vector<Letter> bits_;
  mutable std::vector<std::vector<std::pair<automaton::State, const automaton::Cube*>>> into_;
  mutable bool into_built_ = false;
};

template <class P>
TaskTables task_tables(const P& p) {
  const auto& scene = p.abstraction().scenario();
  return TaskTables(p.dfa(), p.masks(), static_cast<std::uint32_t>(p.abstraction().num_objects()),
                    static_cast<std::uint32_t>(scene.num_locations()), static_cast<std::uint32_t>(scene.num_nodes()));
}

// All-pairs least distances in place (n x n, row-major): the heuristics'
// one Floyd-Warshall.
void floyd_warshall(double* m, std::uint32_t n);

}  // namespace ltlmp::product
