#pragma once
// What both abstractions' packed nodes share: every object's position, the
// end effector's node and the held object, in one 64-bit word or in a few
// (packing.hpp; Node is std::uint64_t or search::Words<N>). The manipulation
// abstraction adds an action field; the naive one does not (action_bits =
// 0). Accessors are inline and non-virtual: they sit on the product's hot
// path.

#include <cstdint>
#include <optional>

#include <ltlmp/abstraction/abstraction.hpp>
#include <ltlmp/abstraction/packing.hpp>
#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::abstraction {

template <class Node>
class PackedPlacements {
 public:
  using node_type = Node;
  static constexpr unsigned kWords = static_cast<unsigned>(search::word_count_v<Node>);

  const scene::Scenario& scenario() const noexcept { return *scene_; }
  node_type initial() const noexcept { return initial_; }
  unsigned node_bits() const noexcept { return pack_.total_bits; }
  const Packing& packing() const noexcept { return pack_; }
  std::size_t num_objects() const noexcept { return pack_.num_objects; }
  std::size_t num_locations() const noexcept { return num_locations_; }

  std::uint32_t ee(const node_type& n) const noexcept { return pack_.ee.get(n); }
  std::optional<std::uint32_t> holding(const node_type& n) const noexcept {
    const std::uint32_t h = pack_.held.get(n);
    return h == 0 ? std::nullopt : std::optional<std::uint32_t>(h - 1);
  }
  // The concept's arm-wise forms: one arm, so `k` is 0 (a constant the
  // generic loops over arms unroll to this one case).
  static constexpr unsigned num_arms() noexcept { return 1; }
  std::uint32_t ee(const node_type& n, unsigned /*k*/) const noexcept { return ee(n); }
  std::optional<std::uint32_t> holding(const node_type& n, unsigned /*k*/) const noexcept { return holding(n); }
  std::uint32_t object_node(const node_type& n, std::uint32_t i) const noexcept {
    const std::uint32_t p = pack_.pos(n, i);
    return p == gripper_code_ ? ee(n) : p;
  }
  // A grasp leaves the object held in `to`, a place takes it from `from`'s
  // gripper; both happen where the end effector is.
  std::optional<Site> site(const node_type& from, const node_type& to, Rule r) const noexcept {
    const bool grasp = r == Rule::GraspHold || r == Rule::NaiveGrasp;
    if (!grasp && r != Rule::PlaceMove && r != Rule::NaivePlace) return std::nullopt;
    const auto held = grasp ? holding(to) : holding(from);
    const std::uint32_t at = ee(from);
    if (!held || at >= num_locations_) return std::nullopt;
    return Site{at, *held};
  }
  // A location of interest, or kGripper.
  std::uint32_t object_location(const node_type& n, std::uint32_t i) const noexcept {
    const std::uint32_t p = pack_.pos(n, i);
    return p == gripper_code_ ? kGripper : p;
  }
  // Index of the object resting on location `loc`, if any.
  std::optional<std::uint32_t> object_at(const node_type& n, std::uint32_t loc) const noexcept {
    for (std::uint32_t i = 0; i < pack_.num_objects; ++i)
      if (pack_.pos(n, i) == loc) return i;
    return std::nullopt;
  }

  // Field updates, for code that rewrites nodes (symmetry reduction): object
  // i's position (a location or kGripper), the end effector, the held object.
  node_type with_object_location(node_type n, std::uint32_t i, std::uint32_t loc) const noexcept {
    return pack_.set_pos(n, i, loc == kGripper ? gripper_code_ : loc);
  }
  node_type with_ee(node_type n, std::uint32_t e) const noexcept { return pack_.ee.set(n, e); }
  node_type with_holding(node_type n, std::optional<std::uint32_t> h) const noexcept {
    return pack_.held.set(n, h ? *h + 1 : 0);
  }
  // The arm-wise forms (one arm: k is 0): arm k's end effector and held
  // object, and object i in arm k's gripper.
  node_type with_ee(node_type n, unsigned /*k*/, std::uint32_t e) const noexcept { return with_ee(n, e); }
  node_type with_holding(node_type n, unsigned /*k*/, std::optional<std::uint32_t> h) const noexcept {
    return with_holding(n, h);
  }
  node_type with_object_held(node_type n, std::uint32_t i, unsigned /*k*/) const noexcept {
    return with_object_location(n, i, kGripper);
  }

  // Words a node of this abstraction for `s` takes with `extra_bits` more
  // bits (the product's DFA state) after it.
  static unsigned words_needed(const scene::Scenario& s, unsigned action_bits, unsigned extra_bits) {
    return Packing::words_needed(static_cast<std::uint32_t>(s.num_objects()),
                                 static_cast<std::uint32_t>(s.num_locations() + 1),
                                 static_cast<std::uint32_t>(s.num_nodes()), action_bits, extra_bits);
  }

 protected:
  // Objects take a location or the gripper (code |L|); the end effector any
  // node of the location graph. Throws std::length_error (from Packing) when
  // a node does not fit in Node.
  PackedPlacements(const scene::Scenario& s, std::uint32_t action_bits)
      : scene_(&s),
        pack_(static_cast<std::uint32_t>(s.num_objects()), static_cast<std::uint32_t>(s.num_locations() + 1),
              static_cast<std::uint32_t>(s.num_nodes()), action_bits, kWords),
        num_locations_(static_cast<std::uint32_t>(s.num_locations())),
        gripper_code_(static_cast<std::uint32_t>(s.num_locations())) {}

  const scene::Scenario* scene_;
  Packing pack_;
  std::uint32_t num_locations_ = 0;
  std::uint32_t gripper_code_ = 0;
  node_type initial_{};
};

}  // namespace ltlmp::abstraction
