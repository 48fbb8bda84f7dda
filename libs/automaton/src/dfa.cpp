// Explicit DFA: validation, step tables, distances, sink detection.
#include <ltlmp/automaton/dfa.hpp>

#include <algorithm>
#include <bit>
#include <deque>
#include <stdexcept>
#include <string>

#include "progression.hpp"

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
  if (lz_) return lz_->num_known_accepting();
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

std::optional<State> Dfa::sink() const noexcept {
  if (lz_) return lz_->false_state();
  return sink_;
}

std::uint32_t Dfa::distance(State s) const {
  if (!lz_) return distance_[s];
  if (lz_->is_false(s)) return kUnreachable;
  return accepting(s) ? 0 : 1;
}

Letter Dfa::support(State s) const {
  if (lz_) return lz_->support(s);
  return steppers_[s].support;
}

std::size_t Dfa::bytes() const noexcept {
  if (lz_) return lz_->bytes();
  return accepting_.capacity() + edge_begin_.capacity() * sizeof(std::uint32_t) + edge_list_.capacity() * sizeof(Edge) +
         distance_.capacity() * sizeof(std::uint32_t) + steppers_.capacity() * sizeof(Stepper) +
         table_.capacity() * sizeof(State) + mandatory_.capacity() * sizeof(Letter);
}

// Explicit: p is mandatory at q when no path from q to acceptance reads
// only letters with p false (backward search per proposition over the
// edges whose cube admits p = 0).
Letter Dfa::mandatory(State s) const {
  if (lz_) {
    const Letter all = aps_.size() == 64 ? ~Letter{0} : ((Letter{1} << aps_.size()) - 1);
    return accepting(s) ? 0 : lz_->mandatory(s) & all;
  }
  if (mandatory_.empty()) {
    const std::size_t n = num_states();
    std::vector<std::vector<std::pair<State, Cube>>> into(n);
    for (State q = 0; q < n; ++q)
      for (const Edge& e : edges(q)) into[e.target].emplace_back(q, e.cube);
    mandatory_.assign(n, 0);
    std::vector<std::uint8_t> ok(n);
    std::vector<State> stack;
    for (unsigned p = 0; p < aps_.size(); ++p) {
      const Letter bit = Letter{1} << p;
      std::fill(ok.begin(), ok.end(), 0);
      stack.clear();
      for (State q = 0; q < n; ++q)
        if (accepting(q)) ok[q] = 1, stack.push_back(q);
      while (!stack.empty()) {
        const State t = stack.back();
        stack.pop_back();
        for (const auto& [q, c] : into[t])
          if (!ok[q] && !(c.care & c.value & bit)) ok[q] = 1, stack.push_back(q);
      }
      for (State q = 0; q < n; ++q)
        if (!ok[q]) mandatory_[q] |= bit;
    }
  }
  return mandatory_[s];
}

std::vector<Letter> Dfa::clauses(State s) const {
  std::vector<Letter> out;
  if (accepting(s)) return out;
  if (lz_) {
    const Letter all = aps_.size() == 64 ? ~Letter{0} : ((Letter{1} << aps_.size()) - 1);
    for (Letter c : lz_->clauses(s)) out.push_back(c & all);
    return out;
  }
  for (Letter m = mandatory(s); m != 0; m &= m - 1) out.push_back(m & (~m + 1));
  return out;
}

Dfa make_on_the_fly(std::shared_ptr<detail::Progression> p) {
  Dfa d;
  d.aps_ = p->aps();
  d.initial_ = 0;
  d.lz_ = p.get();
  d.lazy_ = std::move(p);
  return d;
}

std::size_t Dfa::lazy_num_states() const noexcept { return lz_->num_states(); }
std::size_t Dfa::lazy_num_edges() const noexcept { return lz_->num_expanded_edges(); }
bool Dfa::lazy_accepting(State s) const { return lz_->accepting_on_the_fly(s); }
bool Dfa::lazy_is_sink(State s) const noexcept { return lz_->is_false(s); }
std::span<const Edge> Dfa::lazy_edges(State s) const {
  const std::vector<Edge>& es = lz_->edges(s);
  return {es.data(), es.size()};
}
State Dfa::lazy_step(State s, Letter l) const { return lz_->step(s, l); }

}  // namespace ltlmp::automaton
