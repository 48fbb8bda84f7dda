#pragma once
// The naive abstraction of thesis Sec. 5.5: a node holds only the objects'
// locations, the robot's location and the held object. There is no action and
// no intermediate area: the robot moves between any two locations of interest
// in one transition (it starts at the scenario's start node and never returns
// there). Guides are turned into the manipulation abstraction's explicit
// steps by explain(), going through the location graph's shortest paths.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <ltlmp/abstraction/abstraction.hpp>
#include <ltlmp/abstraction/placements.hpp>

namespace ltlmp::abstraction {

class Naive : public PackedPlacements {
 public:
  explicit Naive(const scene::Scenario& s);

  std::string_view name() const noexcept { return "naive"; }

  template <class F>
  void for_each_successor(node_type n, F&& f) const {
    const std::uint32_t r = ee(n);
    const std::uint32_t h = pack_.held.get(n);
    const Rule move = h == 0 ? Rule::NaiveMove : Rule::NaiveCarry;
    for (std::uint32_t l = 0; l < num_locations_; ++l)
      if (l != r) f(pack_.ee.set(n, l), move);
    if (r >= num_locations_) return;
    if (h == 0) {
      if (auto i = object_at(n, r))
        f(pack_.held.set(pack_.set_pos(n, *i, gripper_code_), *i + 1), Rule::NaiveGrasp);
    } else if (!object_at(n, r)) {
      f(pack_.held.set(pack_.set_pos(n, h - 1, r), 0), Rule::NaivePlace);
    }
  }

  std::optional<Carry> carried(node_type from, node_type to) const noexcept {
    auto h = holding(from);
    if (!h || holding(to) != h || ee(from) == ee(to)) return std::nullopt;
    return Carry{*h, ee(from), ee(to)};
  }
  std::vector<CarryEdge> carry_edges() const;

  std::vector<Step> explain(const std::vector<node_type>& path) const;

};

static_assert(Abstraction<Naive>);

}  // namespace ltlmp::abstraction
