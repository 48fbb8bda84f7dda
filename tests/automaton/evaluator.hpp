#pragma once
// An evaluator of LTL semantics written for the tests, independent of the
// automaton library: it walks the formula tree directly.
//
//  - holds_finite: LTLf over a finite non-empty word (weak X holds at the
//    last position, strong X[!] does not). With `all_strong`, every X is
//    strong: that is the "informative prefix" reading of a co-safe formula
//    (the word itself witnesses every eventuality).
//  - holds_lasso: infinite-word semantics on u v^omega, by fixpoints.
#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

#include <ltlmp/ltl/formula.hpp>

namespace ltlmp::test {

using Word = std::vector<std::uint64_t>;  // bit i: proposition aps[i] holds

class Evaluator {
 public:
  explicit Evaluator(std::vector<std::string> aps) : aps_(std::move(aps)) {}

  bool holds_finite(ltl::Formula f, const Word& w, bool all_strong = false) {
    memo_.clear();
    word_ = &w;
    strong_ = all_strong;
    return fin(f, 0);
  }

  bool holds_lasso(ltl::Formula f, const Word& prefix, const Word& loop) {
    Word w = prefix;
    w.insert(w.end(), loop.begin(), loop.end());
    const std::size_t m = w.size(), back = prefix.size();
    auto succ = [&](std::size_t i) { return i + 1 < m ? i + 1 : back; };
    std::unordered_map<const void*, std::vector<char>> val;
    std::function<const std::vector<char>&(ltl::Formula)> ev = [&](ltl::Formula g) -> const std::vector<char>& {
      if (auto it = val.find(g.node()); it != val.end()) return it->second;
      std::vector<char> v(m, 0);
      auto fix = [&](bool greatest, auto step) {
        std::fill(v.begin(), v.end(), greatest ? 1 : 0);
        for (std::size_t round = 0; round < 2 * m + 2; ++round)
          for (std::size_t k = m; k-- > 0;) v[k] = step(k) ? 1 : 0;
      };
      switch (g.op()) {
        case ltl::Op::True: std::fill(v.begin(), v.end(), 1); break;
        case ltl::Op::False: break;
        case ltl::Op::Ap: {
          const std::uint64_t bit = std::uint64_t{1} << index(g);
          for (std::size_t k = 0; k < m; ++k) v[k] = (w[k] & bit) ? 1 : 0;
          break;
        }
        case ltl::Op::Not: { const auto& a = ev(g[0]); for (std::size_t k = 0; k < m; ++k) v[k] = !a[k]; break; }
        case ltl::Op::And: case ltl::Op::Or: {
          const bool conj = g.op() == ltl::Op::And;
          for (std::size_t k = 0; k < m; ++k) v[k] = conj;
          for (ltl::Formula h : g.operands()) {
            const auto& a = ev(h);
            for (std::size_t k = 0; k < m; ++k) v[k] = conj ? (v[k] && a[k]) : (v[k] || a[k]);
          }
          break;
        }
        case ltl::Op::Implies: { const auto& a = ev(g[0]); const auto& b = ev(g[1]); for (std::size_t k = 0; k < m; ++k) v[k] = !a[k] || b[k]; break; }
        case ltl::Op::Equiv: { const auto& a = ev(g[0]); const auto& b = ev(g[1]); for (std::size_t k = 0; k < m; ++k) v[k] = a[k] == b[k]; break; }
        case ltl::Op::X: case ltl::Op::StrongX: { const auto& a = ev(g[0]); for (std::size_t k = 0; k < m; ++k) v[k] = a[succ(k)]; break; }
        case ltl::Op::F: { const auto& a = ev(g[0]); fix(false, [&](std::size_t k) { return a[k] || v[succ(k)]; }); break; }
        case ltl::Op::G: { const auto& a = ev(g[0]); fix(true, [&](std::size_t k) { return a[k] && v[succ(k)]; }); break; }
        case ltl::Op::U: { const auto& a = ev(g[0]); const auto& b = ev(g[1]); fix(false, [&](std::size_t k) { return b[k] || (a[k] && v[succ(k)]); }); break; }
        case ltl::Op::W: { const auto& a = ev(g[0]); const auto& b = ev(g[1]); fix(true, [&](std::size_t k) { return b[k] || (a[k] && v[succ(k)]); }); break; }
        case ltl::Op::R: { const auto& a = ev(g[0]); const auto& b = ev(g[1]); fix(true, [&](std::size_t k) { return b[k] && (a[k] || v[succ(k)]); }); break; }
        case ltl::Op::M: { const auto& a = ev(g[0]); const auto& b = ev(g[1]); fix(false, [&](std::size_t k) { return b[k] && (a[k] || v[succ(k)]); }); break; }
      }
      return val.emplace(g.node(), std::move(v)).first->second;
    };
    return ev(f)[0] != 0;
  }

 private:
  unsigned index(ltl::Formula a) const {
    for (unsigned i = 0; i < aps_.size(); ++i)
      if (aps_[i] == a.ap_name()) return i;
    return 63;
  }

  bool fin(ltl::Formula f, std::size_t i) {
    const std::size_t n = word_->size();
    if (i >= n) return false;  // callers never ask past the end
    const std::uint64_t key = static_cast<std::uint64_t>(f.id()) << 8 | i;
    if (auto it = memo_.find(key); it != memo_.end()) return it->second;
    bool r = false;
    const bool last = i + 1 == n;
    switch (f.op()) {
      case ltl::Op::True: r = true; break;
      case ltl::Op::False: r = false; break;
      case ltl::Op::Ap: r = ((*word_)[i] >> index(f)) & 1u; break;
      case ltl::Op::Not: r = !fin(f[0], i); break;
      case ltl::Op::And: r = true; for (ltl::Formula g : f.operands()) r = r && fin(g, i); break;
      case ltl::Op::Or: r = false; for (ltl::Formula g : f.operands()) r = r || fin(g, i); break;
      case ltl::Op::Implies: r = !fin(f[0], i) || fin(f[1], i); break;
      case ltl::Op::Equiv: r = fin(f[0], i) == fin(f[1], i); break;
      case ltl::Op::X: r = last ? !strong_ : fin(f[0], i + 1); break;
      case ltl::Op::StrongX: r = !last && fin(f[0], i + 1); break;
      case ltl::Op::F: for (std::size_t k = i; k < n && !r; ++k) r = fin(f[0], k); break;
      case ltl::Op::G: r = true; for (std::size_t k = i; k < n && r; ++k) r = fin(f[0], k); break;
      case ltl::Op::U:  // some k: b at k, a before
        for (std::size_t k = i; k < n; ++k) { if (fin(f[1], k)) { r = true; break; } if (!fin(f[0], k)) break; }
        break;
      case ltl::Op::W:
        r = true;
        for (std::size_t k = i; k < n; ++k) { if (fin(f[1], k)) break; if (!fin(f[0], k)) { r = false; break; } }
        break;
      case ltl::Op::M:  // b U (a & b)
        for (std::size_t k = i; k < n; ++k) { if (!fin(f[1], k)) break; if (fin(f[0], k)) { r = true; break; } }
        break;
      case ltl::Op::R:  // b W (a & b)
        r = true;
        for (std::size_t k = i; k < n; ++k) { if (!fin(f[1], k)) { r = false; break; } if (fin(f[0], k)) break; }
        break;
    }
    memo_.emplace(key, r);
    return r;
  }

  std::vector<std::string> aps_;
  const Word* word_ = nullptr;
  bool strong_ = false;
  std::unordered_map<std::uint64_t, bool> memo_;
};

}  // namespace ltlmp::test
