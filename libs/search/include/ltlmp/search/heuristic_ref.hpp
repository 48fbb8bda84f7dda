#pragma once
// A heuristic passed by a thin type-erased reference (Fast Downward's
// evaluators are virtual): an object pointer and three function pointers.
// The engines are templates over the heuristic type; a caller with many
// heuristics (find_guide: carry, rollout, mandatory, makespan bounds, the
// caller's own) hands each one over as a HeuristicRef<S> so that every
// engine is instantiated once per graph and priority rather than once per
// heuristic. One indirect call per evaluation is nothing beside what an
// informed heuristic computes (bench_task_planning: docs/search.md).
//
//   CarryHeuristic<A> h(p);
//   search::best_first(graph, search::HeuristicRef<S>(h), search::AStar{});
//
// The referenced heuristic must outlive the reference. `integral()` and
// `bytes()` are forwarded when the heuristic has them (the engines' bucket
// queue and memory budget read them).

#include <cstddef>
#include <memory>
#include <type_traits>

namespace ltlmp::search {

template <class S>
class HeuristicRef {
 public:
  template <class H>
    requires(!std::is_same_v<std::remove_cvref_t<H>, HeuristicRef>)
  explicit HeuristicRef(const H& h) noexcept
      : obj_(std::addressof(h)),
        eval_([](const void* o, const S& s) { return static_cast<double>((*static_cast<const H*>(o))(s)); }),
        integral_([](const void* o) {
          if constexpr (requires(const H& x) { x.integral(); }) return static_cast<bool>(static_cast<const H*>(o)->integral());
          else return false;
        }),
        bytes_([](const void* o) -> std::size_t {
          if constexpr (requires(const H& x) { x.bytes(); }) return static_cast<std::size_t>(static_cast<const H*>(o)->bytes());
          else return 0;
        }) {}

  double operator()(const S& s) const { return eval_(obj_, s); }
  bool integral() const noexcept { return integral_(obj_); }
  std::size_t bytes() const noexcept { return bytes_(obj_); }

 private:
  const void* obj_;
  double (*eval_)(const void*, const S&);
  bool (*integral_)(const void*);
  std::size_t (*bytes_)(const void*);
};

}  // namespace ltlmp::search
