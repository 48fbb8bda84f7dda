#pragma once
// Task planning on the product: search for a guide (thesis Sec. 3.3.3) with a
// chosen strategy, and turn it into explicit manipulation steps annotated
// with DFA states (contracts §5).

#include <chrono>
#include <cstdint>
#include <string_view>
#include <vector>

#include <ltlmp/abstraction/abstraction.hpp>
#include <ltlmp/product/heuristic.hpp>
#include <ltlmp/product/product.hpp>
#include <ltlmp/search/best_first.hpp>

namespace ltlmp::product {

// Anytime: restarting weighted A* (w = 5, 3, 2, 1.5, then 1, as Fast
// Downward's LAMA configuration does), keeping the best guide; its last round
// is A*, so when it finishes the guide is optimal.
enum class Strategy : std::uint8_t { Dijkstra, AStar, WeightedAStar, Greedy, Anytime };
std::string_view to_string(Strategy s) noexcept;

struct GuideStep {
  abstraction::Step step;
  automaton::State dfa_state = 0;
};

template <class S>
struct Guide {
  search::Status status = search::Status::Infeasible;
  std::vector<S> states;            // product states, initial first
  std::vector<GuideStep> steps;     // explicit manipulation steps
  double cost = 0;                  // under the weights in force
  double initial_cost = 0;          // under the thesis' initial weights, of the explicit steps
  search::Stats stats;
  explicit operator bool() const noexcept { return status == search::Status::Solved; }
};

// Cost of explicit steps under the initial weights: one per MOVE->MOVE and
// HOLD->HOLD edge.
inline double initial_cost(const std::vector<GuideStep>& steps) {
  double c = 0;
  for (std::size_t i = 1; i < steps.size(); ++i) {
    const auto a = steps[i - 1].step.action, b = steps[i].step.action;
    if (a == b && (a == abstraction::Action::Move || a == abstraction::Action::Hold)) c += 1;
  }
  return c;
}

// Explicit steps of a product path, with the DFA state after each step
// (replayed: a letter is read only when the labelling changes).
template <abstraction::Abstraction A>
std::vector<GuideStep> explain(const Product<A>& p, const std::vector<typename Product<A>::state_type>& path) {
  std::vector<typename A::node_type> nodes;
  for (auto s : path) nodes.push_back(p.node(s));
  std::vector<GuideStep> out;
  const auto& dfa = p.dfa();
  const auto L = p.abstraction().num_locations();
  auto letter = [&](const abstraction::Step& st) {
    Letter l = 0;
    for (std::uint32_t i = 0; i < st.objects.size(); ++i)
      if (st.objects[i] < L) l |= p.mask(i, st.objects[i]);
    return l;
  };
  Letter last = 0;
  automaton::State q = dfa.initial();
  for (auto& st : p.abstraction().explain(nodes)) {
    const Letter l = letter(st);
    if (out.empty() || l != last) q = dfa.step(q, l);
    last = l;
    out.push_back({std::move(st), q});
  }
  return out;
}

// `visitor` receives the search's hooks (search::NullVisitor by default),
// e.g. for progress reports.
template <abstraction::Abstraction A, class Visitor = search::NullVisitor>
Guide<typename Product<A>::state_type> find_guide(const Product<A>& p, Strategy strategy, double weight = 2.0,
                                                  const search::StopCondition& stop = {}, Visitor&& visitor = {}) {
  using S = typename Product<A>::state_type;
  search::Result<S> r;
  switch (strategy) {
    case Strategy::Dijkstra:
      r = search::best_first(p, search::ZeroHeuristic{}, search::Dijkstra{}, stop, visitor);
      break;
    case Strategy::AStar:
      r = search::best_first(p, CarryHeuristic<A>(p), search::AStar{}, stop, visitor);
      break;
    case Strategy::WeightedAStar:
      r = search::best_first(p, CarryHeuristic<A>(p, true), search::WeightedAStar{weight}, stop, visitor);
      break;
    case Strategy::Greedy:
      r = search::best_first(p, CarryHeuristic<A>(p, true), search::Greedy{}, stop, visitor);
      break;
    case Strategy::Anytime: {
      const auto t0 = std::chrono::steady_clock::now();
      search::Stats total;
      bool stopped = false;
      for (double w : {5.0, 3.0, 2.0, 1.5, 1.0}) {
        search::StopCondition left = stop;
        left.time_limit_s -= std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        auto ri = w == 1.0 ? search::best_first(p, CarryHeuristic<A>(p), search::AStar{}, left, visitor)
                           : search::best_first(p, CarryHeuristic<A>(p, true), search::WeightedAStar{w}, left, visitor);
        total.expanded += ri.stats.expanded;
        total.generated += ri.stats.generated;
        total.reopened += ri.stats.reopened;
        if (ri.stats.stored >= total.stored) {
          total.stored = ri.stats.stored;
          total.bytes_per_node = ri.stats.bytes_per_node;
        }
        if (ri.status == search::Status::Stopped) { stopped = true; break; }
        if (ri.status == search::Status::Infeasible) { r = std::move(ri); break; }
        if (!r || ri.cost < r.cost) r = std::move(ri);
      }
      if (stopped && !r) r.status = search::Status::Stopped;
      total.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      r.stats = total;
      break;
    }
  }
  Guide<S> g;
  g.status = r.status;
  g.stats = r.stats;
  if (r) {
    g.cost = r.cost;
    g.states = std::move(r.path);
    g.steps = explain(p, g.states);
    g.initial_cost = initial_cost(g.steps);
  }
  return g;
}

inline std::string_view to_string(Strategy s) noexcept {
  switch (s) {
    case Strategy::Dijkstra: return "dijkstra";
    case Strategy::AStar: return "astar";
    case Strategy::WeightedAStar: return "wastar";
    case Strategy::Greedy: return "greedy";
    case Strategy::Anytime: return "anytime";
  }
  return "?";
}

}  // namespace ltlmp::product
