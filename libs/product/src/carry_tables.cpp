// The carry heuristic's tables (heuristic.hpp, detail::CarryCore): built
// once for every abstraction and node width from the task's tables and the
// distances under the weights in force.
#include <ltlmp/product/heuristic.hpp>

#include <algorithm>
#include <cmath>

namespace ltlmp::product::detail {

// H restricted to DFA paths whose edges touch none of the regions in `blocked`.
const double* CarryCore::avoiding(std::uint64_t blocked) const {
  for (const auto& [m, h] : avoid_cache_)
    if (m == blocked) return h.data();
  std::vector<double> h(H_.size(), kInf);
  for (std::size_t q = 0; q < h.size(); ++q)
    if (dfa_->accepting(static_cast<automaton::State>(q))) h[q] = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& de : dfa_edges_)
      if (!(de.touch & blocked) && h[de.target] + de.bound < h[de.from]) {
        h[de.from] = h[de.target] + de.bound;
        changed = true;
      }
  }
  avoid_cache_.emplace_back(blocked, std::move(h));
  return avoid_cache_.back().second.data();
}

void CarryCore::rebuild(const TaskTables& task, MoveTables tables, unsigned arms, std::uint64_t version,
                        bool integral_weights) {
  const automaton::Dfa& dfa = task.dfa();
  dfa_ = &dfa;
  version_ = version;
  integral_ = integral_weights;
  const std::uint32_t N = task.nodes(), L = task.locations(), O = task.objects();
  num_nodes_ = N;
  num_locations_ = L;
  num_objects_ = O;

  // Carry graphs, empty moves and d_in (distances.hpp).
  std::vector<std::vector<double>>& d = tables.carry;
  dmove_ = std::move(tables.move);
  d_in_ = std::move(tables.d_in);

  auto allowed = [&](std::uint32_t o, const automaton::Cube& c, std::uint32_t l) { return task.allowed(o, c, l); };

  const std::size_t Q = dfa.num_states();
  // Positions an object can have when a state is entered: all, or those
  // allowed by an incoming cube that needs the object somewhere.
  std::vector<std::vector<std::vector<bool>>> enter(Q, std::vector<std::vector<bool>>(O, std::vector<bool>(N, false)));
  std::vector<bool> enter_any(Q * O, false);
  for (std::uint32_t o = 0; o < O; ++o) enter_any[dfa.initial() * O + o] = true;
  for (automaton::State q = 0; q < Q; ++q)
    for (const auto& e : dfa.edges(static_cast<automaton::State>(q))) {
      if (e.target == q || dfa.is_sink(e.target)) continue;
      for (std::uint32_t o = 0; o < O; ++o) {
        if (!task.needs(o, e.cube)) { enter_any[e.target * O + o] = true; continue; }
        for (std::uint32_t l = 0; l < L; ++l)
          if (allowed(o, e.cube, l)) enter[e.target][o][l] = true;
      }
    }

  relevant_.clear();
  regions_.clear();
  dfa_edges_.clear();
  avoid_cache_.clear();
  bool regions_fit = L <= 64;
  auto region_of = [&](std::uint64_t bits) -> std::uint64_t {
    for (std::size_t i = 0; i < regions_.size(); ++i)
      if (regions_[i] == bits) return std::uint64_t{1} << i;
    if (regions_.size() == 64) { regions_fit = false; return 0; }
    regions_.push_back(bits);
    return std::uint64_t{1} << (regions_.size() - 1);
  };
  need_.clear();
  exits_.clear();
  exits_begin_.assign(1, 0);
  base_.assign(Q, kInf);
  std::vector<std::vector<std::pair<automaton::State, double>>> dfa_edges(Q);   // q -> (t, bound)
  std::vector<bool> is_relevant(O, false);
  for (automaton::State q = 0; q < Q; ++q) {
    if (dfa.accepting(q)) { base_[q] = 0; exits_begin_.push_back(static_cast<std::uint32_t>(exits_.size())); continue; }
    if (!dfa.is_sink(q))
      for (const auto& e : dfa.edges(q)) {
        if (e.target == q || dfa.is_sink(e.target)) continue;
        Exit x{e.target, static_cast<std::uint32_t>(need_.size()), 0};
        bool possible = true;
        double bound = 0;
        for (std::uint32_t o = 0; o < O && possible; ++o) {
          if (!task.needs(o, e.cube)) continue;   // no positive literal: grasping is free
          Need nd{o, std::vector<double>(N, kInf)};
          bool any = false;
          std::uint64_t bits = 0;
          for (std::uint32_t l = 0; l < L && regions_fit; ++l)
            if (allowed(o, e.cube, l)) bits |= std::uint64_t{1} << l;
          for (std::uint32_t a = 0; a < N; ++a)
            for (std::uint32_t l = 0; l < L; ++l)
              if (allowed(o, e.cube, l)) { nd.dist[a] = std::min(nd.dist[a], d[o][a * N + l]); any = true; }
          if (!any) { possible = false; break; }
          double m = kInf;
          for (std::uint32_t a = 0; a < N; ++a)
            if (enter_any[q * O + o] || (a < L && enter[q][o][a])) m = std::min(m, nd.dist[a]);
          bound += m;
          nd.least = m;
          if (regions_fit) x.touch |= region_of(bits);
          is_relevant[o] = true;
          need_.push_back(std::move(nd));
        }
        if (!possible) { need_.resize(x.need_begin); continue; }
        x.need_end = static_cast<std::uint32_t>(need_.size());

        exits_.push_back(x);
        dfa_edges[q].emplace_back(e.target, bound);
        dfa_edges_.push_back({q, e.target, bound, x.touch});
      }
    exits_begin_.push_back(static_cast<std::uint32_t>(exits_.size()));
  }
  for (std::uint32_t o = 0; o < O; ++o)
    if (is_relevant[o]) relevant_.push_back(o);
  is_relevant_ = is_relevant;

  // Must-grasp tables: for object o resting at l, the DFA states from which
  // acceptance is reachable along edges whose cubes agree with o at l
  // (backward search); the others are where o must be grasped.
  constrained_.clear();
  must_index_.assign(O, ~std::uint32_t{0});
  must_.clear();
  must_words_ = (Q + 63) / 64;
  if (approach_) {
    std::vector<bool> ok(Q);
    for (std::uint32_t o = 0; o < O; ++o) {
      bool constrained = false;
      for (automaton::State q = 0; q < Q && !constrained; ++q)
        for (const auto& e : dfa.edges(q))
          if (task.constrains(o, e.cube)) { constrained = true; break; }
      if (!constrained) continue;
      must_index_[o] = static_cast<std::uint32_t>(constrained_.size());
      constrained_.push_back(o);
      is_relevant_[o] = true;
      for (std::uint32_t l = 0; l < L; ++l) {
        task.reach_acceptance([&](const automaton::Cube& c) { return allowed(o, c, l); }, ok);
        const std::size_t base = must_.size();
        must_.resize(base + must_words_, 0);
        for (automaton::State q = 0; q < Q; ++q)
          if (!ok[q]) must_[base + (q >> 6)] |= std::uint64_t{1} << (q & 63);
      }
    }
    relevant_.clear();
    for (std::uint32_t o = 0; o < O; ++o)
      if (is_relevant_[o]) relevant_.push_back(o);
  }
  // kappa: the least weight of carrying an object no cube needs one step out
  // of a location of some region (docs/search.md, "Blocking").
  std::uint64_t all_regions = 0;
  for (std::uint64_t r : regions_) all_regions |= r;
  kappa_ = kInf;
  for (std::uint32_t o = 0; o < O; ++o) {
    if (is_relevant[o]) continue;
    for (std::uint32_t a = 0; a < L; ++a)
      if (all_regions >> a & 1)
        for (std::uint32_t b = 0; b < N; ++b)
          if (b != a) kappa_ = std::min(kappa_, d[o][a * N + b]);
  }
  block_ = blocking_ && regions_fit && !regions_.empty() && kappa_ > 0 && kappa_ < kInf;
  if (!block_) kappa_ = 0;
  cap_.clear();
  if (capacity_) build_capacity(d, task);
  double key_space = static_cast<double>(Q);
  for (unsigned k = 0; k < arms; ++k) key_space *= static_cast<double>(N) * (O + 1);
  for (std::size_t i = 0; i < relevant_.size(); ++i) key_space *= N;
  if (block_) key_space *= std::ldexp(1.0, static_cast<int>(regions_.size()));
  memoise_ = key_space < 1e18;

  // H: least bound to acceptance over the DFA (Bellman-Ford; DFAs are small).
  H_.assign(Q, kInf);
  for (automaton::State q = 0; q < Q; ++q)
    if (dfa.accepting(q)) H_[q] = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (automaton::State q = 0; q < Q; ++q)
      for (const auto& [t, b] : dfa_edges[q])
        if (H_[t] + b < H_[q]) { H_[q] = H_[t] + b; changed = true; }
  }
  memo_keys_.assign(1024, kEmpty);
  memo_vals_.assign(1024, 0.0);
  memo_plain_.assign(1024, 0.0);
  memo_size_ = 0;
  if (chains_) build_object_chains();
}

void CarryCore::build_object_chains() {
  // Bellman-Ford per object over the exits, as H_ over all needs.
  const std::size_t Q = H_.size();
  const automaton::Dfa& dfa = *dfa_;
  chain_.assign(relevant_.size() * Q, kInf);
  for (std::size_t r = 0; r < relevant_.size(); ++r) {
    const std::uint32_t o = relevant_[r];
    double* h = &chain_[r * Q];
    for (automaton::State q = 0; q < Q; ++q)
      if (dfa.accepting(q)) h[q] = 0;
    for (bool changed = true; changed;) {
      changed = false;
      for (automaton::State q = 0; q < Q; ++q)
        for (std::uint32_t k = exits_begin_[q]; k < exits_begin_[q + 1]; ++k) {
          const Exit& e = exits_[k];
          double b = 0;
          for (std::uint32_t j = e.need_begin; j < e.need_end; ++j)
            if (need_[j].object == o) b = need_[j].least;
          if (h[e.target] + b < h[q]) { h[q] = h[e.target] + b; changed = true; }
        }
    }
  }
}

void CarryCore::build_capacity(const std::vector<std::vector<double>>& d, const TaskTables& task) {
  const automaton::Dfa& dfa = *dfa_;
  const auto Q = static_cast<automaton::State>(dfa.num_states());
  const std::uint32_t L = num_locations_, N = num_nodes_, O = num_objects_;
  auto allowed = [&](std::uint32_t o, const automaton::Cube& c, Letter m) { return task.allowed_letter(o, c, m); };
  // An object is bound to a region when every cube with a positive literal
  // on it allows exactly that set of locations; free when no cube has one.
  std::vector<std::vector<bool>> region(O);   // by object: its one region, if bound
  std::vector<int> kind(O, 0);                // 0 free, 1 bound, 2 neither
  for (automaton::State q = 0; q < Q; ++q) {
    if (dfa.is_sink(q)) continue;
    for (const auto& e : dfa.edges(q)) {
      if (dfa.is_sink(e.target)) continue;
      for (std::uint32_t o = 0; o < O; ++o) {
        if (!task.needs(o, e.cube) || kind[o] == 2) continue;
        std::vector<bool> s(L);
        for (std::uint32_t l = 0; l < L; ++l) s[l] = allowed(o, e.cube, task.mask(o, l));
        if (kind[o] == 0) { kind[o] = 1; region[o] = std::move(s); }
        else if (region[o] != s) kind[o] = 2;
      }
    }
  }
  // Pairwise disjoint regions, first come first kept.
  std::vector<std::vector<bool>> regs;
  cap_of_loc_.assign(L, -1);
  bound_to_.assign(O, -1);
  for (std::uint32_t o = 0; o < O; ++o) {
    if (kind[o] == 0) { bound_to_[o] = kFree; continue; }
    if (kind[o] != 1) continue;
    std::int32_t idx = -1;
    for (std::size_t i = 0; i < regs.size(); ++i)
      if (regs[i] == region[o]) idx = static_cast<std::int32_t>(i);
    if (idx < 0) {
      bool disjoint = regs.size() < kMaxCapRegions;
      for (std::uint32_t l = 0; l < L && disjoint; ++l)
        if (region[o][l] && cap_of_loc_[l] >= 0) disjoint = false;
      if (!disjoint) continue;
      idx = static_cast<std::int32_t>(regs.size());
      regs.push_back(region[o]);
      for (std::uint32_t l = 0; l < L; ++l)
        if (region[o][l]) cap_of_loc_[l] = idx;
    }
    bound_to_[o] = idx;
  }
  // A bound object counts only where its carry distances are symmetric
  // (always under the initial weights): then a carry x -> y raises its
  // distance to r by at most d(y, x) = d(x, y), its weight. A changed
  // weight can make one direction cheaper; such an object counts nowhere.
  for (std::uint32_t o = 0; o < O; ++o) {
    if (bound_to_[o] < 0) continue;
    bool symmetric = true;
    for (std::uint32_t x = 0; x < N && symmetric; ++x)
      for (std::uint32_t y = x + 1; y < N && symmetric; ++y) symmetric = d[o][x * N + y] == d[o][y * N + x];
    if (!symmetric) bound_to_[o] = -1;
  }
  // kappa_r: the least weight, under the weights in force, that a departure
  // from r (grasped at r, next put down elsewhere) leaves to no other term:
  // for an object with no region its whole carry, min d(a, b) over a in r
  // and b outside it; for one bound to r the carries that move it away from
  // r, at least min over b outside r of d(b, r).
  std::vector<CapRegion> cap(regs.size(), CapRegion{0, kInf});
  for (std::size_t r = 0; r < regs.size(); ++r)
    for (std::uint32_t l = 0; l < L; ++l) cap[r].size += regs[r][l] ? 1 : 0;
  for (std::uint32_t o = 0; o < O; ++o) {
    const std::int32_t b = bound_to_[o];
    if (b == -1) continue;
    for (std::size_t r = 0; r < regs.size(); ++r) {
      if (b != kFree && b != static_cast<std::int32_t>(r)) continue;
      double k = kInf;
      for (std::uint32_t x = 0; x < L; ++x) {
        if (regs[r][x]) continue;
        for (std::uint32_t a = 0; a < L; ++a)
          if (regs[r][a]) k = std::min(k, b == kFree ? d[o][a * N + x] : d[o][x * N + a]);
      }
      cap[r].kappa = std::min(cap[r].kappa, k);
    }
  }
  // Must-visit tables for the bound objects: backward search from the
  // accepting states over edges a letter with the object outside its region
  // (elsewhere, or held: no proposition of it true) can take.
  visit_index_.assign(O, 0);
  visit_.clear();
  std::vector<bool> ok(Q);
  for (std::uint32_t o = 0; o < O; ++o) {
    if (bound_to_[o] < 0) continue;
    const auto& reg = regs[static_cast<std::size_t>(bound_to_[o])];
    auto outside = [&](const automaton::Cube& c) {
      if (allowed(o, c, 0)) return true;
      for (std::uint32_t l = 0; l < L; ++l)
        if (!reg[l] && allowed(o, c, task.mask(o, l))) return true;
      return false;
    };
    task.reach_acceptance(outside, ok);
    visit_index_[o] = static_cast<std::uint32_t>(visit_.size() / must_words_);
    visit_.resize(visit_.size() + must_words_, 0);
    for (automaton::State q = 0; q < Q; ++q)
      if (!ok[q]) visit_[visit_index_[o] * must_words_ + (q >> 6)] |= std::uint64_t{1} << (q & 63);
  }
  // Regions whose departures cost nothing uncounted, or cannot happen, are
  // left out (their objects count nowhere).
  std::vector<std::int32_t> renum(cap.size(), -1);
  for (std::size_t r = 0; r < cap.size(); ++r)
    if (cap[r].kappa > 0 && cap[r].kappa < kInf) {
      renum[r] = static_cast<std::int32_t>(cap_.size());
      cap_.push_back(cap[r]);
    }
  for (auto& c : cap_of_loc_)
    if (c >= 0) c = renum[static_cast<std::size_t>(c)];
  for (auto& b : bound_to_)
    if (b >= 0) b = renum[static_cast<std::size_t>(b)];
  bound_objects_.clear();
  to_region_.assign(std::size_t{O} * N, kInf);
  for (std::uint32_t o = 0; o < O && !cap_.empty(); ++o) {
    if (bound_to_[o] < 0) continue;
    bound_objects_.push_back(o);
    for (std::uint32_t x = 0; x < N; ++x)
      for (std::uint32_t a = 0; a < L; ++a)
        if (cap_of_loc_[a] == bound_to_[o]) to_region_[std::size_t{o} * N + x] = std::min(to_region_[std::size_t{o} * N + x], d[o][x * N + a]);
  }
  if (cap_.empty()) {
    cap_of_loc_.clear();
    bound_to_.clear();
    to_region_.clear();
  }
}

}  // namespace ltlmp::product::detail
