#include <ltlmp/abstraction/manipulation.hpp>

namespace ltlmp::abstraction {

template <class Node>
BasicManipulation<Node>::BasicManipulation(const scene::Scenario& s) : Base(s, kActionBits) {
  adj_begin_.push_back(0);
  for (const auto& nbrs : s.adjacency()) {
    adj_.insert(adj_.end(), nbrs.begin(), nbrs.end());
    adj_begin_.push_back(static_cast<std::uint32_t>(adj_.size()));
  }
  Step init;
  init.action = Action::Move;
  init.ee = s.robot_start();
  for (const auto& o : s.objects()) init.objects.push_back(o.at);
  this->initial_ = encode(init);
}

template <class Node>
std::vector<CarryEdge> BasicManipulation<Node>::carry_edges() const {
  std::vector<CarryEdge> out;
  for (std::uint32_t u = 0; u + 1 < adj_begin_.size(); ++u)
    for (std::uint32_t k = adj_begin_[u]; k < adj_begin_[u + 1]; ++k)
      out.push_back({u, adj_[k], initial_weight(Rule::HoldHold)});
  return out;
}

template <class Node>
std::vector<CarryEdge> BasicManipulation<Node>::move_edges() const {
  std::vector<CarryEdge> out = carry_edges();
  for (auto& e : out) e.weight = initial_weight(Rule::MoveMove);
  return out;
}

template <class Node>
Step BasicManipulation<Node>::decode(const node_type& n) const {
  Step s;
  s.action = action(n);
  s.ee = this->ee(n);
  s.holding = this->holding(n);
  for (std::uint32_t i = 0; i < pack_.num_objects; ++i) s.objects.push_back(this->object_location(n, i));
  return s;
}

template <class Node>
typename BasicManipulation<Node>::node_type BasicManipulation<Node>::encode(const Step& s) const {
  node_type n{};
  for (std::uint32_t i = 0; i < pack_.num_objects; ++i)
    n = pack_.set_pos(n, i, s.objects[i] == kGripper ? gripper_code_ : s.objects[i]);
  n = pack_.ee.set(n, s.ee);
  n = pack_.held.set(n, s.holding ? *s.holding + 1 : 0);
  return pack_.action.set(n, static_cast<std::uint64_t>(s.action));
}

template <class Node>
std::vector<Step> BasicManipulation<Node>::explain(const std::vector<node_type>& path) const {
  std::vector<Step> out;
  out.reserve(path.size());
  for (const node_type& n : path) out.push_back(decode(n));
  return out;
}

template class BasicManipulation<NodeWords<1>>;
template class BasicManipulation<NodeWords<2>>;
template class BasicManipulation<NodeWords<3>>;
template class BasicManipulation<NodeWords<4>>;
template class BasicManipulation<NodeWords<8>>;
template class BasicManipulation<NodeWords<16>>;

}  // namespace ltlmp::abstraction
