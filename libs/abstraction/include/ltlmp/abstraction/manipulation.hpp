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
//
// Node is std::uint64_t (`Manipulation`) or search::Words<N> for scenes whose
// nodes need more than one word (packing.hpp).

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <ltlmp/abstraction/abstraction.hpp>
#include <ltlmp/abstraction/placements.hpp>

namespace ltlmp::abstraction {

template <class Node>
class BasicManipulation : public PackedPlacements<Node> {
  using Base = PackedPlacements<Node>;
  using Base::pack_;
  using Base::num_locations_;
  using Base::gripper_code_;

 public:
  using node_type = Node;
  static constexpr unsigned kActionBits = 2;

  // Throws std::length_error when a node does not fit in Node.
  explicit BasicManipulation(const scene::Scenario& s);

  std::string_view name() const noexcept { return "manipulation"; }

  Action action(const node_type& n) const noexcept { return static_cast<Action>(pack_.action.get(n)); }

  template <class F>
  void for_each_successor(const node_type& n, F&& f) const {
    const std::uint32_t e = this->ee(n);
    switch (action(n)) {
      case Action::Move:   // rules 5 and 6
        for (std::uint32_t k = adj_begin_[e]; k < adj_begin_[e + 1]; ++k)
          f(pack_.ee.set(n, adj_[k]), Rule::MoveMove);
        if (e < num_locations_) f(pack_.action.set(n, 1), Rule::MoveGrasp);
        break;
      case Action::Grasp:  // rule 1
        if (auto i = this->object_at(n, e)) {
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
        if (!this->object_at(n, e)) {
          const std::uint32_t i = pack_.held.get(n) - 1;
          node_type m = pack_.set_pos(n, i, e);
          m = pack_.held.set(m, 0);
          f(pack_.action.set(m, 0), Rule::PlaceMove);
        }
        break;
    }
  }

  std::optional<Carry> carried(const node_type& from, const node_type& to) const noexcept {
    if (action(from) != Action::Hold || action(to) != Action::Hold || this->ee(from) == this->ee(to))
      return std::nullopt;
    return Carry{*this->holding(from), this->ee(from), this->ee(to)};
  }
  // The end effector moving empty from `from` to `to` (MOVE -> MOVE), if so.
  std::optional<std::pair<std::uint32_t, std::uint32_t>> moved(const node_type& from,
                                                               const node_type& to) const noexcept {
    if (action(from) != Action::Move || action(to) != Action::Move || this->ee(from) == this->ee(to))
      return std::nullopt;
    return std::pair{this->ee(from), this->ee(to)};
  }
  std::vector<CarryEdge> carry_edges() const;
  // Edges of the empty end effector's graph (MOVE -> MOVE), initial weights.
  std::vector<CarryEdge> move_edges() const;

  Step decode(const node_type& n) const;
  node_type encode(const Step& s) const;
  std::vector<Step> explain(const std::vector<node_type>& path) const;

 private:
  std::vector<std::uint32_t> adj_begin_, adj_;
};

using Manipulation = BasicManipulation<std::uint64_t>;
static_assert(Abstraction<Manipulation>);

extern template class BasicManipulation<NodeWords<1>>;
extern template class BasicManipulation<NodeWords<2>>;
extern template class BasicManipulation<NodeWords<3>>;
extern template class BasicManipulation<NodeWords<4>>;
extern template class BasicManipulation<NodeWords<8>>;
extern template class BasicManipulation<NodeWords<16>>;

}  // namespace ltlmp::abstraction

namespace ltlmp::abstraction {
// Whether A is a manipulation abstraction (of any node width).
template <class A> inline constexpr bool is_manipulation_v = false;
template <class Node> inline constexpr bool is_manipulation_v<BasicManipulation<Node>> = true;
}  // namespace ltlmp::abstraction
