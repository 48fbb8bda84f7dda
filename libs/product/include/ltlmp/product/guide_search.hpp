#pragma once
// find_guide(): the strategies of guide.hpp on the product, or on its
// quotient by the task's symmetries (reduced.hpp), with the path turned back
// into product states and explicit steps. Included by the library's
// instantiations (src/guide_*.cpp) and by code that plans on an abstraction
// of its own.

#include <algorithm>
#include <chrono>

#include <ltlmp/product/guide.hpp>
#include <ltlmp/product/heuristic.hpp>
#include <ltlmp/product/reduced.hpp>
#include <ltlmp/product/symmetry.hpp>
#include <ltlmp/search/best_first.hpp>

namespace ltlmp::product {

template <abstraction::Abstraction A>
Guide<typename Product<A>::state_type> find_guide(const Product<A>& p, const GuideOptions& o) {
  using S = typename Product<A>::state_type;
  const Symmetry<A> sym(p, o.symmetry);
  const ReducedProduct<A> graph(p, sym);
  search::ProgressVisitor visitor{&o.progress};
  search::Result<S> r;
  bool optimal = false;
  switch (o.strategy) {
    case Strategy::Dijkstra:
      r = search::best_first(graph, search::ZeroHeuristic{}, search::Dijkstra{}, o.stop, visitor);
      optimal = true;
      break;
    case Strategy::AStar:
      r = search::best_first(graph, CarryHeuristic<A>(p), search::AStar{}, o.stop, visitor);
      optimal = true;
      break;
    case Strategy::WeightedAStar:
      r = search::best_first(graph, CarryHeuristic<A>(p, true), search::WeightedAStar{o.weight}, o.stop, visitor);
      break;
    case Strategy::Greedy:
      r = search::best_first(graph, CarryHeuristic<A>(p, true), search::Greedy{}, o.stop, visitor);
      break;
    case Strategy::Anytime: {
      const auto t0 = std::chrono::steady_clock::now();
      search::Stats total;
      bool stopped = false;
      for (double w : {5.0, 3.0, 2.0, 1.5, 1.0}) {
        search::StopCondition left = o.stop;
        left.time_limit_s -= std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        auto ri = w == 1.0 ? search::best_first(graph, CarryHeuristic<A>(p), search::AStar{}, left, visitor)
                           : search::best_first(graph, CarryHeuristic<A>(p, true), search::WeightedAStar{w}, left,
                                                visitor);
        total.expanded += ri.stats.expanded;
        total.generated += ri.stats.generated;
        total.reopened += ri.stats.reopened;
        total.evaluated += ri.stats.evaluated;
        total.peak_bytes = std::max(total.peak_bytes, ri.stats.peak_bytes);
        if (ri.stats.stored >= total.stored) {
          total.stored = ri.stats.stored;
          total.bytes_per_node = ri.stats.bytes_per_node;
        }
        if (ri.status == search::Status::Stopped) { stopped = true; total.stop_reason = ri.stats.stop_reason; break; }
        if (ri.status == search::Status::Infeasible) { r = std::move(ri); break; }
        if (w == 1.0) optimal = true;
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
    g.states = graph.concretize(r.path, &g.cost);
    g.steps = explain(p, g.states);
    g.initial_cost = initial_cost(g.steps);
    g.optimal = optimal;
  }
  return g;
}

}  // namespace ltlmp::product
