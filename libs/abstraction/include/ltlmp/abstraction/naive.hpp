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
#include <ltlmp/abstraction/packing.hpp>
#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::abstraction {

class Naive {
 public:
  using node_type = std::uint64_t;

  explicit Naive(const scene::Scenario& s);

  std::string_view name() const noexcept { return "naive"; }
  const scene::Scenario& scenario() const noexcept { return *scene_; }
  node_type initial() const noexcept { return initial_; }
  unsigned node_bits() const noexcept { return pack_.total_bits; }
  std::size_t num_objects() const noexcept { return pack_.num_objects; }
  std::size_t num_locations() const noexcept { return num_locations_; }

  std::uint32_t ee(node_type n) const noexcept { return pack_.ee.get(n); }
  std::optional<std::uint32_t> holding(node_type n) const noexcept {
    const std::uint32_t h = pack_.held.get(n);
    return h == 0 ? std::nullopt : std::optional<std::uint32_t>(h - 1);
  }
  std::uint32_t object_location(node_type n, std::uint32_t i) const noexcept {
    const std::uint32_t p = pack_.pos(n, i);
    return p == gripper_code_ ? kGripper : p;
  }
  std::optional<std::uint32_t> object_at(node_type n, std::uint32_t loc) const noexcept {
    for (std::uint32_t i = 0; i < pack_.num_objects; ++i)
      if (pack_.pos(n, i) == loc) return i;
    return std::nullopt;
  }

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

 private:
  const scene::Scenario* scene_;
  Packing pack_;
  std::uint32_t num_locations_ = 0;
  std::uint32_t gripper_code_ = 0;
  node_type initial_ = 0;
};

static_assert(Abstraction<Naive>);

}  // namespace ltlmp::abstraction
