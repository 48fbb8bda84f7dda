// Negation normal form and the co-safety witness.
//
// Negation swaps X and X[!]: under LTLf !X a = X[!] !a; under infinite-word
// (co-safe) semantics the two nexts coincide, so the swap is harmless there.
#include <unordered_map>

#include <ltlmp/ltl/formula.hpp>

namespace ltlmp::ltl {
namespace {

class Nnf {
 public:
  Formula operator()(Formula f, bool neg) {
    const std::uint64_t key = (static_cast<std::uint64_t>(f.id()) << 1) | (neg ? 1u : 0u);
    if (auto it = memo_.find(key); it != memo_.end()) return it->second;
    Formula r = compute(f, neg);
    memo_.emplace(key, r);
    return r;
  }

 private:
  Formula compute(Formula f, bool neg) {
    auto& self = *this;
    switch (f.op()) {
      case Op::True: return neg ? ff() : tt();
      case Op::False: return neg ? tt() : ff();
      case Op::Ap: return neg ? not_(f) : f;
      case Op::Not: return self(f[0], !neg);
      case Op::And:
      case Op::Or: {
        std::vector<Formula> ops;
        ops.reserve(f.arity());
        for (Formula g : f.operands()) ops.push_back(self(g, neg));
        return (f.op() == Op::And) != neg ? and_(std::move(ops)) : or_(std::move(ops));
      }
      case Op::Implies:  // !a | b
        return neg ? and_(self(f[0], false), self(f[1], true))
                   : or_(self(f[0], true), self(f[1], false));
      case Op::Equiv: {  // (a & b) | (!a & !b); negated: (a & !b) | (!a & b)
        Formula a = self(f[0], false), na = self(f[0], true);
        Formula b = self(f[1], false), nb = self(f[1], true);
        return neg ? or_(and_(a, nb), and_(na, b)) : or_(and_(a, b), and_(na, nb));
      }
      case Op::X: return neg ? strong_X(self(f[0], true)) : X(self(f[0], false));
      case Op::StrongX: return neg ? X(self(f[0], true)) : strong_X(self(f[0], false));
      case Op::F: return neg ? G(self(f[0], true)) : F(self(f[0], false));
      case Op::G: return neg ? F(self(f[0], true)) : G(self(f[0], false));
      case Op::U: return neg ? R(self(f[0], true), self(f[1], true)) : U(self(f[0], false), self(f[1], false));
      case Op::R: return neg ? U(self(f[0], true), self(f[1], true)) : R(self(f[0], false), self(f[1], false));
      case Op::W: return neg ? M(self(f[0], true), self(f[1], true)) : W(self(f[0], false), self(f[1], false));
      case Op::M: return neg ? W(self(f[0], true), self(f[1], true)) : M(self(f[0], false), self(f[1], false));
    }
    return f;
  }

  std::unordered_map<std::uint64_t, Formula> memo_;
};

std::optional<Formula> first_of(Formula f, bool (*bad)(Op)) {
  if (bad(f.op())) return f;
  for (Formula g : f.operands())
    if (auto r = first_of(g, bad)) return r;
  return std::nullopt;
}

}  // namespace

Formula nnf(Formula f) { return Nnf{}(f, false); }

std::optional<Formula> non_cosafe_subformula(Formula f) {
  if (f.is_syntactic_cosafe()) return std::nullopt;
  return first_of(nnf(f), [](Op op) { return op == Op::G || op == Op::R || op == Op::W; });
}

}  // namespace ltlmp::ltl
