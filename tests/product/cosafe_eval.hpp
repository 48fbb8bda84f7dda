#pragma once
// A direct evaluator of co-safe LTL on finite words, independent of the
// automata: a finite word is accepted when it satisfies the formula's negation
// normal form under the strong finite semantics (X needs a next letter, F and
// U need their witness inside the word). For co-safe formulas such a word is
// a good prefix: every infinite continuation satisfies the formula.

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <ltlmp/ltl/formula.hpp>

namespace testing {

using Word = std::vector<std::set<std::string>>;

inline bool holds(ltlmp::ltl::Formula f, const Word& w, std::size_t i) {
  using ltlmp::ltl::Op;
  const std::size_t n = w.size();
  switch (f.op()) {
    case Op::True: return true;
    case Op::False: return false;
    case Op::Ap: return i < n && w[i].count(f.ap_name()) > 0;
    case Op::Not:
      if (f[0].op() != Op::Ap) throw std::logic_error("not in NNF");
      return i < n && w[i].count(f[0].ap_name()) == 0;
    case Op::And:
      for (auto g : f.operands()) if (!holds(g, w, i)) return false;
      return true;
    case Op::Or:
      for (auto g : f.operands()) if (holds(g, w, i)) return true;
      return false;
    case Op::X: case Op::StrongX: return holds(f[0], w, i + 1);
    case Op::F:
      for (std::size_t j = i; j < n; ++j) if (holds(f[0], w, j)) return true;
      return false;
    case Op::U:
      for (std::size_t j = i; j < n; ++j) {
        if (holds(f[1], w, j)) return true;
        if (!holds(f[0], w, j)) return false;
      }
      return false;
    case Op::M:   // a M b = b U (a & b)
      for (std::size_t j = i; j < n; ++j) {
        if (holds(f[0], w, j) && holds(f[1], w, j)) return true;
        if (!holds(f[1], w, j)) return false;
      }
      return false;
    default: throw std::logic_error("not co-safe: " + f.to_string());
  }
}

inline bool good_prefix(ltlmp::ltl::Formula f, const Word& w) { return holds(ltlmp::ltl::nnf(f), w, 0); }

}  // namespace testing
