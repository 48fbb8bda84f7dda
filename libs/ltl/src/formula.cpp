// Hash-consing and the simplifying constructors.
//
// Rules applied at construction (all valid under both co-safe/infinite and
// LTLf semantics, which is why X false is kept: under LTLf it holds at the
// last position):
//   !true = false, !false = true, !!a = a
//   & and |: flattened, true/false absorbed, operands sorted by id and
//            deduplicated, a & !a = false, a | !a = true
//   X true = true, X[!] false = false
//   F true/false, G true/false, F F a = F a, G G a = G a
//   a U true = true, a U false = false, false U b = b, a U a = a, true U b = F b
//   a R false = false, a R true = true, true R b = b, a R a = a, false R b = G b
//   a W true = true, true W b = true, false W b = b, a W a = a, a W false = G a
//   a M false = false, false M b = false, true M b = b, a M a = a, a M true = F a
#include <algorithm>
#include <deque>
#include <mutex>
#include <unordered_map>

#include "node.hpp"

namespace ltlmp::ltl {
namespace {

struct Key {
  Op op;
  std::vector<const detail::Node*> operands;
  std::string name;
  bool operator==(const Key&) const = default;
};

struct KeyHash {
  std::size_t operator()(const Key& k) const noexcept {
    std::size_t h = std::hash<std::string>{}(k.name) ^ (static_cast<std::size_t>(k.op) * 0x9E3779B97F4A7C15ull);
    for (const auto* p : k.operands) h = (h ^ std::hash<const void*>{}(p)) * 0x100000001B3ull;
    return h;
  }
};

class Table {
 public:
  static Table& get() {
    static Table t;
    return t;
  }

  Formula make(Op op, std::vector<Formula> operands, std::string_view name = {}) {
    Key key{op, {}, std::string(name)};
    key.operands.reserve(operands.size());
    for (Formula f : operands) key.operands.push_back(f.node());
    std::lock_guard lock(mutex_);
    auto it = map_.find(key);
    if (it != map_.end()) return Formula(it->second);
    detail::Node& n = nodes_.emplace_back();
    n.op = op;
    n.id = static_cast<std::uint32_t>(nodes_.size() - 1);
    n.operands = std::move(operands);
    n.name = key.name;
    classify(n);
    map_.emplace(std::move(key), &n);
    return Formula(&n);
  }

 private:
  static void classify(detail::Node& n) {
    const auto& o = n.operands;
    auto all = [&](bool detail::Node::*flag) {
      return std::all_of(o.begin(), o.end(), [&](Formula f) { return f.node()->*flag; });
    };
    bool g = all(&detail::Node::guarantee), gn = all(&detail::Node::guarantee_neg);
    bool s = all(&detail::Node::safety), sn = all(&detail::Node::safety_neg);
    n.boolean = all(&detail::Node::boolean);
    switch (n.op) {
      case Op::True: case Op::False: case Op::Ap: break;
      case Op::Not:
        std::swap(g, gn);
        std::swap(s, sn);
        break;
      case Op::And: case Op::Or: break;
      case Op::Implies: {  // !a | b
        const auto* a = o[0].node();
        const auto* b = o[1].node();
        g = a->guarantee_neg && b->guarantee;
        gn = a->guarantee && b->guarantee_neg;
        s = a->safety_neg && b->safety;
        sn = a->safety && b->safety_neg;
        break;
      }
      case Op::Equiv:  // both polarities of both sides occur in the NNF
        g = gn = g && gn;
        s = sn = s && sn;
        break;
      // Under LTLf X[!] a demands a next letter, so it is no safety formula
      // (and neither is !X a = X[!] !a).
      case Op::X: n.boolean = false; sn = false; break;
      case Op::StrongX: n.boolean = false; s = false; break;
      case Op::F: n.boolean = false; gn = false; s = false; break;
      case Op::G: n.boolean = false; g = false; sn = false; break;
      case Op::U: n.boolean = false; gn = false; s = false; break;
      case Op::M: n.boolean = false; gn = false; s = false; break;
      case Op::R: n.boolean = false; g = false; sn = false; break;
      case Op::W: n.boolean = false; g = false; sn = false; break;
    }
    n.guarantee = g;
    n.guarantee_neg = gn;
    n.safety = s;
    n.safety_neg = sn;
    n.size = 1;
    for (Formula f : o) n.size += f.size();
    if (n.op == Op::Ap) {
      n.aps.push_back(Formula(&n));
    } else {
      for (Formula f : o) n.aps.insert(n.aps.end(), f.aps().begin(), f.aps().end());
      std::sort(n.aps.begin(), n.aps.end(), [](Formula a, Formula b) { return a.ap_name() < b.ap_name(); });
      n.aps.erase(std::unique(n.aps.begin(), n.aps.end()), n.aps.end());
    }
  }

  std::mutex mutex_;
  std::deque<detail::Node> nodes_;   // stable addresses
  std::unordered_map<Key, const detail::Node*, KeyHash> map_;
};

Formula make(Op op, std::vector<Formula> operands) {
  return Table::get().make(op, std::move(operands));
}

bool complementary(Formula a, Formula b) {
  return (a.op() == Op::Not && a[0] == b) || (b.op() == Op::Not && b[0] == a);
}

// Shared body of and_/or_: `unit` is the neutral constant, `zero` absorbs.
Formula nary(Op op, std::vector<Formula> fs) {
  const Op unit = op == Op::And ? Op::True : Op::False;
  const Op zero = op == Op::And ? Op::False : Op::True;
  std::vector<Formula> flat;
  flat.reserve(fs.size());
  for (Formula f : fs) {
    if (f.op() == zero) return f;
    if (f.op() == unit) continue;
    if (f.op() == op) {
      flat.insert(flat.end(), f.operands().begin(), f.operands().end());
    } else {
      flat.push_back(f);
    }
  }
  std::sort(flat.begin(), flat.end(), [](Formula a, Formula b) { return a.id() < b.id(); });
  flat.erase(std::unique(flat.begin(), flat.end()), flat.end());
  for (Formula f : flat)
    if (f.op() == Op::Not && std::binary_search(flat.begin(), flat.end(), f[0],
                                                [](Formula a, Formula b) { return a.id() < b.id(); }))
      return op == Op::And ? ff() : tt();
  if (flat.empty()) return op == Op::And ? tt() : ff();
  if (flat.size() == 1) return flat[0];
  return make(op, std::move(flat));
}

}  // namespace

Formula::Formula() : n_(tt().node()) {}
Op Formula::op() const noexcept { return n_->op; }
std::size_t Formula::arity() const noexcept { return n_->operands.size(); }
Formula Formula::operator[](std::size_t i) const noexcept { return n_->operands[i]; }
std::span<const Formula> Formula::operands() const noexcept { return n_->operands; }
const std::string& Formula::ap_name() const noexcept { return n_->name; }
std::uint32_t Formula::id() const noexcept { return n_->id; }
std::size_t Formula::size() const noexcept { return n_->size; }
bool Formula::is_boolean() const noexcept { return n_->boolean; }
bool Formula::is_syntactic_cosafe() const noexcept { return n_->guarantee; }
bool Formula::is_syntactic_safety() const noexcept { return n_->safety; }
std::span<const Formula> Formula::aps() const noexcept { return n_->aps; }
bool operator<(Formula a, Formula b) noexcept { return a.id() < b.id(); }

Formula tt() {
  static const Formula t = Table::get().make(Op::True, {});
  return t;
}
Formula ff() {
  static const Formula f = Table::get().make(Op::False, {});
  return f;
}
Formula ap(std::string_view name) { return Table::get().make(Op::Ap, {}, name); }

Formula not_(Formula f) {
  if (f.is_true()) return ff();
  if (f.is_false()) return tt();
  if (f.op() == Op::Not) return f[0];
  return make(Op::Not, {f});
}

Formula and_(std::vector<Formula> fs) { return nary(Op::And, std::move(fs)); }
Formula or_(std::vector<Formula> fs) { return nary(Op::Or, std::move(fs)); }

Formula implies(Formula a, Formula b) {
  if (a.is_true()) return b;
  if (a.is_false() || b.is_true()) return tt();
  if (b.is_false()) return not_(a);
  if (a == b) return tt();
  return make(Op::Implies, {a, b});
}

Formula equiv(Formula a, Formula b) {
  if (a == b) return tt();
  if (complementary(a, b)) return ff();
  if (a.is_true()) return b;
  if (b.is_true()) return a;
  if (a.is_false()) return not_(b);
  if (b.is_false()) return not_(a);
  if (b < a) std::swap(a, b);
  return make(Op::Equiv, {a, b});
}

Formula X(Formula f) {
  if (f.is_true()) return f;
  return make(Op::X, {f});
}
Formula strong_X(Formula f) {
  if (f.is_false()) return f;
  return make(Op::StrongX, {f});
}
Formula F(Formula f) {
  if (f.is_constant() || f.op() == Op::F) return f;
  return make(Op::F, {f});
}
Formula G(Formula f) {
  if (f.is_constant() || f.op() == Op::G) return f;
  return make(Op::G, {f});
}
Formula U(Formula a, Formula b) {
  if (b.is_constant() || a.is_false() || a == b) return b;
  if (a.is_true()) return F(b);
  return make(Op::U, {a, b});
}
Formula R(Formula a, Formula b) {
  if (b.is_constant() || a.is_true() || a == b) return b;
  if (a.is_false()) return G(b);
  return make(Op::R, {a, b});
}
Formula W(Formula a, Formula b) {
  if (b.is_true() || a.is_true()) return tt();
  if (a.is_false() || a == b) return b;
  if (b.is_false()) return G(a);
  return make(Op::W, {a, b});
}
Formula M(Formula a, Formula b) {
  if (b.is_false() || a.is_false()) return ff();
  if (a.is_true() || a == b) return b;
  if (b.is_true()) return F(a);
  return make(Op::M, {a, b});
}

}  // namespace ltlmp::ltl
