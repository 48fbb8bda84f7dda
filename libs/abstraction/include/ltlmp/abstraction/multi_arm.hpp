#pragma once
// The multi-arm manipulation abstraction (docs/abstractions.md, "Several
// arms"; issue 21): the manipulation abstraction of thesis Sec. 4.1 with one
// end effector, held object and action per arm. A node is
//   (obj_1Loc, ..., obj_nLoc, (eeLoc_k, grpObj_k, action_k) for each arm k)
// where an object's location is a location of interest or arm k's gripper.
// Each transition is one arm's step along its own action graph (Fig. 4.2),
// the others standing still — the sum of actions, as for one arm — or a
// handoff: an arm in HOLD at a handoff node gives its object to another
// arm in MOVE at the same node, which is then in HOLD with it while the
// giver is in MOVE with an empty gripper.
//
// Each arm moves only on the nodes it reaches (scene::Arm::reach); it
// starts there and never leaves them, so it grasps and places wherever it
// can be at a location of interest. A handoff weighs 1: it is a motion of
// both arms, and a free one would let guides hand objects back and forth
// for nothing. It changes no labelling (held objects satisfy nothing).
//
// Node is std::uint64_t or search::Words<N> (packing.hpp).

#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include <ltlmp/abstraction/abstraction.hpp>
#include <ltlmp/abstraction/packing.hpp>
#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::abstraction {

template <class Node>
class BasicMultiArm {
 public:
  using node_type = Node;
  static constexpr unsigned kActionBits = 2;
  static constexpr unsigned kWords = static_cast<unsigned>(search::word_count_v<Node>);

  // Throws std::length_error when a node does not fit in Node.
  explicit BasicMultiArm(const scene::Scenario& s);

  std::string_view name() const noexcept { return "multi"; }
  const scene::Scenario& scenario() const noexcept { return *scene_; }
  node_type initial() const noexcept { return initial_; }
  unsigned node_bits() const noexcept { return pack_.total_bits; }
  const Packing& packing() const noexcept { return pack_; }
  std::size_t num_objects() const noexcept { return pack_.num_objects; }
  std::size_t num_locations() const noexcept { return L_; }
  unsigned num_arms() const noexcept { return K_; }

  // Words a node for `s` takes with `extra_bits` more bits after it.
  static unsigned words_needed(const scene::Scenario& s, unsigned extra_bits) {
    const auto K = static_cast<unsigned>(s.num_arms());
    return Packing::words_needed(static_cast<std::uint32_t>(s.num_objects()),
                                 static_cast<std::uint32_t>(s.num_locations() + K),
                                 static_cast<std::uint32_t>(s.num_nodes()), kActionBits, extra_bits, K);
  }

  std::uint32_t ee(const node_type& n, unsigned k) const noexcept { return pack_.arm_ee[k].get(n); }
  std::optional<std::uint32_t> holding(const node_type& n, unsigned k) const noexcept {
    const std::uint32_t h = pack_.arm_held[k].get(n);
    return h == 0 ? std::nullopt : std::optional<std::uint32_t>(h - 1);
  }
  Action action(const node_type& n, unsigned k) const noexcept {
    return static_cast<Action>(pack_.arm_action[k].get(n));
  }
  // A location of interest, or kGripper (held by some arm: holder()).
  std::uint32_t object_location(const node_type& n, std::uint32_t i) const noexcept {
    const std::uint32_t p = pack_.pos(n, i);
    return p >= L_ ? kGripper : p;
  }
  // The arm holding object i, if any.
  std::optional<unsigned> holder(const node_type& n, std::uint32_t i) const noexcept {
    const std::uint32_t p = pack_.pos(n, i);
    return p >= L_ ? std::optional<unsigned>(p - L_) : std::nullopt;
  }
  // The location-graph node object i is at: where it rests, or its holder's
  // end effector.
  std::uint32_t object_node(const node_type& n, std::uint32_t i) const noexcept {
    const std::uint32_t p = pack_.pos(n, i);
    return p >= L_ ? ee(n, p - L_) : p;
  }
  std::optional<std::uint32_t> object_at(const node_type& n, std::uint32_t loc) const noexcept {
    for (std::uint32_t i = 0; i < pack_.num_objects; ++i)
      if (pack_.pos(n, i) == loc) return i;
    return std::nullopt;
  }

  template <class F>
  void for_each_successor(const node_type& n, F&& f) const {
    for (unsigned k = 0; k < K_; ++k) {
      const Field& act = pack_.arm_action[k];
      const Field& eef = pack_.arm_ee[k];
      const std::uint32_t e = eef.get(n);
      switch (static_cast<Action>(act.get(n))) {
        case Action::Move:   // rules 5 and 6
          for (std::uint32_t j = adj_begin_[k][e]; j < adj_begin_[k][e + 1]; ++j)
            f(eef.set(n, adj_[k][j]), Rule::MoveMove);
          if (e < L_) f(act.set(n, 1), Rule::MoveGrasp);
          break;
        case Action::Grasp:  // rule 1
          if (auto i = object_at(n, e)) {
            node_type m = pack_.set_pos(n, *i, L_ + k);
            m = pack_.arm_held[k].set(m, *i + 1);
            f(act.set(m, 2), Rule::GraspHold);
          }
          break;
        case Action::Hold:   // rules 2 and 3, and the handoffs
          for (std::uint32_t j = adj_begin_[k][e]; j < adj_begin_[k][e + 1]; ++j)
            f(eef.set(n, adj_[k][j]), Rule::HoldHold);
          if (e < L_) f(act.set(n, 3), Rule::HoldPlace);
          if (handoff_[e])
            for (unsigned t = 0; t < K_; ++t)
              if (t != k && pack_.arm_ee[t].get(n) == e && pack_.arm_action[t].get(n) == 0) {
                const std::uint32_t i = pack_.arm_held[k].get(n) - 1;
                node_type m = pack_.set_pos(n, i, L_ + t);
                m = pack_.arm_held[k].set(m, 0);
                m = act.set(m, 0);
                m = pack_.arm_held[t].set(m, i + 1);
                f(pack_.arm_action[t].set(m, 2), Rule::Handoff);
              }
          break;
        case Action::Place:  // rule 4
          if (!object_at(n, e)) {
            const std::uint32_t i = pack_.arm_held[k].get(n) - 1;
            node_type m = pack_.set_pos(n, i, e);
            m = pack_.arm_held[k].set(m, 0);
            f(act.set(m, 0), Rule::PlaceMove);
          }
          break;
      }
    }
  }

  // The arm whose fields differ between from and to (the first; a handoff
  // changes two: the giver comes first).
  std::optional<unsigned> acting_arm(const node_type& from, const node_type& to) const noexcept {
    for (unsigned k = 0; k < K_; ++k)
      if (pack_.arm_ee[k].get(from) != pack_.arm_ee[k].get(to) ||
          pack_.arm_action[k].get(from) != pack_.arm_action[k].get(to))
        return k;
    return std::nullopt;
  }
  // A GRASP->HOLD or PLACE->MOVE: where and which object.
  std::optional<Site> site(const node_type& from, const node_type& to, Rule r) const noexcept {
    if (r != Rule::GraspHold && r != Rule::PlaceMove) return std::nullopt;
    const auto k = acting_arm(from, to);
    if (!k) return std::nullopt;
    const auto held = r == Rule::GraspHold ? holding(to, *k) : holding(from, *k);
    const std::uint32_t at = ee(from, *k);
    if (!held || at >= L_) return std::nullopt;
    return Site{at, *held, *k};
  }
  std::optional<Carry> carried(const node_type& from, const node_type& to) const noexcept {
    const auto k = acting_arm(from, to);
    if (!k || action(from, *k) != Action::Hold || action(to, *k) != Action::Hold || ee(from, *k) == ee(to, *k))
      return std::nullopt;
    return Carry{*holding(from, *k), ee(from, *k), ee(to, *k)};
  }
  std::optional<std::pair<std::uint32_t, std::uint32_t>> moved(const node_type& from,
                                                               const node_type& to) const noexcept {
    const auto k = acting_arm(from, to);
    if (!k || action(from, *k) != Action::Move || action(to, *k) != Action::Move || ee(from, *k) == ee(to, *k))
      return std::nullopt;
    return std::pair{ee(from, *k), ee(to, *k)};
  }
  // Every arm's edges (each arm's own reach), initial weights.
  std::vector<CarryEdge> carry_edges() const;
  std::vector<CarryEdge> move_edges() const;

  // Field updates, for code that rewrites nodes (symmetry reduction): arm
  // k's end effector and held object, object i resting at location loc or
  // in arm k's gripper.
  node_type with_ee(node_type n, unsigned k, std::uint32_t e) const noexcept { return pack_.arm_ee[k].set(n, e); }
  node_type with_holding(node_type n, unsigned k, std::optional<std::uint32_t> h) const noexcept {
    return pack_.arm_held[k].set(n, h ? *h + 1 : 0);
  }
  node_type with_object_location(node_type n, std::uint32_t i, std::uint32_t loc) const noexcept {
    return pack_.set_pos(n, i, loc);
  }
  node_type with_object_held(node_type n, std::uint32_t i, unsigned k) const noexcept {
    return pack_.set_pos(n, i, L_ + k);
  }
  node_type with_action(node_type n, unsigned k, Action a) const noexcept {
    return pack_.arm_action[k].set(n, static_cast<std::uint64_t>(a));
  }

  Step decode(const node_type& n) const;
  node_type encode(const Step& s) const;
  std::vector<Step> explain(const std::vector<node_type>& path) const;

 private:
  const scene::Scenario* scene_;
  unsigned K_;
  std::uint32_t L_;
  Packing pack_;
  std::vector<std::vector<std::uint32_t>> adj_begin_, adj_;   // by arm: the location graph within its reach
  std::vector<bool> handoff_;                                  // by node
  node_type initial_{};
};

using MultiArm = BasicMultiArm<std::uint64_t>;
static_assert(Abstraction<MultiArm>);

extern template class BasicMultiArm<NodeWords<1>>;
extern template class BasicMultiArm<NodeWords<2>>;
extern template class BasicMultiArm<NodeWords<3>>;
extern template class BasicMultiArm<NodeWords<4>>;
extern template class BasicMultiArm<NodeWords<8>>;
extern template class BasicMultiArm<NodeWords<16>>;

// Whether A is the multi-arm abstraction (of any node width).
template <class A> inline constexpr bool is_multi_arm_v = false;
template <class Node> inline constexpr bool is_multi_arm_v<BasicMultiArm<Node>> = true;

}  // namespace ltlmp::abstraction
