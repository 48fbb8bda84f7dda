#pragma once
// Task planning on the product: search for a guide (thesis Sec. 3.3.3) with a
// chosen strategy, and turn it into explicit manipulation steps annotated
// with DFA states (contracts §5). find_guide() is compiled into the library
// for both abstractions at every node width (guide_search.hpp has the
// template, for other abstractions).

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <ltlmp/abstraction/abstraction.hpp>
#include <ltlmp/abstraction/manipulation.hpp>
#include <ltlmp/abstraction/multi_arm.hpp>
#include <ltlmp/abstraction/naive.hpp>
#include <ltlmp/product/product.hpp>
#include <ltlmp/product/strategy.hpp>
#include <ltlmp/search/progress.hpp>
#include <ltlmp/search/stop.hpp>

namespace ltlmp::product {

// What a guide's cost is: the sum of its actions' weights (the thesis'), or
// its makespan with the arms acting at once (makespan.hpp; the initial
// weights as durations; with one arm it is the sum).
enum class Cost : std::uint8_t { Sum, Makespan };
std::string_view to_string(Cost c) noexcept;

// A product node as a caller's heuristic sees it (GuideOptions::heuristic):
// every object's location-graph node (abstraction::kGripper when held), the
// end effector's node, the held object and the DFA state. The span is valid
// for the call only.
struct NodeView {
  std::span<const std::uint32_t> objects;
  std::uint32_t ee = 0;
  std::optional<std::uint32_t> holding;
  automaton::State dfa_state = 0;
};
using NodeHeuristic = std::function<double(const NodeView&)>;

struct GuideOptions {
  Strategy strategy = Strategy::Dijkstra;
  // Makespan: every strategy searches for the guide with the least
  // makespan (optimal ones prove it least); Guide::cost is the makespan.
  Cost cost = Cost::Sum;
  double weight = 2.0;                 // of weighted A*
  search::StopCondition stop;
  // Search the product's quotient by the task's symmetries (symmetry.hpp):
  // exact, usually far fewer states.
  bool symmetry = true;
  search::ProgressFn progress;         // called every 65,536 expansions
  // Anytime and auto: seconds the improvement rounds may take after the
  // first guide (within stop.time_limit_s); the best guide so far is
  // returned when they run out. The synergistic loop caps it per guide
  // search so that proofs do not eat the motion planner's time.
  double improve_time_s = std::numeric_limits<double>::infinity();
  // Auto: how long A* runs before auto turns to the anytime schedule.
  double auto_astar_time_s = 0.25;
  // A caller's heuristic in place of the built-in ones (the Python
  // bindings'), for astar (with re-opening, so that an admissible but
  // inconsistent one still gives the optimum) and greedy; other strategies
  // refuse it (std::invalid_argument). +infinity marks a dead end. A
  // type-erased call per evaluation: slow next to the built-in heuristics.
  NodeHeuristic heuristic;
  // Whether the caller vouches that `heuristic` never overestimates; only
  // then is an A* guide found with it marked optimal.
  bool heuristic_admissible = false;
};

struct GuideStep {
  abstraction::Step step;
  automaton::State dfa_state = 0;
};

template <class S>
struct Guide {
  search::Status status = search::Status::Infeasible;
  std::vector<S> states;            // product states, initial first
  std::vector<GuideStep> steps;     // explicit manipulation steps
  double cost = 0;                  // under the weights in force (the makespan with Cost::Makespan)
  double initial_cost = 0;          // under the thesis' initial weights, of the explicit steps
  bool optimal = false;             // proven optimal under the weights in force
  search::Stats stats;
  explicit operator bool() const noexcept { return status == search::Status::Solved; }
};

// Cost of explicit steps under the initial weights: one per MOVE->MOVE and
// HOLD->HOLD edge (of the arm that acts, with several arms) and per handoff.
inline double initial_cost(const std::vector<GuideStep>& steps) {
  double c = 0;
  for (std::size_t i = 1; i < steps.size(); ++i) {
    const auto& from = steps[i - 1].step;
    const auto& to = steps[i].step;
    if (!to.arms.empty() && from.arms.size() == to.arms.size()) {
      unsigned changed = 0;
      for (std::size_t k = 0; k < to.arms.size(); ++k) changed += from.arms[k] != to.arms[k] ? 1 : 0;
      const auto a = from.arms[to.arm].action, b = to.arms[to.arm].action;
      if (changed == 2 || (a == b && (a == abstraction::Action::Move || a == abstraction::Action::Hold))) c += 1;
      continue;
    }
    const auto a = from.action, b = to.action;
    if (a == b && (a == abstraction::Action::Move || a == abstraction::Action::Hold)) c += 1;
  }
  return c;
}

// Explicit steps of a product path, with the DFA state after each step
// (replayed: a letter is read only when the labelling changes).
template <abstraction::Abstraction A>
std::vector<GuideStep> explain(const Product<A>& p, const std::vector<typename Product<A>::state_type>& path) {
  std::vector<typename A::node_type> nodes;
  for (const auto& s : path) nodes.push_back(p.node(s));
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

template <abstraction::Abstraction A>
Guide<typename Product<A>::state_type> find_guide(const Product<A>& p, const GuideOptions& options);

template <abstraction::Abstraction A>
Guide<typename Product<A>::state_type> find_guide(const Product<A>& p, Strategy strategy, double weight = 2.0,
                                                  const search::StopCondition& stop = {}) {
  GuideOptions o;
  o.strategy = strategy;
  o.weight = weight;
  o.stop = stop;
  return find_guide(p, o);
}

inline std::string_view to_string(Cost c) noexcept { return c == Cost::Makespan ? "makespan" : "sum"; }

#define LTLMP_GUIDE_EXTERN(ABS, W)                                                        \
  extern template Guide<typename Product<abstraction::ABS<abstraction::NodeWords<W>>>::state_type> \
  find_guide(const Product<abstraction::ABS<abstraction::NodeWords<W>>>&, const GuideOptions&);
LTLMP_GUIDE_EXTERN(BasicManipulation, 1)
LTLMP_GUIDE_EXTERN(BasicManipulation, 2)
LTLMP_GUIDE_EXTERN(BasicManipulation, 3)
LTLMP_GUIDE_EXTERN(BasicManipulation, 4)
LTLMP_GUIDE_EXTERN(BasicManipulation, 8)
LTLMP_GUIDE_EXTERN(BasicManipulation, 16)
LTLMP_GUIDE_EXTERN(BasicNaive, 1)
LTLMP_GUIDE_EXTERN(BasicNaive, 2)
LTLMP_GUIDE_EXTERN(BasicNaive, 4)
LTLMP_GUIDE_EXTERN(BasicNaive, 16)
LTLMP_GUIDE_EXTERN(BasicMultiArm, 1)
LTLMP_GUIDE_EXTERN(BasicMultiArm, 2)
LTLMP_GUIDE_EXTERN(BasicMultiArm, 4)
LTLMP_GUIDE_EXTERN(BasicMultiArm, 16)
#undef LTLMP_GUIDE_EXTERN

}  // namespace ltlmp::product
