#include <ltlmp/abstraction/naive.hpp>

namespace ltlmp::abstraction {

Naive::Naive(const scene::Scenario& s)
    : PackedPlacements(s, /*action_bits=*/0) {
  node_type n = 0;
  for (std::uint32_t i = 0; i < s.num_objects(); ++i) n = pack_.set_pos(n, i, s.objects()[i].at);
  initial_ = pack_.ee.set(n, s.robot_start());
}

std::vector<CarryEdge> Naive::carry_edges() const {
  std::vector<CarryEdge> out;
  for (std::uint32_t u = 0; u < scene_->num_nodes(); ++u)
    for (std::uint32_t l = 0; l < num_locations_; ++l)
      if (l != u) out.push_back({u, l, initial_weight(Rule::NaiveCarry)});
  return out;
}

std::vector<Step> Naive::explain(const std::vector<node_type>& path) const {
  std::vector<Step> out;
  if (path.empty()) return out;
  auto objects_of = [&](node_type n) {
    std::vector<std::uint32_t> v;
    for (std::uint32_t i = 0; i < pack_.num_objects; ++i) v.push_back(object_location(n, i));
    return v;
  };
  out.push_back(Step{Action::Move, ee(path[0]), std::nullopt, objects_of(path[0])});
  for (std::size_t k = 1; k < path.size(); ++k) {
    const node_type a = path[k - 1], b = path[k];
    Step cur = out.back();
    if (ee(a) != ee(b)) {   // move or carry through the location graph
      std::vector<std::uint32_t> route = scene_->shortest_path(ee(a), ee(b));
      if (route.empty()) route = {ee(a), ee(b)};
      for (std::size_t j = 1; j < route.size(); ++j) {
        cur.ee = route[j];
        out.push_back(cur);
      }
    } else if (!holding(a) && holding(b)) {   // grasp: MOVE -> GRASP -> HOLD
      cur.action = Action::Grasp;
      out.push_back(cur);
      cur.action = Action::Hold;
      cur.holding = holding(b);
      cur.objects = objects_of(b);
      out.push_back(cur);
    } else if (holding(a) && !holding(b)) {   // place: HOLD -> PLACE -> MOVE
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

}  // namespace ltlmp::abstraction
