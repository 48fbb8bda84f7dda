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
#include <ltlmp/abstraction/placements.hpp>

namespace ltlmp::abstraction {

class Manipulation : public PackedPlacements {
 public:
  // Throws std::length_error when a node does not fit in 64 bits.
  explicit Manipulation(const scene::Scenario& s);

  std::string_view name() const noexcept { return "manipulation"; }

  Action action(node_type n) const noexcept { return static_cast<Action>(pack_.action.get(n)); }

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
  std::vector<std::uint32_t> adj_begin_, adj_;
};

static_assert(Abstraction<Manipulation>);

}  // namespace ltlmp::abstraction
