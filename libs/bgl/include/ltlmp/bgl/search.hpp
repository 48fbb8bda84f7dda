#pragma once
// Boost.Graph's A* and Dijkstra on an ImplicitGraph, through
// ImplicitGraphView, with associative property maps (hash maps keyed by the
// packed state) and the same results, statistics and budgets as
// search::best_first: the searches `--search bgl-astar` and `bgl-dijkstra`
// run. A visitor stops the search at the first goal it examines (BGL's way
// out of its loops is an exception, caught here) and when a budget is
// reached. BGL's algorithms need a vertex index for their heap: ids are
// handed out on first sight by a search::StateRegistry.
//
// These exist to compare with, and to show that the graph concept fits
// BGL: search::best_first is faster and leaner (docs/results.md).

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include <boost/graph/astar_search.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <ltlmp/bgl/implicit_graph.hpp>
#include <ltlmp/search/best_first.hpp>
#include <ltlmp/search/search_space.hpp>
#include <ltlmp/search/state_registry.hpp>
#include <ltlmp/search/stop.hpp>

namespace ltlmp::bgl {

// A read-write property map over a hash map with a value for keys never put
// (infinity for distances, white for colours), shared by its copies.
template <class K, class V>
class DefaultMap {
 public:
  using Map = std::unordered_map<K, V, StateHash>;
  explicit DefaultMap(V fallback) : map_(std::make_shared<Map>()), fallback_(fallback) {}
  friend V get(const DefaultMap& m, const K& k) {
    auto it = m.map_->find(k);
    return it == m.map_->end() ? m.fallback_ : it->second;
  }
  friend void put(const DefaultMap& m, const K& k, const V& v) { (*m.map_)[k] = v; }
  const Map& map() const noexcept { return *map_; }
  // Heap bytes of the map: its nodes (key, value, link, cached hash) and buckets.
  std::size_t bytes() const noexcept {
    return map_->size() * (sizeof(std::pair<const K, V>) + 2 * sizeof(void*)) + map_->bucket_count() * sizeof(void*);
  }

 private:
  std::shared_ptr<Map> map_;
  V fallback_;
};

// Dense ids on first sight: BGL's heaps index their position arrays by it.
template <class S>
class IndexMap {
 public:
  IndexMap() : reg_(std::make_shared<search::StateRegistry<S>>()) {}
  friend std::size_t get(const IndexMap& m, const S& s) { return m.reg_->insert(s).first; }
  std::size_t bytes() const noexcept { return reg_->bytes(); }
  std::size_t size() const noexcept { return reg_->size(); }

 private:
  std::shared_ptr<search::StateRegistry<S>> reg_;
};

}  // namespace ltlmp::bgl

namespace boost {
template <class K, class V>
struct property_traits<ltlmp::bgl::DefaultMap<K, V>> {
  using key_type = K;
  using value_type = V;
  using reference = V;
  using category = read_write_property_map_tag;
};
template <class S>
struct property_traits<ltlmp::bgl::IndexMap<S>> {
  using key_type = S;
  using value_type = std::size_t;
  using reference = std::size_t;
  using category = readable_property_map_tag;
};
}  // namespace boost

namespace ltlmp::bgl {

namespace detail {

struct Found {};   // thrown by the visitor at the first goal
struct Stopped {
  search::StopReason why;
};

// What every run keeps: the maps, the counters, the budget.
template <class G>
struct Run {
  using View = ImplicitGraphView<G>;
  using S = typename View::state_type;
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  explicit Run(const G& g, const search::StopCondition& stop) : view(g), budget(stop) {}
  View view;
  DefaultMap<S, double> dist{kInf}, cost{kInf};
  DefaultMap<S, S> pred{S{}};
  DefaultMap<S, boost::default_color_type> color{boost::white_color};
  IndexMap<S> index;
  search::Budget budget;
  search::Stats stats;
  std::optional<S> goal;

  // What Budget::check measures.
  std::size_t size() const noexcept { return dist.map().size(); }
  std::size_t bytes() const noexcept {
    return dist.bytes() + cost.bytes() + pred.bytes() + color.bytes() + index.bytes() +
           index.size() * sizeof(std::size_t);   // BGL's index-in-heap vector
  }
  std::size_t growth_bytes() const noexcept { return index.bytes(); }

  // The visitor's work on every examined vertex: goal test, budgets.
  template <class Visitor>
  void examine(const S& u, Visitor& user) {
    if (view.graph().is_goal(u)) {
      goal = u;
      throw Found{};
    }
    ++stats.expanded;
    stats.generated = view.generated;
    if (auto why = budget.check(stats, *this, [] { return 0; })) throw Stopped{*why};
    user.examine(u, get(dist, u));
  }

  // Runs a BGL algorithm; the visitor's exceptions say how it ended.
  template <class F>
  search::Result<S> guarded(const S& start, F&& algorithm) {
    try {
      algorithm();
    } catch (const Found&) {
      return finish(start, search::Status::Solved);
    } catch (const Stopped& e) {
      return finish(start, search::Status::Stopped, e.why);
    }
    return finish(start, search::Status::Infeasible);
  }

  search::Result<S> finish(const S& start, search::Status st, search::StopReason why = search::StopReason::None) {
    search::Result<S> r;
    r.status = st;
    stats.stop_reason = why;
    stats.generated = view.generated;
    stats.stored = size();
    stats.bytes_per_node = size() == 0 ? 0.0 : static_cast<double>(bytes()) / static_cast<double>(size());
    budget.note_bytes(bytes());
    stats.peak_bytes = budget.peak_bytes();
    stats.time_s = budget.elapsed();
    if (goal) {
      r.cost = get(dist, *goal);
      for (S v = *goal;; v = get(pred, v)) {
        r.path.push_back(v);
        if (v == start) break;
      }
      std::reverse(r.path.begin(), r.path.end());
    }
    r.stats = stats;
    return r;
  }
};

// BGL's visitor (default_astar_visitor, default_dijkstra_visitor) with the
// goal test and the budgets on every examined vertex.
template <class Base, class G, class Visitor>
struct StopVisitor : Base {
  Run<G>* run;
  Visitor* user;
  template <class Graph>
  void examine_vertex(const typename Run<G>::S& u, const Graph&) {
    run->examine(u, *user);
  }
};

template <class G, class H>
struct Heuristic : boost::astar_heuristic<ImplicitGraphView<G>, double> {
  H* h;
  std::uint64_t* evaluated;
  double operator()(const typename G::state_type& s) const {
    ++*evaluated;
    return (*h)(s);
  }
};

}  // namespace detail

// boost::astar_search_no_init on g with heuristic h (consistent h: optimal).
template <search::ImplicitGraph G, class H, class Visitor = search::NullVisitor>
search::Result<typename G::state_type> astar(const G& g, H&& h, const search::StopCondition& stop = {},
                                             Visitor&& visitor = {}) {
  using S = typename G::state_type;
  using View = ImplicitGraphView<G>;
  detail::Run<G> run(g, stop);
  const S s = g.initial();
  put(run.dist, s, 0.0);
  put(run.cost, s, h(s));
  detail::StopVisitor<boost::default_astar_visitor, G, std::remove_reference_t<Visitor>> vis;
  vis.run = &run;
  vis.user = &visitor;
  detail::Heuristic<G, std::remove_reference_t<H>> heur;
  heur.h = &h;
  heur.evaluated = &run.stats.evaluated;
  return run.guarded(s, [&] {
    boost::astar_search_no_init(run.view, s, heur, vis, run.pred, run.cost, run.dist,
                                EdgeWeightMap<typename View::Edge>{}, run.color, run.index, std::less<double>(),
                                boost::closed_plus<double>(detail::Run<G>::kInf), detail::Run<G>::kInf, 0.0);
  });
}

// boost::dijkstra_shortest_paths_no_init on g.
template <search::ImplicitGraph G, class Visitor = search::NullVisitor>
search::Result<typename G::state_type> dijkstra(const G& g, const search::StopCondition& stop = {},
                                                Visitor&& visitor = {}) {
  using S = typename G::state_type;
  using View = ImplicitGraphView<G>;
  detail::Run<G> run(g, stop);
  const S s = g.initial();
  put(run.dist, s, 0.0);
  detail::StopVisitor<boost::default_dijkstra_visitor, G, std::remove_reference_t<Visitor>> vis;
  vis.run = &run;
  vis.user = &visitor;
  return run.guarded(s, [&] {
    boost::dijkstra_shortest_paths_no_init(run.view, s, run.pred, run.dist, EdgeWeightMap<typename View::Edge>{},
                                           run.index, std::less<double>(),
                                           boost::closed_plus<double>(detail::Run<G>::kInf), 0.0, vis, run.color);
  });
}

}  // namespace ltlmp::bgl
