#pragma once
// Greedy best-first search in the manner of LAMA's (Richter & Westphal 2010)
// first iteration, on any ImplicitGraph with any heuristic:
//
//  - eager evaluation; the goal test on generation (any goal will do);
//  - two open lists ordered by (h, g, newest first): every new state goes
//    to the first; a *preferred* one also to the second. A successor t of s
//    is preferred when h(t) + c(s, t) <= h(s): the step continues the plan
//    the heuristic estimates (it costs what h says it saves), which is what
//    a preferred operator names in Fast Downward, read off the values
//    instead of the heuristic's internals;
//  - the lists alternate; reaching a new lowest h boosts the preferred list
//    for 1000 pops (Fast Downward's "boost");
//  - no reopening: a cheaper path to a state not yet expanded replaces its
//    parent, an expanded state keeps its own.
//
// No bound on the cost of what it returns (anytime search improves it).

#include <bit>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <boost/heap/d_ary_heap.hpp>

#include <ltlmp/search/best_first.hpp>
#include <ltlmp/search/graph.hpp>
#include <ltlmp/search/search_space.hpp>
#include <ltlmp/search/stop.hpp>

namespace ltlmp::search {

namespace detail {
struct GreedyEntry {
  double h, g;
  StateId id;
};
struct GreedyLater {   // boost heaps pop the greatest: "less" means "popped later"
  bool operator()(const GreedyEntry& a, const GreedyEntry& b) const noexcept {
    if (a.h != b.h) return a.h > b.h;
    if (a.g != b.g) return a.g > b.g;
    return a.id < b.id;
  }
};
using GreedyHeap = boost::heap::d_ary_heap<GreedyEntry, boost::heap::arity<4>, boost::heap::compare<GreedyLater>,
                                           boost::heap::mutable_<false>>;
}  // namespace detail

inline constexpr int kPreferredBoost = 1000;

template <ImplicitGraph G, class Heuristic, class Visitor = NullVisitor>
Result<typename G::state_type> greedy_search(const G& graph, Heuristic&& h, const StopCondition& stop = {},
                                             Visitor&& visitor = {}) {
  using S = typename G::state_type;
  Result<S> result;
  Budget budget(stop);
  SearchSpace<S> space;
  ChunkedArray<double> hval;   // by id
  detail::GreedyHeap open[2];  // 0: all states, 1: preferred ones
  auto extra_bytes = [&] {
    return hval.bytes() + (std::bit_ceil(open[0].size() + 1) + std::bit_ceil(open[1].size() + 1)) *
                              sizeof(detail::GreedyEntry) + heuristic_bytes(h) + graph_bytes(graph);
  };
  auto finish = [&](Status st, std::optional<StateId> goal, StopReason why = StopReason::None) {
    return detail::conclude(result, space, budget, extra_bytes(), st, goal, why);
  };
  auto evaluate = [&](const S& s) {
    ++result.stats.evaluated;
    return static_cast<double>(h(s));
  };

  const S init = graph.initial();
  space.insert(init, 0.0, SearchSpace<S>::kNoParent);
  if (graph.is_goal(init)) return finish(Status::Solved, StateId{0});
  const double h0 = evaluate(init);
  hval.push_back(h0);
  if (h0 == kInfinity) return finish(Status::Infeasible, std::nullopt);
  open[0].push({h0, 0.0, 0});
  double best_h = h0;
  int boost = 0;
  unsigned turn = 0;

  std::optional<StateId> goal_found;
  bool full = false;
  while (!open[0].empty() || !open[1].empty()) {
    unsigned which;
    if (open[1].empty()) which = 0;
    else if (open[0].empty() || boost > 0) which = 1;
    else which = (turn++ & 1);
    if (which == 1 && boost > 0) --boost;
    const detail::GreedyEntry e = open[which].top();
    open[which].pop();
    if (space.closed(e.id)) continue;
    space.close(e.id);
    const S s = space.state(e.id);
    const double gs = space.g(e.id);
    const double hs = hval[e.id];
    ++result.stats.expanded;
    if (auto why = budget.check(result.stats, space, extra_bytes)) return finish(Status::Stopped, std::nullopt, *why);
    visitor.examine(s, gs);
    graph.for_each_successor(s, [&](const S& t, double cost) {
      ++result.stats.generated;
      visitor.generate(s, t, cost);
      if (goal_found || full) return;
      const double ng = gs + cost;
      auto [id, fresh] = space.insert(t, ng, e.id);
      if (id == kNoState) { full = true; return; }
      if (!fresh) {
        if (!space.closed(id) && ng < space.g(id)) {
          space.relax(id, ng, e.id);
          ++result.stats.reopened;
        }
        return;
      }
      if (graph.is_goal(t)) { goal_found = id; return; }
      const double ht = evaluate(t);
      hval.push_back(ht);
      if (ht == kInfinity) { space.close(id); return; }   // dead end
      open[0].push({ht, ng, id});
      if (ht + cost <= hs + 1e-9) open[1].push({ht, ng, id});
      if (ht < best_h) {
        best_h = ht;
        boost = kPreferredBoost;
      }
    });
    if (goal_found) return finish(Status::Solved, *goal_found);
    if (full) return finish(Status::Stopped, std::nullopt, StopReason::Registry);
  }
  return finish(Status::Infeasible, std::nullopt);
}

}  // namespace ltlmp::search
