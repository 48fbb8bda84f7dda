// Explicit DFA: validation, step tables, distances, sink detection.
#include <ltlmp/automaton/dfa.hpp>

#include <algorithm>
#include <bit>
#include <deque>
#include <stdexcept>
#include <string>

namespace ltlmp::automaton {
namespace {

// Dense step tables for states reading at most this many propositions; a
// state reading more walks its edge list instead (rare: 2^16 letters).
constexpr unsigned kMaxTableBits = 16;
// Total budget of table entries (4 bytes each) across states.
constexpr std::size_t kMaxTableEntries = std::size_t{1} << 24;

std::uint64_t compress_portable(Letter l, Letter mask) {
  std::uint64_t out = 0;
  unsigned bit = 0;
  for (Letter m = mask; m != 0; m &= m - 1, ++bit)
    out |= static_cast<std::uint64_t>((l & m & (~m + 1)) != 0) << bit;
  return out;
}

Letter expand(std::uint64_t index, Letter mask) {
  Letter out = 0;
  unsigned bit = 0;
  for (Letter m = mask; m != 0; m &= m - 1, ++bit)
    if ((index >> bit) & 1u) out |= m & (~m + 1);
  return out;
}

}  // namespace

std::string_view to_string(Semantics s) noexcept {
  return s == Semantics::CoSafe ? "cosafe" : "ltlf";
}

Dfa::Dfa(std::vector<std::string> aps, State initial, std::vector<bool> accepting,
         std::vector<std::vector<Edge>> edges)
    : aps_(std::move(aps)), initial_(initial) {
  const std::size_t n = accepting.size();
  if (aps_.size() > kMaxAps)
    throw std::invalid_argument("DFA has " + std::to_string(aps_.size()) + " propositions; at most " +
                                std::to_string(kMaxAps) + " are supported");
  if (n == 0) throw std::invalid_argument("DFA has no states");
  if (edges.size() != n) throw std::invalid_argument("DFA edge lists do not match its states");
  if (initial >= n) throw std::invalid_argument("DFA initial state out of range");
  const Letter all = aps_.size() == 64 ? ~Letter{0} : ((Letter{1} << aps_.size()) - 1);
  accepting_.assign(accepting.begin(), accepting.end());
  edge_begin_.reserve(n + 1);
  for (std::size_t s = 0; s < n; ++s) {
    edge_begin_.push_back(static_cast<std::uint32_t>(edge_list_.size()));
    for (const Edge& e : edges[s]) {
      if (e.target >= n) throw std::invalid_argument("DFA edge target out of range");
      if ((e.cube.care & ~all) != 0 || (e.cube.value & ~e.cube.care) != 0)
        throw std::invalid_argument("DFA edge cube uses bits outside its propositions");
      edge_list_.push_back(e);
    }
  }
  edge_begin_.push_back(static_cast<std::uint32_t>(edge_list_.size()));
  build_steppers();
  find_sink();
  compute_distances();
}

std::optional<unsigned> Dfa::ap_index(std::string_view name) const noexcept {
  for (unsigned i = 0; i < aps_.size(); ++i)
    if (aps_[i] == name) return i;
  return std::nullopt;
}

std::size_t Dfa::num_accepting() const noexcept {
  return static_cast<std::size_t>(std::count(accepting_.begin(), accepting_.end(), std::uint8_t{1}));
}

void Dfa::build_steppers() {
  const std::size_t n = num_states();
  steppers_.assign(n, {});
  std::size_t budget = kMaxTableEntries;
  for (State s = 0; s < n; ++s) {
    Letter support = 0;
    for (const Edge& e : edges(s)) support |= e.cube.care;
    // Determinism and completeness: over the support, every letter lies in
    // exactly one cube. Checked exhaustively where the table is built.
    Stepper& st = steppers_[s];
    st.support = support;
    const unsigned bits = static_cast<unsigned>(std::popcount(support));
    if (bits > kMaxTableBits || (std::size_t{1} << bits) > budget) continue;
    const std::size_t size = std::size_t{1} << bits;
    budget -= size;
    st.table_offset = static_cast<std::uint32_t>(table_.size());
    table_.resize(table_.size() + size, kNoTable);
    for (const Edge& e : edges(s)) {
      // Enumerate the support letters inside the cube: the free bits.
      const Letter free = support & ~e.cube.care;
      const std::uint64_t free_count = std::uint64_t{1} << std::popcount(free);
      for (std::uint64_t k = 0; k < free_count; ++k) {
        const Letter l = e.cube.value | expand(k, free);
        State& slot = table_[st.table_offset + compress_portable(l, support)];
        if (slot != kNoTable)
          throw std::invalid_argument("DFA state " + std::to_string(s) + " is not deterministic: two edges share a letter");
        slot = e.target;
      }
    }
    for (std::size_t k = 0; k < size; ++k)
      if (table_[st.table_offset + k] == kNoTable)
        throw std::invalid_argument("DFA state " + std::to_string(s) + " is not complete: some letter has no edge");
  }
}

State Dfa::step_slow(State s, Letter l) const noexcept {
  for (const Edge& e : edges(s))
    if (e.cube.contains(l)) return e.target;
  return s;  // unreachable for a complete DFA
}

void Dfa::find_sink() {
  for (State s = 0; s < num_states(); ++s) {
    if (accepting(s)) continue;
    const auto es = edges(s);
    if (std::all_of(es.begin(), es.end(), [&](const Edge& e) { return e.target == s; }) && !es.empty()) {
      sink_ = s;
      return;
    }
  }
}

void Dfa::compute_distances() {
  const std::size_t n = num_states();
  std::vector<std::vector<State>> preds(n);
  for (State s = 0; s < n; ++s)
    for (const Edge& e : edges(s))
      if (e.target != s) preds[e.target].push_back(s);
  distance_.assign(n, kUnreachable);
  std::deque<State> queue;
  for (State s = 0; s < n; ++s)
    if (accepting(s)) distance_[s] = 0, queue.push_back(s);
  while (!queue.empty()) {
    const State t = queue.front();
    queue.pop_front();
    for (State p : preds[t])
      if (distance_[p] == kUnreachable) distance_[p] = distance_[t] + 1, queue.push_back(p);
  }
}

}  // namespace ltlmp::automaton
