#include <ltlmp/abstraction/naive.hpp>

namespace ltlmp::abstraction {

template <class Node>
BasicNaive<Node>::BasicNaive(const scene::Scenario& s) : Base(s, kActionBits) {
  node_type n{};
  for (std::uint32_t i = 0; i < s.num_objects(); ++i) n = pack_.set_pos(n, i, s.objects()[i].at);
  this->initial_ = pack_.ee.set(n, s.robot_start());
}

template <class Node>
std::vector<CarryEdge> BasicNaive<Node>::carry_edges() const {
  std::vector<CarryEdge> out;
  for (std::uint32_t u = 0; u < this->scene_->num_nodes(); ++u)
    for (std::uint32_t l = 0; l < num_locations_; ++l)
      if (l != u) out.push_back({u, l, initial_weight(Rule::NaiveCarry)});
  return out;
}

template <class Node>
std::vector<CarryEdge> BasicNaive<Node>::move_edges() const {
  std::vector<CarryEdge> out = carry_edges();
  for (auto& e : out) e.weight = initial_weight(Rule::NaiveMove);
  return out;
}

template <class Node>
std::vector<Step> BasicNaive<Node>::explain(const std::vector<node_type>& path) const {
  std::vector<Step> out;
  if (path.empty()) return out;
  const auto& scene = *this->scene_;
  auto objects_of = [&](const node_type& n) {
    std::vector<std::uint32_t> v;
    for (std::uint32_t i = 0; i < pack_.num_objects; ++i) v.push_back(this->object_location(n, i));
    return v;
  };
  out.push_back(Step{Action::Move, this->ee(path[0]), std::nullopt, objects_of(path[0]), 0, {}});
  for (std::size_t k = 1; k < path.size(); ++k) {
    const node_type& a = path[k - 1];
    const node_type& b = path[k];
    Step cur = out.back();
    if (this->ee(a) != this->ee(b)) {   // move or carry through the location graph
      std::vector<std::uint32_t> route = scene.shortest_path(this->ee(a), this->ee(b));
      if (route.empty()) route = {this->ee(a), this->ee(b)};
      for (std::size_t j = 1; j < route.size(); ++j) {
        cur.ee = route[j];
        out.push_back(cur);
      }
    } else if (!this->holding(a) && this->holding(b)) {   // grasp: MOVE -> GRASP -> HOLD
      cur.action = Action::Grasp;
      out.push_back(cur);
      cur.action = Action::Hold;
      cur.holding = this->holding(b);
      cur.objects = objects_of(b);
      out.push_back(cur);
    } else if (this->holding(a) && !this->holding(b)) {   // place: HOLD -> PLACE -> MOVE
      cur.action = Action::Place;
      out.push_back(cur);
      cur.action = Action::Move;
      cur.holding.reset();
      cur.objects = objects_of(b);
      out.push_back(cur);
    }
  }
  return out;
}

template class BasicNaive<NodeWords<1>>;
template class BasicNaive<NodeWords<2>>;
template class BasicNaive<NodeWords<3>>;
template class BasicNaive<NodeWords<4>>;
template class BasicNaive<NodeWords<8>>;
template class BasicNaive<NodeWords<16>>;

}  // namespace ltlmp::abstraction
