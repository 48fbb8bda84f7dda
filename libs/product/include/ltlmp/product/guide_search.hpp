#pragma once
// find_guide(): the strategies of guide.hpp on the product, or on its
// quotient by the task's symmetries (reduced.hpp), with the path turned back
// into product states and explicit steps. Included by the library's
// instantiations (src/guide_*.cpp) and by code that plans on an abstraction
// of its own.

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

#include <ltlmp/bgl/search.hpp>
#include <ltlmp/product/guide.hpp>
#include <ltlmp/product/heuristic.hpp>
#include <ltlmp/product/makespan.hpp>
#include <ltlmp/product/schedule.hpp>
#include <ltlmp/product/mandatory_heuristic.hpp>
#include <ltlmp/product/reduced.hpp>
#include <ltlmp/product/rollout_heuristic.hpp>
#include <ltlmp/product/symmetry.hpp>
#include <ltlmp/product/tidy.hpp>
#include <ltlmp/search/best_first.hpp>
#include <ltlmp/search/greedy_search.hpp>
#include <ltlmp/search/heuristic_ref.hpp>

namespace ltlmp::product {

namespace detail {
inline void add_stats(search::Stats& total, const search::Stats& r) {
  total.expanded += r.expanded;
  total.generated += r.generated;
  total.reopened += r.reopened;
  total.evaluated += r.evaluated;
  total.peak_bytes = std::max(total.peak_bytes, r.peak_bytes);
  if (r.stored >= total.stored) {
    total.stored = r.stored;
    total.bytes_per_node = r.bytes_per_node;
  }
}
}  // namespace detail

// Anytime search (LAMA's schedule): greedy search with the rollout
// heuristic for a first guide, then restarting weighted A* rounds (w = 5, 3,
// 2, 1.5) with the admissible carry heuristic, each pruned to states from
// which that heuristic still allows a cheaper guide, and last A* within the
// same bound, whose end proves the best guide optimal. A weighted round that
// runs dry goes straight to A*. The rounds use the cheap admissible
// heuristic rather than the rollout: a round that finds nothing explores
// everything under the bound, and that is where the cost of each evaluation
// tells. Under a budget it returns the best guide found so far. On an
// on-the-fly automaton both heuristics are the mandatory-proposition bound
// and the last round reopens closed states (mandatory_heuristic.hpp).
template <class S, class Graph, class First, class Bound, class Final, class Visitor>
search::Result<S> anytime(const Graph& graph, First&& first, const Bound& bound, Final final_priority,
                          const GuideOptions& o, Visitor& visitor, bool& optimal) {
  const auto t0 = std::chrono::steady_clock::now();
  double improve_end = std::numeric_limits<double>::infinity();  // s after t0
  auto left = [&] {
    search::StopCondition s = o.stop;
    const double now = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    s.time_limit_s = std::min(s.time_limit_s - now, improve_end - now);
    return s;
  };
  search::Result<S> r = search::greedy_search(graph, first, o.stop, visitor);
  if (!r) return r;
  improve_end = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() + o.improve_time_s;
  search::Stats total = r.stats;
  auto cheaper = [&](const S& t, double g) { return g + bound(t) >= r.cost - 1e-9; };
  bool stopped = false;
  for (double w : {5.0, 3.0, 2.0, 1.5}) {
    auto ri = search::best_first(graph, bound, search::WeightedAStar{w}, left(), visitor, cheaper);
    detail::add_stats(total, ri.stats);
    if (ri.status == search::Status::Stopped) { stopped = true; total.stop_reason = ri.stats.stop_reason; break; }
    // A round that runs dry found no cheaper guide where it looked: A*
    // decides whether one exists.
    if (!ri) break;
    if (ri.cost < r.cost) r = std::move(ri);
  }
  if (!stopped) {
    auto ri = search::best_first(graph, bound, final_priority, left(), visitor, cheaper);
    detail::add_stats(total, ri.stats);
    if (ri.status == search::Status::Stopped) {
      total.stop_reason = ri.stats.stop_reason;
    } else {
      optimal = true;   // A* within the bound: a cheaper guide, or none exists
      if (ri && ri.cost < r.cost) r = std::move(ri);
    }
  }
  total.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.status = search::Status::Solved;
  r.stats = total;
  return r;
}

// GuideOptions::heuristic on product states: decodes each state through the
// abstraction concept into a NodeView (one buffer, reused).
template <abstraction::Abstraction A>
class CallerHeuristic {
 public:
  CallerHeuristic(const Product<A>& p, const NodeHeuristic& f) : p_(p), f_(f), objects_(p.abstraction().num_objects()) {}
  double operator()(const typename Product<A>::state_type& s) const {
    const auto& a = p_.abstraction();
    const auto n = p_.node(s);
    for (std::uint32_t i = 0; i < objects_.size(); ++i) objects_[i] = a.object_location(n, i);
    return f_(NodeView{objects_, a.ee(n, 0), a.holding(n, 0), p_.dfa_state(s)});   // the first arm's
  }

 private:
  const Product<A>& p_;
  const NodeHeuristic& f_;
  mutable std::vector<std::uint32_t> objects_;
};

namespace detail {

// The heuristics each strategy uses on the product (for the sum of
// actions), handed to a callback so that the callers need not name their
// types. An on-the-fly automaton has no whole DFA for the carry and rollout
// heuristics to chain over: every informed strategy uses the
// mandatory-proposition bound there.
template <abstraction::Abstraction A>
struct SumHeuristics {
  const Product<A>& p;
  bool lazy;

  // A*'s bound and the anytime rounds': carry, blocking, approach and
  // capacity terms. The capacity term is admissible but not consistent, so
  // A* reopens (without it, reopening never happens: the same search).
  template <class F>
  auto admissible(F&& f) const {
    if (lazy) return f(MandatoryHeuristic<A>(p));
    return f(CarryHeuristic<A>(p, true, true, true));
  }
  // Weighted A* and bgl-astar: the consistent bound. With the capacity
  // term's larger (and inconsistent) values, w = 2 settles for worse guides
  // (scale 6/12: 17 instead of the optimum 15).
  template <class F>
  auto consistent(F&& f) const {
    if (lazy) return f(MandatoryHeuristic<A>(p));
    return f(CarryHeuristic<A>(p, true));
  }
  // Greedy search's. The rollout heuristic simulates one arm's deliveries:
  // with several arms the satisficing searches use the carry heuristic.
  template <class F>
  auto greedy(F&& f) const {
    if (lazy) return f(MandatoryHeuristic<A>(p));
    if constexpr (abstraction::is_multi_arm_v<A>) return f(CarryHeuristic<A>(p));
    else return f(RolloutHeuristic<A>(p));
  }
  // Anytime's: f(first guide's heuristic, the rounds' bound).
  template <class F>
  auto anytime(F&& f) const {
    if (lazy) {
      const MandatoryHeuristic<A> h(p);
      return f(h, h);
    }
    if constexpr (abstraction::is_multi_arm_v<A>) return f(CarryHeuristic<A>(p, true, true, true), CarryHeuristic<A>(p, true, true, true));
    else return f(RolloutHeuristic<A>(p), CarryHeuristic<A>(p, true, true, true));
  }
  template <class F>
  auto caller(const NodeHeuristic& h, F&& f) const {
    return f(CallerHeuristic<A>(p, h));
  }
};

// The same for the makespan graph: each bound on the sum of actions turned
// into one on the makespan (MakespanBound).
template <abstraction::Abstraction A>
struct MakespanHeuristics {
  const MakespanGraph<A>& g;
  SumHeuristics<A> sum;
  const CarryHeuristic<A>* chains = nullptr;   // one object's carries (explicit DFA)

  template <class H>
  MakespanBound<A, const H&> bound(const H& h) const { return MakespanBound<A, const H&>(g, h, chains); }
  template <class F>
  auto admissible(F&& f) const { return sum.admissible([&](const auto& h) { return f(bound(h)); }); }
  template <class F>
  auto consistent(F&& f) const { return sum.consistent([&](const auto& h) { return f(bound(h)); }); }
  template <class F>
  auto greedy(F&& f) const { return sum.greedy([&](const auto& h) { return f(bound(h)); }); }
  template <class F>
  auto anytime(F&& f) const {
    return sum.anytime([&](const auto& first, const auto& b) { return f(bound(first), bound(b)); });
  }
  template <class F>
  auto caller(const NodeHeuristic& h, F&& f) const {
    return sum.caller(h, [&](const auto& c) { return f(bound(c)); });
  }
};

// GuideOptions' strategy on `graph` (the reduced product, or the makespan
// graph on it) with the heuristics of `hs`; `optimal` says whether the
// result is proven optimal.
template <class S, class Graph, class Hs, class Visitor>
search::Result<S> run_strategy(const Graph& graph, const Hs& hs, const GuideOptions& o, Visitor& visitor,
                               bool& optimal) {
  // Each heuristic reaches the engines through a HeuristicRef: one
  // instantiation of each engine per graph and priority, not per heuristic.
  using Ref = search::HeuristicRef<typename Graph::state_type>;
  auto astar = [&](const search::StopCondition& stop) {
    return hs.admissible([&](const auto& h) { return search::best_first(graph, Ref(h), search::AStarReopening{}, stop, visitor); });
  };
  auto run_anytime = [&](const GuideOptions& go) {
    return hs.anytime([&](const auto& first, const auto& bound) {
      return anytime<S>(graph, Ref(first), Ref(bound), search::AStarReopening{}, go, visitor, optimal);
    });
  };
  if (o.heuristic) {
    if (o.strategy == Strategy::AStar) {
      optimal = o.heuristic_admissible;
      return hs.caller(o.heuristic, [&](const auto& h) {
        return search::best_first(graph, Ref(h), search::AStarReopening{}, o.stop, visitor);
      });
    }
    if (o.strategy == Strategy::Greedy)
      return hs.caller(o.heuristic, [&](const auto& h) { return search::greedy_search(graph, Ref(h), o.stop, visitor); });
    throw std::invalid_argument("a heuristic of the caller's is used by the astar and greedy searches, not by " +
                                std::string(to_string(o.strategy)));
  }
  search::Result<S> r;
  switch (o.strategy) {
    case Strategy::Dijkstra:
      optimal = true;
      return search::best_first(graph, search::ZeroHeuristic{}, search::Dijkstra{}, o.stop, visitor);
    case Strategy::AStar:
      optimal = true;
      return astar(o.stop);
    case Strategy::WeightedAStar:
      return hs.consistent([&](const auto& h) {
        return search::best_first(graph, Ref(h), search::WeightedAStar{o.weight}, o.stop, visitor);
      });
    case Strategy::Greedy:
      return hs.greedy([&](const auto& h) { return search::greedy_search(graph, Ref(h), o.stop, visitor); });
    case Strategy::Anytime:
      return run_anytime(o);
    case Strategy::Auto: {
      // A* for a moment: small scenes (every thesis instance) get the
      // optimum at once, and the synergistic loop its best guides. A scene
      // where that is not enough goes to the anytime schedule, whose greedy
      // first guide comes fast on any scene, for the rest of the budget.
      search::StopCondition first = o.stop;
      first.time_limit_s = std::min(first.time_limit_s, o.auto_astar_time_s);
      r = astar(first);
      const bool out_of_moment = r.status == search::Status::Stopped && r.stats.stop_reason == search::StopReason::Time &&
                                 o.stop.time_limit_s > o.auto_astar_time_s;
      if (!out_of_moment) {
        optimal = r.status != search::Status::Stopped;
        return r;
      }
      const search::Stats tried = r.stats;
      GuideOptions rest = o;
      rest.stop.time_limit_s -= tried.time_s;
      r = run_anytime(rest);
      detail::add_stats(r.stats, tried);
      r.stats.time_s += tried.time_s;
      return r;
    }
    case Strategy::BglDijkstra:
      optimal = true;
      return bgl::dijkstra(graph, o.stop, visitor);
    case Strategy::BglAStar:
      optimal = true;
      return hs.consistent([&](const auto& h) { return bgl::astar(graph, Ref(h), o.stop, visitor); });
  }
  return r;
}

}  // namespace detail

template <abstraction::Abstraction A>
Guide<typename Product<A>::state_type> find_guide(const Product<A>& p, const GuideOptions& o) {
  using S = typename Product<A>::state_type;
  const Symmetry<A> sym(p, o.symmetry);
  const ReducedProduct<A> graph(p, sym);
  search::ProgressVisitor visitor{&o.progress};
  bool optimal = false;
  // An on-the-fly automaton: the mandatory-proposition bound, and A*
  // reopens closed states (SumHeuristics).
  const detail::SumHeuristics<A> sum{p, p.dfa().on_the_fly()};
  p.clear_automaton_full();
  search::Result<S> r;
  if (o.cost == Cost::Makespan && !p.weights().all_initial())
    throw std::invalid_argument("the makespan is searched with the initial weights (a task-level cost)");
  // With one arm every move opens a round and the makespan is the sum of
  // actions (makespan.hpp): the one-arm abstractions search the product
  // itself, and only the multi-arm one instantiates the makespan graph.
  bool rounds = false;
  if constexpr (abstraction::is_multi_arm_v<A>) rounds = o.cost == Cost::Makespan;
  if (rounds) {
    const MakespanGraph<A> mg(p, sym);
    std::optional<CarryHeuristic<A>> chains;
    if (!sum.lazy) {
      chains.emplace(p, false, false, false);
      chains->enable_object_chains();
    }
    r = detail::run_strategy<S>(mg, detail::MakespanHeuristics<A>{mg, sum, chains ? &*chains : nullptr}, o, visitor,
                                optimal);
    if (r) r.path = mg.strip(r.path);
  } else {
    r = detail::run_strategy<S>(graph, sum, o, visitor, optimal);
  }
  // Successors dropped for want of room in the DFA-state field: what was
  // found may not be the best, and "no guide" is not a proof.
  if (p.automaton_full()) {
    optimal = false;
    if (r.status != search::Status::Solved) {
      r.status = search::Status::Stopped;
      r.stats.stop_reason = search::StopReason::Automaton;
    }
  }
  Guide<S> g;
  g.status = r.status;
  g.stats = r.stats;
  if (r) {
    double sum_cost = 0;
    g.states = graph.concretize(r.path, &sum_cost);
    if constexpr (abstraction::is_multi_arm_v<A>) {
      g.states = tidy_idle_grasps(p, std::move(g.states), sum_cost);
      g.states = tidy_parked_grasps(p, std::move(g.states), sum_cost);
    }
    g.cost = sum_cost;
    g.steps = explain(p, g.states);
    // With one arm the makespan is the sum of actions (every move opens a
    // round): the cost as it is.
    if (o.cost == Cost::Makespan && p.abstraction().num_arms() > 1) {
      // The guide's own makespan: the rounds' cost of its order is that
      // when the guide is optimal, and at least that otherwise (an order
      // the rounds pay for may still be scheduled tighter).
      std::vector<abstraction::Step> plain;
      plain.reserve(g.steps.size());
      for (const auto& st : g.steps) plain.push_back(st.step);
      const auto L = p.abstraction().num_locations();
      g.cost = schedule(plain, [&](const abstraction::Step& x) {
                 Letter l = 0;
                 for (std::uint32_t i = 0; i < x.objects.size(); ++i)
                   if (x.objects[i] < L) l |= p.mask(i, x.objects[i]);
                 return l;
               }).makespan;
    }
    g.initial_cost = initial_cost(g.steps);
    g.optimal = optimal;
  }
  return g;
}

}  // namespace ltlmp::product
