#pragma once
// The naive abstraction of thesis Sec. 5.5: a node holds only the objects'
// locations, the robot's location and the held object. There is no action and
// no intermediate area: the robot moves between any two locations of interest
// in one transition (it starts at the scenario's start node and never returns
// there). Guides are turned into the manipulation abstraction's explicit
// steps by explain(), going through the location graph's shortest paths.
//
// Node is std::uint64_t (`Naive`) or search::Words<N> (packing.hpp).

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <ltlmp/abstraction/abstraction.hpp>
#include <ltlmp/abstraction/placements.hpp>

namespace ltlmp::abstraction {

template <class Node>
class BasicNaive : public PackedPlacements<Node> {
  using Base = PackedPlacements<Node>;
  using Base::pack_;
  using Base::num_locations_;
  using Base::gripper_code_;

 public:
  using node_type = Node;
  static constexpr unsigned kActionBits = 0;

  explicit BasicNaive(const scene::Scenario& s);

  std::string_view name() const noexcept { return "naive"; }

  template <class F>
  void for_each_successor(const node_type& n, F&& f) const {
    const std::uint32_t r = this->ee(n);
    const std::uint32_t h = pack_.held.get(n);
    const Rule move = h == 0 ? Rule::NaiveMove : Rule::NaiveCarry;
    for (std::uint32_t l = 0; l < num_locations_; ++l)
      if (l != r) f(pack_.ee.set(n, l), move);
    if (r >= num_locations_) return;
    if (h == 0) {
      if (auto i = this->object_at(n, r))
        f(pack_.held.set(pack_.set_pos(n, *i, gripper_code_), *i + 1), Rule::NaiveGrasp);
    } else if (!this->object_at(n, r)) {
      f(pack_.held.set(pack_.set_pos(n, h - 1, r), 0), Rule::NaivePlace);
    }
  }

  std::optional<Carry> carried(const node_type& from, const node_type& to) const noexcept {
    auto h = this->holding(from);
    if (!h || this->holding(to) != h || this->ee(from) == this->ee(to)) return std::nullopt;
    return Carry{*h, this->ee(from), this->ee(to)};
  }
  std::optional<std::pair<std::uint32_t, std::uint32_t>> moved(const node_type& from,
                                                               const node_type& to) const noexcept {
    if (this->holding(from) || this->holding(to) || this->ee(from) == this->ee(to)) return std::nullopt;
    return std::pair{this->ee(from), this->ee(to)};
  }
  std::vector<CarryEdge> carry_edges() const;
  std::vector<CarryEdge> move_edges() const;

  std::vector<Step> explain(const std::vector<node_type>& path) const;
};

using Naive = BasicNaive<std::uint64_t>;
static_assert(Abstraction<Naive>);

extern template class BasicNaive<NodeWords<1>>;
extern template class BasicNaive<NodeWords<2>>;
extern template class BasicNaive<NodeWords<3>>;
extern template class BasicNaive<NodeWords<4>>;
extern template class BasicNaive<NodeWords<8>>;
extern template class BasicNaive<NodeWords<16>>;

}  // namespace ltlmp::abstraction
