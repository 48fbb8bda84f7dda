#pragma once
// The manipulation abstraction of thesis Sec. 4.1: nodes
// (obj_1Loc, ..., obj_nLoc, eeLoc, grpObj, action), edges the six rules of the
// action graph (Fig. 4.2), generated on demand from a packed node.
//
// Object positions: a location of interest (node index < |L|) or the gripper
// (code |L| inside the word, kGripper outside). Like the thesis, GRASP is
// reachable wherever the end effector is at a location of interest and PLACE
// wherever it holds something there; the following GRASP->HOLD (an object is
// there) and PLACE->MOVE (the location is free) are what forbid grasping
// nothing and placing on an occupied location.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <ltlmp/abstraction/abstraction.hpp>
#include <ltlmp/abstraction/packing.hpp>
#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::abstraction {

class Manipulation {
 public:
  using node_type = std::uint64_t;

  // Throws std::length_error when a node does not fit in 64 bits.
  explicit Manipulation(const scene::Scenario& s);

  std::string_view name() const noexcept { return "manipulation"; }
  const scene::Scenario& scenario() const noexcept { return *scene_; }
  node_type initial() const noexcept { return initial_; }
  unsigned node_bits() const noexcept { return pack_.total_bits; }
  std::size_t num_objects() const noexcept { return pack_.num_objects; }
  std::size_t num_locations() const noexcept { return num_locations_; }

  Action action(node_type n) const noexcept { return static_cast<Action>(pack_.action.get(n)); }
  std::uint32_t ee(node_type n) const noexcept { return pack_.ee.get(n); }
  std::optional<std::uint32_t> holding(node_type n) const noexcept {
    const std::uint32_t h = pack_.held.get(n);
    return h == 0 ? std::nullopt : std::optional<std::uint32_t>(h - 1);
  }
  std::uint32_t object_location(node_type n, std::uint32_t i) const noexcept {
    const std::uint32_t p = pack_.pos(n, i);
    return p == gripper_code_ ? kGripper : p;
  }
  // Index of the object resting on location `loc`, if any.
  std::optional<std::uint32_t> object_at(node_type n, std::uint32_t loc) const noexcept {
    for (std::uint32_t i = 0; i < pack_.num_objects; ++i)
      if (pack_.pos(n, i) == loc) return i;
    return std::nullopt;
  }

  template <class F>
  void for_each_successor(node_type n, F&& f) const {
    const std::uint32_t e = ee(n);
    switch (action(n)) {
      case Action::Move:   // rules 5 and 6
        for (std::uint32_t k = adj_begin_[e]; k < adj_begin_[e + 1]; ++k)
          f(pack_.ee.set(n, adj_[k]), Rule::MoveMove);
        if (e < num_locations_) f(pack_.action.set(n, 1), Rule::MoveGrasp);
        break;
      case Action::Grasp:  // rule 1
        if (auto i = object_at(n, e)) {
          node_type m = pack_.set_pos(n, *i, gripper_code_);
          m = pack_.held.set(m, *i + 1);
          f(pack_.action.set(m, 2), Rule::GraspHold);
        }
        break;
      case Action::Hold:   // rules 2 and 3
        for (std::uint32_t k = adj_begin_[e]; k < adj_begin_[e + 1]; ++k)
          f(pack_.ee.set(n, adj_[k]), Rule::HoldHold);
        if (e < num_locations_) f(pack_.action.set(n, 3), Rule::HoldPlace);
        break;
      case Action::Place:  // rule 4
        if (!object_at(n, e)) {
          const std::uint32_t i = pack_.held.get(n) - 1;
          node_type m = pack_.set_pos(n, i, e);
          m = pack_.held.set(m, 0);
          f(pack_.action.set(m, 0), Rule::PlaceMove);
        }
        break;
    }
  }

  std::optional<Carry> carried(node_type from, node_type to) const noexcept {
    if (action(from) != Action::Hold || action(to) != Action::Hold || ee(from) == ee(to)) return std::nullopt;
    return Carry{*holding(from), ee(from), ee(to)};
  }
  std::vector<CarryEdge> carry_edges() const;

  Step decode(node_type n) const;
  node_type encode(const Step& s) const;
  std::vector<Step> explain(const std::vector<node_type>& path) const;

 private:
  const scene::Scenario* scene_;
  Packing pack_;
  std::uint32_t num_locations_ = 0;
  std::uint32_t gripper_code_ = 0;
  std::vector<std::uint32_t> adj_begin_, adj_;
  node_type initial_ = 0;
};

static_assert(Abstraction<Manipulation>);

}  // namespace ltlmp::abstraction
