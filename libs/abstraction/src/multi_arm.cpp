#include <ltlmp/abstraction/multi_arm.hpp>

#include <algorithm>

namespace ltlmp::abstraction {

template <class Node>
BasicMultiArm<Node>::BasicMultiArm(const scene::Scenario& s)
    : scene_(&s),
      K_(static_cast<unsigned>(s.num_arms())),
      L_(static_cast<std::uint32_t>(s.num_locations())),
      pack_(static_cast<std::uint32_t>(s.num_objects()), static_cast<std::uint32_t>(s.num_locations() + s.num_arms()),
            static_cast<std::uint32_t>(s.num_nodes()), kActionBits, kWords, static_cast<unsigned>(s.num_arms())),
      handoff_(s.handoff()) {
  for (const scene::Arm& a : s.arms()) {
    std::vector<std::uint32_t> begin{0}, adj;
    for (std::uint32_t u = 0; u < s.num_nodes(); ++u) {
      if (a.reach[u])
        for (std::uint32_t v : s.adjacency()[u])
          if (a.reach[v]) adj.push_back(v);
      begin.push_back(static_cast<std::uint32_t>(adj.size()));
    }
    adj_begin_.push_back(std::move(begin));
    adj_.push_back(std::move(adj));
  }
  Step init;
  for (const auto& o : s.objects()) init.objects.push_back(o.at);
  for (const scene::Arm& a : s.arms()) init.arms.push_back(ArmStep{Action::Move, a.start, std::nullopt});
  initial_ = encode(init);
}

template <class Node>
std::vector<CarryEdge> BasicMultiArm<Node>::carry_edges() const {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (unsigned k = 0; k < K_; ++k)
    for (std::uint32_t u = 0; u + 1 < adj_begin_[k].size(); ++u)
      for (std::uint32_t j = adj_begin_[k][u]; j < adj_begin_[k][u + 1]; ++j) pairs.emplace_back(u, adj_[k][j]);
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<CarryEdge> out;
  for (const auto& [u, v] : pairs) out.push_back({u, v, initial_weight(Rule::HoldHold)});
  return out;
}

template <class Node>
std::vector<CarryEdge> BasicMultiArm<Node>::move_edges() const {
  std::vector<CarryEdge> out = carry_edges();
  for (auto& e : out) e.weight = initial_weight(Rule::MoveMove);
  return out;
}

template <class Node>
Step BasicMultiArm<Node>::decode(const node_type& n) const {
  Step s;
  for (std::uint32_t i = 0; i < pack_.num_objects; ++i) s.objects.push_back(object_location(n, i));
  for (unsigned k = 0; k < K_; ++k) s.arms.push_back(ArmStep{action(n, k), ee(n, k), holding(n, k)});
  s.action = s.arms[0].action;
  s.ee = s.arms[0].ee;
  s.holding = s.arms[0].holding;
  return s;
}

template <class Node>
typename BasicMultiArm<Node>::node_type BasicMultiArm<Node>::encode(const Step& s) const {
  node_type n{};
  for (std::uint32_t i = 0; i < pack_.num_objects; ++i) {
    std::uint32_t code = s.objects[i];
    if (code == kGripper) {
      code = L_;   // no arm named it: the first (a well-formed step always does)
      for (unsigned k = 0; k < K_ && k < s.arms.size(); ++k)
        if (s.arms[k].holding == i) code = L_ + k;
    }
    n = pack_.set_pos(n, i, code);
  }
  for (unsigned k = 0; k < K_ && k < s.arms.size(); ++k) {
    n = pack_.arm_ee[k].set(n, s.arms[k].ee);
    n = pack_.arm_held[k].set(n, s.arms[k].holding ? *s.arms[k].holding + 1 : 0);
    n = pack_.arm_action[k].set(n, static_cast<std::uint64_t>(s.arms[k].action));
  }
  return n;
}

template <class Node>
std::vector<Step> BasicMultiArm<Node>::explain(const std::vector<node_type>& path) const {
  std::vector<Step> out;
  out.reserve(path.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    Step s = decode(path[i]);
    if (i > 0) {
      // The acting arm; of a handoff's two, the receiver (now in HOLD).
      unsigned k = acting_arm(path[i - 1], path[i]).value_or(0);
      for (unsigned t = k + 1; t < K_; ++t)
        if (action(path[i - 1], t) != action(path[i], t) && action(path[i], t) == Action::Hold) k = t;
      s.arm = k;
      s.action = s.arms[k].action;
      s.ee = s.arms[k].ee;
      s.holding = s.arms[k].holding;
    }
    out.push_back(std::move(s));
  }
  return out;
}

template class BasicMultiArm<NodeWords<1>>;
template class BasicMultiArm<NodeWords<2>>;
template class BasicMultiArm<NodeWords<3>>;
template class BasicMultiArm<NodeWords<4>>;
template class BasicMultiArm<NodeWords<8>>;
template class BasicMultiArm<NodeWords<16>>;

}  // namespace ltlmp::abstraction
