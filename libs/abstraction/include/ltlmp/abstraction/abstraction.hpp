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
// (thesis Fig. 4.2), the four moves of the naive abstraction (Sec. 5.5) and
// the multi-arm abstraction's handoff (multi_arm.hpp).
enum class Rule : std::uint8_t {
  GraspHold, HoldHold, HoldPlace, PlaceMove, MoveMove, MoveGrasp,   // manipulation
  NaiveMove, NaiveCarry, NaiveGrasp, NaivePlace,                     // naive
  Handoff,                                                           // multi-arm
};
inline constexpr std::size_t kNumRules = 11;
std::string_view to_string(Rule r) noexcept;

// Thesis Sec. 4.2.3: transitions into or out of GRASP and PLACE are free, the
// others cost 1. Naive grasps and places are free too; its moves cost 1.
constexpr double initial_weight(Rule r) noexcept {
  switch (r) {
    case Rule::HoldHold: case Rule::MoveMove: case Rule::NaiveMove: case Rule::NaiveCarry: case Rule::Handoff:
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

// One arm's part of a step: its action, end-effector node and held object.
struct ArmStep {
  Action action = Action::Move;
  std::uint32_t ee = 0;
  std::optional<std::uint32_t> holding;
  friend bool operator==(const ArmStep&, const ArmStep&) = default;
};

// One step of a guide in explicit form (contracts §5): every object's
// location-graph node (kGripper when held), the end-effector node, the held
// object and the action. With several arms (the multi-arm abstraction),
// `arms` holds every arm's part and action/ee/holding are those of `arm`,
// the arm that acted to reach this step (the first arm in the initial step;
// the receiving arm of a handoff); one-arm abstractions leave `arms` empty.
struct Step {
  Action action = Action::Move;
  std::uint32_t ee = 0;
  std::optional<std::uint32_t> holding;
  std::vector<std::uint32_t> objects;
  std::uint32_t arm = 0;
  std::vector<ArmStep> arms;
  friend bool operator==(const Step&, const Step&) = default;
};

// Where a GRASP->HOLD or PLACE->MOVE transition grasps or places, and what.
struct Site {
  std::uint32_t location, object;
  std::uint32_t arm = 0;  // several arms: the arm that grasps or places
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
  // The location-graph node object i is at: its location, or the end
  // effector's node of the arm holding it.
  { a.object_node(n, i) } -> std::same_as<std::uint32_t>;
  // Arms (one for the manipulation and naive abstractions): each arm's end
  // effector and held object.
  { a.num_arms() } -> std::convertible_to<unsigned>;
  { a.ee(n, 0u) } -> std::same_as<std::uint32_t>;
  { a.holding(n, 0u) } -> std::same_as<std::optional<std::uint32_t>>;
  // f(next, rule) for every successor, in a fixed order; no allocation.
  a.for_each_successor(n, [](const typename A::node_type&, Rule) {});
  // The location and object of a transition that grasps or places one
  // (GRASP->HOLD, PLACE->MOVE, the naive grasp and place), else nullopt.
  { a.site(n, n, Rule::GraspHold) } -> std::same_as<std::optional<Site>>;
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
