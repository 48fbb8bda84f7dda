#pragma once
// One best-first engine (Fast Downward's eager search): Dijkstra, A*, weighted
// A* and greedy best-first are priority policies of the same loop. Open list:
// a Boost.Heap d-ary heap of {f, g, id} with lazy deletion (a popped entry
// whose g is stale or whose state is closed is skipped); per-state data (g,
// parent) live in chunked arrays indexed by the registry's ids.
//
// With a consistent heuristic (docs/search.md) A* never needs to reopen a
// closed state, and the first goal popped is optimal. Weighted A* (f = g + w h)
// returns a plan within w times the optimum for an admissible h, without
// reopening (the usual bound holds for consistent h).

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include <boost/heap/d_ary_heap.hpp>

#include <ltlmp/search/graph.hpp>
#include <ltlmp/search/search_space.hpp>
#include <ltlmp/search/stop.hpp>

namespace ltlmp::search {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

// --- priority policies ------------------------------------------------------
// A policy with `reopen_closed = true` puts a closed state back on the open
// list when a cheaper path reaches it (A* with an admissible heuristic that
// may be inconsistent); without the member, closed states stay closed.
template <class P>
inline constexpr bool reopens_closed = [] {
  if constexpr (requires { P::reopen_closed; }) return static_cast<bool>(P::reopen_closed);
  else return false;
}();

struct Dijkstra {
  static constexpr bool bucketable = true;       // f is integral when costs are
  static constexpr bool prefer_deep = true;      // ties on f: larger g first
  static constexpr bool uses_heuristic = false;
  static constexpr bool goal_on_generation = false;
  double operator()(double g, double) const noexcept { return g; }
};
struct AStar {
  static constexpr bool bucketable = true;       // ... and h is
  static constexpr bool prefer_deep = true;      // ties on f: larger g first
  static constexpr bool uses_heuristic = true;
  static constexpr bool goal_on_generation = false;
  double operator()(double g, double h) const noexcept { return g + h; }
};
// A* for an admissible heuristic that need not be consistent (the
// on-the-fly automaton's mandatory-proposition bound): closed states are
// reopened when a cheaper path reaches them, so the first goal popped is
// still optimal.
struct AStarReopening {
  static constexpr bool reopen_closed = true;
  static constexpr bool bucketable = true;
  static constexpr bool prefer_deep = true;
  static constexpr bool uses_heuristic = true;
  static constexpr bool goal_on_generation = false;
  double operator()(double g, double h) const noexcept { return g + h; }
};
struct WeightedAStar {
  static constexpr bool bucketable = false;
  static constexpr bool prefer_deep = true;      // ties on f: larger g first
  static constexpr bool uses_heuristic = true;
  static constexpr bool goal_on_generation = false;
  double weight = 2.0;
  double operator()(double g, double h) const noexcept { return g + weight * h; }
};
struct Greedy {
  static constexpr bool bucketable = false;
  static constexpr bool prefer_deep = false;     // ties on h: cheaper paths first
  static constexpr bool uses_heuristic = true;
  static constexpr bool goal_on_generation = true;   // any goal will do
  double operator()(double, double h) const noexcept { return h; }
};

// --- pruning ----------------------------------------------------------------
// prune(state, g) == true drops a generated state (anytime search: states
// that cannot lead to a plan cheaper than the best one found).
struct NoPruning {
  template <class S>
  constexpr bool operator()(const S&, double) const noexcept { return false; }
};

// --- visitor hooks (Boost.Graph's events) -----------------------------------
struct NullVisitor {
  template <class S> void examine(const S&, double) noexcept {}              // about to expand
  template <class S> void generate(const S&, const S&, double) noexcept {}   // edge from, to, cost
};

template <class S>
struct Result {
  Status status = Status::Infeasible;
  std::vector<S> path;     // initial state first, goal last (when solved)
  double cost = kInfinity;
  Stats stats;
  explicit operator bool() const noexcept { return status == Status::Solved; }
};

namespace detail {
// How every engine ends: the status and why, the path to the goal (if any),
// the space's statistics and the peak memory (`bytes` counts the engine's
// open lists and its heuristic).
template <class S>
Result<S> conclude(Result<S>& result, const SearchSpace<S>& space, Budget& budget, std::size_t bytes, Status st,
                   std::optional<StateId> goal, StopReason why) {
  result.status = st;
  result.stats.stop_reason = why;
  if (goal) {
    result.cost = space.g(*goal);
    result.path = space.path_to(*goal);
  }
  result.stats.stored = space.size();
  result.stats.bytes_per_node =
      space.size() == 0 ? 0.0 : static_cast<double>(space.bytes()) / static_cast<double>(space.size());
  budget.note_bytes(space.bytes() + bytes);
  result.stats.peak_bytes = budget.peak_bytes();
  result.stats.time_s = budget.elapsed();
  return std::move(result);
}
}  // namespace detail

namespace detail {
struct OpenEntry {
  double f, g;
  StateId id;
};
// boost heaps put the greatest on top: "less" means "popped later".
template <bool PreferDeep>
struct OpenLater {
  bool operator()(const OpenEntry& a, const OpenEntry& b) const noexcept {
    if (a.f != b.f) return a.f > b.f;
    if (a.g != b.g) return PreferDeep ? a.g < b.g : a.g > b.g;
    return a.id < b.id;                 // then newest first
  }
};
// Open list on a Boost.Heap 4-ary heap: any costs.
template <bool PreferDeep>
class HeapOpen {
 public:
  bool empty() const noexcept { return heap_.empty(); }
  void push(double f, double g, StateId id) { heap_.push({f, g, id}); }
  OpenEntry pop() {
    OpenEntry e = heap_.top();
    heap_.pop();
    return e;
  }
  // The heap's vector grows by doubling: count the slack too.
  std::size_t bytes() const noexcept { return std::bit_ceil(heap_.size() + 1) * sizeof(OpenEntry); }

 private:
  boost::heap::d_ary_heap<OpenEntry, boost::heap::arity<4>, boost::heap::compare<OpenLater<PreferDeep>>,
                          boost::heap::mutable_<false>>
      heap_;
};

// Bucket queue for integral priorities (the thesis' initial weights are 0/1):
// one LIFO bucket of ids per f value, 4 bytes an entry. With a consistent
// heuristic f never decreases along an edge, so the cursor only moves on;
// a stale entry (its state improved and re-pushed into a lower bucket) is
// found closed when popped.
class BucketOpen {
 public:
  bool empty() const noexcept { return size_ == 0; }
  void push(double f, double g, StateId id) {
    const auto b = static_cast<std::size_t>(f);
    if (b >= buckets_.size()) buckets_.resize(b + 1);
    if (b < cur_) cur_ = b;
    buckets_[b].push_back(id);
    ++size_;
    (void)g;
  }
  OpenEntry pop() {
    while (buckets_[cur_].empty()) ++cur_;
    const StateId id = buckets_[cur_].back();
    buckets_[cur_].pop_back();
    --size_;
    return {static_cast<double>(cur_), -1.0, id};   // g < 0: read it from the state
  }
  std::size_t bytes() const noexcept {
    std::size_t b = buckets_.capacity() * sizeof(std::vector<StateId>);
    for (const auto& v : buckets_) b += v.capacity() * sizeof(StateId);
    return b;
  }

 private:
  std::vector<std::vector<StateId>> buckets_;
  std::size_t cur_ = 0, size_ = 0;
};
}  // namespace detail

namespace detail {
template <class Open, ImplicitGraph G, class Heuristic, class Priority, class Visitor, class Prune>
Result<typename G::state_type> best_first_with(const G& graph, Heuristic& h, Priority priority,
                                               const StopCondition& stop, Visitor& visitor, Prune& prune) {
  using S = typename G::state_type;
  Result<S> result;
  Budget budget(stop);
  SearchSpace<S> space;
  Open open;

  auto heuristic = [&](const S& s) -> double {
    if constexpr (Priority::uses_heuristic) {
      ++result.stats.evaluated;
      return h(s);
    } else {
      return 0.0;
    }
  };
  auto extra_bytes = [&] { return open.bytes() + heuristic_bytes(h) + graph_bytes(graph); };
  auto finish = [&](Status st, std::optional<StateId> goal, StopReason why = StopReason::None) {
    return conclude(result, space, budget, extra_bytes(), st, goal, why);
  };

  const S init = graph.initial();
  space.insert(init, 0.0, SearchSpace<S>::kNoParent);
  if (graph.is_goal(init)) return finish(Status::Solved, StateId{0});
  const double h0 = heuristic(init);
  if (h0 == kInfinity) return finish(Status::Infeasible, std::nullopt);
  open.push(priority(0.0, h0), 0.0, 0);

  std::optional<StateId> goal_found;
  bool full = false;
  while (!open.empty()) {
    detail::OpenEntry e = open.pop();
    if (space.closed(e.id) || e.g > space.g(e.id)) continue;   // lazy deletion
    if (e.g < 0) e.g = space.g(e.id);
    space.close(e.id);
    const S s = space.state(e.id);
    if (!Priority::goal_on_generation && graph.is_goal(s)) return finish(Status::Solved, e.id);
    ++result.stats.expanded;
    if (auto why = budget.check(result.stats, space, extra_bytes)) return finish(Status::Stopped, std::nullopt, *why);
    visitor.examine(s, e.g);
    graph.for_each_successor(s, [&](const S& t, double cost) {
      ++result.stats.generated;
      visitor.generate(s, t, cost);
      if (goal_found || full) return;
      const double ng = e.g + cost;
      if (prune(t, ng)) return;
      auto [id, fresh] = space.insert(t, ng, e.id);
      if (id == kNoState) { full = true; return; }
      if (fresh) {
        if (Priority::goal_on_generation && graph.is_goal(t)) { goal_found = id; return; }
        const double ht = heuristic(t);
        if (ht == kInfinity) { space.close(id); return; }   // dead end
        open.push(priority(ng, ht), ng, id);
      } else if (ng < space.g(id) && (reopens_closed<Priority> || !space.closed(id))) {
        if constexpr (reopens_closed<Priority>) space.reopen(id);
        space.relax(id, ng, e.id);
        ++result.stats.reopened;
        open.push(priority(ng, heuristic(t)), ng, id);
      }
    });
    if (goal_found) return finish(Status::Solved, *goal_found);
    if (full) return finish(Status::Stopped, std::nullopt, StopReason::Registry);
  }
  return finish(Status::Infeasible, std::nullopt);
}
}  // namespace detail

// Graphs may say that all their edge costs are integers (`integral_costs()`)
// and heuristics that all their values are (`integral()`); then Dijkstra and
// A* run on a bucket queue instead of the heap.
template <ImplicitGraph G, class Heuristic = ZeroHeuristic, class Priority = Dijkstra,
          class Visitor = NullVisitor, class Prune = NoPruning>
Result<typename G::state_type> best_first(const G& graph, Heuristic&& h = {}, Priority priority = {},
                                          const StopCondition& stop = {}, Visitor&& visitor = {},
                                          Prune&& prune = {}) {
  if constexpr (Priority::bucketable && requires { graph.integral_costs(); }) {
    bool integral_h = !Priority::uses_heuristic;
    if constexpr (requires { h.integral(); }) integral_h = integral_h || h.integral();
    if (graph.integral_costs() && integral_h)
      return detail::best_first_with<detail::BucketOpen>(graph, h, priority, stop, visitor, prune);
  }
  return detail::best_first_with<detail::HeapOpen<Priority::prefer_deep>>(graph, h, priority, stop, visitor, prune);
}

// Every state reachable from the initial one, goals included and expanded
// (the size of the whole reachable graph). Breadth-first: ids are handed out
// in visiting order, so the queue is implicit. A budget that is reached ends
// the count early (stats.stop_reason says which).
template <ImplicitGraph G>
Stats explore_all(const G& graph, const StopCondition& stop = {}) {
  using S = typename G::state_type;
  Stats st;
  Budget budget(stop);
  StateRegistry<S> registry;
  registry.insert(graph.initial());
  struct Sized {
    const StateRegistry<S>& r;
    std::size_t size() const noexcept { return r.size(); }
    std::size_t bytes() const noexcept { return r.bytes(); }
    std::size_t growth_bytes() const noexcept { return r.table_bytes(); }
  } sized{registry};
  bool full = false;
  for (StateId next = 0; next < registry.size() && !full; ++next) {
    ++st.expanded;
    if (auto why = budget.check(st, sized, [] { return 0; })) { st.stop_reason = *why; break; }
    graph.for_each_successor(registry[next], [&](const S& t, double) {
      ++st.generated;
      if (!full && registry.insert(t).first == kNoState) full = true;
    });
  }
  if (full) st.stop_reason = StopReason::Registry;
  st.stored = registry.size();
  st.bytes_per_node = static_cast<double>(registry.bytes()) / static_cast<double>(registry.size());
  budget.note_bytes(registry.bytes());
  st.peak_bytes = budget.peak_bytes();
  st.time_s = budget.elapsed();
  return st;
}

}  // namespace ltlmp::search
