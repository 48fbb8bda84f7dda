#pragma once
// What every abstraction of the manipulation domain offers the product and the
// heuristics (docs/abstractions.md): an implicit graph over packed nodes,
// generated on demand, whose transitions say which rule made them.

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include <ltlmp/search/packed_state.hpp>

namespace ltlmp::abstraction {

// The action of a manipulation-abstraction node (thesis Sec. 4.1).
enum class Action : std::uint8_t { Move = 0, Grasp = 1, Hold = 2, Place = 3 };
std::string_view to_string(Action a) noexcept;

// Which rule produced a transition: the six edges of the action graph
// (thesis Fig. 4.2) and the four moves of the naive abstraction (Sec. 5.5).
enum class Rule : std::uint8_t {
  GraspHold, HoldHold, HoldPlace, PlaceMove, MoveMove, MoveGrasp,   // manipulation
  NaiveMove, NaiveCarry, NaiveGrasp, NaivePlace,                     // naive
};
inline constexpr std::size_t kNumRules = 10;
std::string_view to_string(Rule r) noexcept;

// Thesis Sec. 4.2.3: transitions into or out of GRASP and PLACE are free, the
// others cost 1. Naive grasps and places are free too; its moves cost 1.
constexpr double initial_weight(Rule r) noexcept {
  switch (r) {
    case Rule::HoldHold: case Rule::MoveMove: case Rule::NaiveMove: case Rule::NaiveCarry:
      return 1.0;
    default:
      return 0.0;
  }
}
// Whether a rule moves an object between a location and the gripper, i.e.
// may change the labelling.
constexpr bool relabels(Rule r) noexcept {
  return r == Rule::GraspHold || r == Rule::PlaceMove || r == Rule::NaiveGrasp || r == Rule::NaivePlace;
}

// Position code of an object in the gripper.
inline constexpr std::uint32_t kGripper = 0xffffffffu;

// One step of a guide in explicit form (contracts §5): every object's
// location-graph node (kGripper when held), the end-effector node, the held
// object and the action.
struct Step {
  Action action = Action::Move;
  std::uint32_t ee = 0;
  std::optional<std::uint32_t> holding;
  std::vector<std::uint32_t> objects;
  friend bool operator==(const Step&, const Step&) = default;
};

// A transition that carries object `object` from node `from` to node `to`.
struct Carry {
  std::uint32_t object, from, to;
};
// An edge of the carry graph: the held object can go from `from` to `to` in
// one transition of the abstraction, at `weight` under the initial weights.
struct CarryEdge {
  std::uint32_t from, to;
  double weight;
};

template <class A>
concept Abstraction = requires(const A& a, typename A::node_type n, std::uint32_t i) {
  requires search::PackedState<typename A::node_type>;
  { a.initial() } -> std::same_as<typename A::node_type>;
  { a.node_bits() } -> std::convertible_to<unsigned>;
  { a.num_objects() } -> std::convertible_to<std::size_t>;
  { a.num_locations() } -> std::convertible_to<std::size_t>;
  { a.object_location(n, i) } -> std::same_as<std::uint32_t>;   // node or kGripper
  { a.ee(n) } -> std::same_as<std::uint32_t>;
  { a.holding(n) } -> std::same_as<std::optional<std::uint32_t>>;
  // f(next, rule) for every successor, in a fixed order; no allocation.
  a.for_each_successor(n, [](const typename A::node_type&, Rule) {});
  { a.carried(n, n) } -> std::same_as<std::optional<Carry>>;
  { a.carry_edges() } -> std::same_as<std::vector<CarryEdge>>;
  // The end effector moving with an empty gripper, and that graph's edges.
  { a.moved(n, n) } -> std::same_as<std::optional<std::pair<std::uint32_t, std::uint32_t>>>;
  { a.move_edges() } -> std::same_as<std::vector<CarryEdge>>;
  // The explicit action steps of a path of nodes (one node may become several).
  { a.explain(std::vector<typename A::node_type>{}) } -> std::same_as<std::vector<Step>>;
  { a.name() } -> std::convertible_to<std::string_view>;
};

}  // namespace ltlmp::abstraction
