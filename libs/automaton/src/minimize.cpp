// Minimisation by partition refinement over canonical transition functions.
//
// Each state's transition function (letter -> target) is turned once into a
// multi-terminal decision diagram over the propositions, leaves = target
// states. A refinement round relabels the leaves with the targets' current
// blocks; because diagrams are reduced and hash-consed, two states have the
// same transitions up to the partition exactly when their relabelled
// diagrams are the same node. No letter is ever enumerated.
#include <ltlmp/automaton/minimize.hpp>

#include <algorithm>
#include <deque>
#include <unordered_map>

#include "dd.hpp"
#include "raw.hpp"

namespace ltlmp::automaton {
namespace detail {
namespace {

// Builds the transition diagram of one state from its disjoint cubes.
class TransitionBuilder {
 public:
  explicit TransitionBuilder(Diagram& dd) : dd_(dd) {}

  Ref build(std::span<const Edge> edges) {
    idx_.clear();
    for (std::uint32_t i = 0; i < edges.size(); ++i) idx_.push_back(i);
    edges_ = edges;
    return rec(0, idx_.size(), 0);
  }

 private:
  // Edges idx_[b, e) are the ones compatible with the path so far.
  Ref rec(std::size_t b, std::size_t e, unsigned v) {
    if (e == b) return leaf(0);  // not reached for complete inputs
    const State t0 = edges_[idx_[b]].target;
    bool same = true;
    Letter care = 0;
    for (std::size_t i = b; i < e; ++i) {
      same = same && edges_[idx_[i]].target == t0;
      care |= edges_[idx_[i]].cube.care;
    }
    care &= v >= 64 ? 0 : ~((Letter{1} << v) - 1);
    if (same || care == 0) return leaf(t0);
    const unsigned var = static_cast<unsigned>(__builtin_ctzll(care));
    const Letter bit = Letter{1} << var;
    // Partition into [b, m0) lo-only, then both, then hi-only, copying
    // the shared ones so that each side is contiguous.
    const std::size_t start = idx_.size();
    for (std::size_t i = b; i < e; ++i) {
      const Cube& c = edges_[idx_[i]].cube;
      if (!(c.care & bit) || !(c.value & bit)) idx_.push_back(idx_[i]);
    }
    const std::size_t mid = idx_.size();
    for (std::size_t i = b; i < e; ++i) {
      const Cube& c = edges_[idx_[i]].cube;
      if (!(c.care & bit) || (c.value & bit)) idx_.push_back(idx_[i]);
    }
    const std::size_t end = idx_.size();
    const Ref lo = rec(start, mid, var + 1);
    const Ref hi = rec(mid, end, var + 1);
    idx_.resize(start);
    return dd_.mk(var, lo, hi);
  }

  Diagram& dd_;
  std::span<const Edge> edges_;
  std::vector<std::uint32_t> idx_;
};

// Relabels leaves (states -> blocks) of diagrams in `from` into `to`.
class Relabeller {
 public:
  Relabeller(const Diagram& from, Diagram& to, const std::vector<std::uint32_t>& block)
      : from_(from), to_(to), block_(block), memo_(from.size(), kLeafBit) {}

  Ref operator()(Ref r) {
    if (is_leaf(r)) return leaf(block_[leaf_value(r)]);
    Ref& m = memo_[r];
    if (m != kLeafBit) return m;
    const Ref lo = (*this)(from_.lo(r));
    const Ref hi = (*this)(from_.hi(r));
    return memo_[r] = to_.mk(from_.var(r), lo, hi);
  }

 private:
  const Diagram& from_;
  Diagram& to_;
  const std::vector<std::uint32_t>& block_;
  std::vector<Ref> memo_;
};

void collect_edges(const Diagram& dd, Ref r, Cube cube, std::vector<Edge>& out) {
  if (is_leaf(r)) {
    out.push_back({cube, leaf_value(r)});
    return;
  }
  const Letter bit = Letter{1} << dd.var(r);
  collect_edges(dd, dd.lo(r), {cube.care | bit, cube.value}, out);
  collect_edges(dd, dd.hi(r), {cube.care | bit, cube.value | bit}, out);
}

struct Refinement {
  std::vector<State> states;          // reachable states, BFS order
  std::vector<std::uint32_t> block;   // per original state (reachable only)
  std::uint32_t num_blocks = 0;
  Diagram sig;                        // final signatures (leaves = blocks)
  std::vector<Ref> sig_root;          // per original state
};

void refine(const RawDfa& raw, Refinement& out) {
  const std::size_t n = raw.accepting.size();
  // Reachable states.
  std::vector<std::uint8_t> seen(n, 0);
  std::deque<State> queue{raw.initial};
  seen[raw.initial] = 1;
  while (!queue.empty()) {
    const State s = queue.front();
    queue.pop_front();
    out.states.push_back(s);
    for (const Edge& e : raw.edges[s])
      if (!seen[e.target]) seen[e.target] = 1, queue.push_back(e.target);
  }
  Diagram transitions;
  TransitionBuilder builder(transitions);
  std::vector<Ref> root(n, kLeafBit);
  for (State s : out.states) root[s] = builder.build(raw.edges[s]);

  out.block.assign(n, 0);
  bool has_acc = false, has_rej = false;
  for (State s : out.states) (raw.accepting[s] ? has_acc : has_rej) = true;
  out.num_blocks = (has_acc && has_rej) ? 2 : 1;
  for (State s : out.states) out.block[s] = (has_acc && has_rej && raw.accepting[s]) ? 1 : 0;

  while (true) {
    Diagram sig;
    Relabeller relabel(transitions, sig, out.block);
    std::unordered_map<std::uint64_t, std::uint32_t> ids;
    ids.reserve(out.states.size() * 2);
    std::vector<std::uint32_t> next(n, 0);
    std::vector<Ref> sroot(n, kLeafBit);
    for (State s : out.states) {
      sroot[s] = relabel(root[s]);
      const std::uint64_t key = static_cast<std::uint64_t>(out.block[s]) << 32 | sroot[s];
      auto [it, fresh] = ids.emplace(key, static_cast<std::uint32_t>(ids.size()));
      next[s] = it->second;
    }
    const auto count = static_cast<std::uint32_t>(ids.size());
    if (count == out.num_blocks) {
      out.sig = std::move(sig);
      out.sig_root = std::move(sroot);
      return;
    }
    out.block = std::move(next);
    out.num_blocks = count;
  }
}

}  // namespace

std::size_t count_classes(const RawDfa& raw) {
  Refinement r;
  refine(raw, r);
  return r.num_blocks;
}

Dfa minimize_raw(const RawDfa& raw) {
  Refinement r;
  refine(raw, r);
  // One representative per block, then breadth-first numbering.
  std::vector<State> rep(r.num_blocks, 0);
  std::vector<std::uint8_t> has_rep(r.num_blocks, 0);
  for (State s : r.states)
    if (!has_rep[r.block[s]]) has_rep[r.block[s]] = 1, rep[r.block[s]] = s;
  std::vector<std::vector<Edge>> block_edges(r.num_blocks);
  for (std::uint32_t b = 0; b < r.num_blocks; ++b)
    collect_edges(r.sig, r.sig_root[rep[b]], {}, block_edges[b]);

  constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  std::vector<std::uint32_t> order(r.num_blocks, kNone);
  std::vector<std::uint32_t> by_order;
  std::deque<std::uint32_t> queue{r.block[raw.initial]};
  order[r.block[raw.initial]] = 0;
  by_order.push_back(r.block[raw.initial]);
  while (!queue.empty()) {
    const std::uint32_t b = queue.front();
    queue.pop_front();
    for (const Edge& e : block_edges[b])
      if (order[e.target] == kNone) {
        order[e.target] = static_cast<std::uint32_t>(by_order.size());
        by_order.push_back(e.target);
        queue.push_back(e.target);
      }
  }
  std::vector<bool> accepting(r.num_blocks);
  std::vector<std::vector<Edge>> edges(r.num_blocks);
  for (std::uint32_t i = 0; i < r.num_blocks; ++i) {
    const std::uint32_t b = by_order[i];
    accepting[i] = raw.accepting[rep[b]] != 0;
    edges[i] = std::move(block_edges[b]);
    for (Edge& e : edges[i]) e.target = order[e.target];
  }
  return Dfa(raw.aps, 0, std::move(accepting), std::move(edges));
}

}  // namespace detail

namespace {
detail::RawDfa to_raw(const Dfa& dfa) {
  detail::RawDfa raw;
  raw.aps = dfa.aps();
  raw.initial = dfa.initial();
  for (State s = 0; s < dfa.num_states(); ++s) {
    raw.accepting.push_back(dfa.accepting(s) ? 1 : 0);
    raw.edges.emplace_back(dfa.edges(s).begin(), dfa.edges(s).end());
  }
  return raw;
}
}  // namespace

Dfa minimize(const Dfa& dfa) { return detail::minimize_raw(to_raw(dfa)); }

bool is_minimal(const Dfa& dfa) {
  return detail::count_classes(to_raw(dfa)) == dfa.num_states();
}

}  // namespace ltlmp::automaton
