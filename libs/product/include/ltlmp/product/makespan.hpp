#pragma once
// The makespan cost (`--cost makespan`, docs/search.md "Makespan"): the
// product searched for the guide whose execution with the arms acting at
// once ends first, rather than the one with the fewest actions.
//
// A guide is still a sequence of product edges; what changes is its cost.
// Time runs in rounds of one unit: in a round every arm makes at most one
// move (a MOVE or HOLD step, whose initial weight is 1), a handoff takes a
// round of both its arms, and the grasps and places (weight 0) happen at
// the rounds' ends or starts, one after another in the guide's order, so
// that the letters the DFA reads are the guide's. A search state is a
// product state with the current round's state in the bits the product
// reserved (Product::reserved_field):
//   mask  the arms that already moved in this round (their clock is its end)
//   late  a grasp or place already happened at this round's end
// and an edge costs 1 when it opens a round: an arm's move when no arm has
// moved in this round yet, or when this arm already has; 0 otherwise (plus
// kActionTieBreak times its weight and kStepTieBreak, so that of two guides
// of the same makespan the one with fewer actions wins, then the one with
// fewer steps). A
// grasp or place by an arm that has moved happens at the round's end
// (late); by one that has not, at its start — unless a grasp or place
// already happened at the end, which it must follow: then the arm waits for
// the end too (it joins the mask). The other edges (MOVE->GRASP,
// HOLD->PLACE) take no time.
//
// The cost of a path is then its makespan when each action starts as early
// as this order allows, and the least over all paths is the least makespan
// of planner::schedule's model (schedule.hpp) too: sorting the steps of any
// schedule by start time gives a path of the product (an arm's moves depend
// on its own steps only, a grasp or place on the steps at its location and
// of its object, which start no later) on which the rounds reproduce those
// times. Searching every order is what makes the rounds exact; the tests
// compare the optimum with an independent model of clocks
// (tests/product/test_makespan.cpp).
//
// Durations are the initial weights: the makespan is a task-level cost
// (find_guide refuses it under changed weights). With one arm every move
// opens a round, and the makespan is the sum of actions.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include <ltlmp/product/heuristic.hpp>
#include <ltlmp/product/product.hpp>
#include <ltlmp/product/symmetry.hpp>

namespace ltlmp::product {

// Bits of the round for an abstraction with `arms` arms.
constexpr unsigned makespan_round_bits(unsigned arms) noexcept { return arms + 1; }

// Among guides of the least makespan, the search prefers the one with the
// fewest actions: every edge also costs its initial weight times this
// (a power of two, so that the sums stay exact; a guide of fewer than 2^16
// actions' weight cannot trade one round for actions).
inline constexpr double kActionTieBreak = 1.0 / 65536.0;
// And then the one with the fewest steps: no free grasp that leads nowhere
// (2^-32 per edge; exact for fewer than 2^16 steps).
inline constexpr double kStepTieBreak = 1.0 / 4294967296.0;

template <abstraction::Abstraction A>
class MakespanGraph {
 public:
  using state_type = typename Product<A>::state_type;
  using node_type = typename Product<A>::node_type;

  // Throws std::invalid_argument when the product reserved too few bits
  // for the round (Product's reserve_bits: makespan_round_bits(arms)).
  MakespanGraph(const Product<A>& p, const Symmetry<A>& sym)
      : p_(&p), sym_(&sym), arms_(p.abstraction().num_arms()), round_(p.reserved_field()) {
    if (round_.bits < makespan_round_bits(arms_))
      throw std::invalid_argument("the makespan search needs " + std::to_string(makespan_round_bits(arms_)) +
                                  " bits reserved in the product state (Product's reserve_bits)");
    late_bit_ = std::uint32_t{1} << arms_;
  }

  MakespanGraph(const Product<A>&, Symmetry<A>&&) = delete;   // kept by reference

  const Product<A>& product() const noexcept { return *p_; }
  unsigned arms() const noexcept { return arms_; }

  // The product state (canonical) and the round of a search state.
  state_type inner(const state_type& s) const noexcept { return round_.set(s, 0); }
  std::uint32_t round(const state_type& s) const noexcept { return round_.get(s); }
  std::uint32_t moved(const state_type& s) const noexcept { return round(s) & (late_bit_ - 1); }

  state_type initial() const { return canonical(p_->initial()); }
  bool is_goal(const state_type& s) const { return p_->is_goal(inner(s)); }
  std::size_t bytes() const noexcept { return p_->bytes(); }
  bool integral_costs() const noexcept { return false; }   // the tie-break

  template <class F>
  void for_each_successor(const state_type& s, F&& f) const {
    const std::uint32_t r = round(s);
    const std::uint32_t mask = r & (late_bit_ - 1);
    const bool late = (r & late_bit_) != 0;
    const state_type in = inner(s);
    const auto& a = p_->abstraction();
    const node_type v = p_->node(in);
    p_->for_each_transition(in, [&](const state_type& t, double, abstraction::Rule rule) {
      // Which arms the edge changes, read on the product's own successor
      // (before canonical(), which may rename an idle arm's location).
      const node_type w = p_->node(t);
      std::uint32_t acting = 0;
      for (unsigned k = 0; k < arms_; ++k)
        if (a.ee(v, k) != a.ee(w, k) || a.holding(v, k) != a.holding(w, k)) acting |= std::uint32_t{1} << k;
      std::uint32_t next = r;
      const double weight = abstraction::initial_weight(rule);
      double cost = 0;
      if (weight > 0) {   // a move, a carry or a handoff: a round of its arms
        if (acting == 0) acting = 1;   // (a naive move changes arm 0)
        if (mask & acting) {
          next = acting;               // a new round, these arms in it
          cost = 1;
        } else {
          next = r | acting;
          cost = mask == 0 ? 1 : 0;
        }
      } else if (abstraction::relabels(rule)) {        // a grasp or a place: in the guide's order
        if (acting == 0) acting = 1;
        if (mask & acting) next = r | late_bit_;
        else if (late) next = r | acting;
      }
      f(round_.set(canonical(t), next), cost + kActionTieBreak * weight + kStepTieBreak);
    });
  }

  // The product path of a path of this graph: round bits off, each
  // canonical state realised by a product edge (ReducedProduct::concretize).
  std::vector<state_type> strip(const std::vector<state_type>& path) const {
    std::vector<state_type> out;
    out.reserve(path.size());
    for (const auto& s : path) out.push_back(inner(s));
    return out;
  }

 private:
  state_type canonical(const state_type& t) const { return p_->pack(sym_->canonical(p_->node(t)), p_->dfa_state(t)); }

  const Product<A>* p_;
  const Symmetry<A>* sym_;
  unsigned arms_;
  abstraction::Field round_;
  std::uint32_t late_bit_ = 1;
};

// A bound on the makespan still to come from one on the sum of actions still
// to come (any admissible heuristic of the product: H(state) >= the
// remaining cost under the initial weights). Every remaining unit of work
// takes an arm for a round; the arms that have not moved in a round already
// paid for have one unit each there; the rest takes at least
// ceil((H - free) / arms) more rounds (and H of the tie-break). And one
// object's carries follow one another, a round each: with `chains`
// (CarryHeuristic::object_chain, the most carries one object still needs),
// at least that many rounds, one fewer when the current round is paid for
// (its holder may carry it in this round). Admissible; not consistent (A*
// reopens).
template <abstraction::Abstraction A, class H>
class MakespanBound {
 public:
  MakespanBound(const MakespanGraph<A>& g, H h, const CarryHeuristic<A>* chains = nullptr)
      : g_(&g), h_(std::move(h)), chains_(chains) {}
  double operator()(const typename MakespanGraph<A>::state_type& s) const {
    const auto in = g_->inner(s);
    const double work = h_(in);
    if (work == std::numeric_limits<double>::infinity()) return work;
    const std::uint32_t mask = g_->moved(s);
    const double free = mask == 0 ? 0.0 : static_cast<double>(g_->arms() - static_cast<unsigned>(std::popcount(mask)));
    double rounds = std::max(0.0, std::ceil((work - free) / g_->arms() - 1e-9));
    if (chains_) {
      const double chain = chains_->object_chain(in);
      if (chain == std::numeric_limits<double>::infinity()) return chain;
      rounds = std::max(rounds, chain - (mask == 0 ? 0.0 : 1.0));
    }
    return rounds + kActionTieBreak * work;
  }
  static constexpr bool integral() noexcept { return false; }

 private:
  const MakespanGraph<A>* g_;
  H h_;
  const CarryHeuristic<A>* chains_;
};

}  // namespace ltlmp::product
