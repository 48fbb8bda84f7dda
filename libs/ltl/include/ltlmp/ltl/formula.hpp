#pragma once
// Immutable, hash-consed LTL formulas behind a cheap value handle.
//
// Every distinct formula exists once per process, so equality is pointer
// equality, hashing is free, and properties (syntactic co-safety, the set of
// propositions) are computed once when the node is made. Nodes are interned
// for the life of the process, like symbols: a planner builds a handful of
// formulas, and handles never dangle.
//
// Constructors simplify as they build (flattening, ordering and
// deduplication of & and | operands, absorption of true/false, F F a = F a,
// ...), which is what keeps formula progression finite.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ltlmp::ltl {

enum class Op : std::uint8_t {
  True, False, Ap,
  Not, X, StrongX, F, G,          // unary
  And, Or,                        // n-ary, operands sorted and unique
  Implies, Equiv,                 // binary
  U, R, W, M,                     // binary temporal
};

namespace detail { struct Node; }

class Formula {
 public:
  Formula();  // true

  Op op() const noexcept;
  // Operands: 0 for constants and atoms, 1 for unary, 2 for binary, >= 2 for
  // And/Or.
  std::size_t arity() const noexcept;
  Formula operator[](std::size_t i) const noexcept;
  std::span<const Formula> operands() const noexcept;
  // Name of an atomic proposition (only for Op::Ap).
  const std::string& ap_name() const noexcept;

  // Unique per distinct formula; stable within a process.
  std::uint32_t id() const noexcept;
  // Number of nodes of the formula as a tree.
  std::size_t size() const noexcept;

  bool is_constant() const noexcept { return op() == Op::True || op() == Op::False; }
  bool is_true() const noexcept { return op() == Op::True; }
  bool is_false() const noexcept { return op() == Op::False; }
  // Purely propositional (no temporal operator).
  bool is_boolean() const noexcept;
  // Syntactically co-safe: its negation normal form uses no G, R or W.
  bool is_syntactic_cosafe() const noexcept;
  // Syntactic safety: its negation normal form uses no F, U, M or strong X.
  bool is_syntactic_safety() const noexcept;
  // Atomic propositions occurring in the formula, sorted by name.
  std::span<const Formula> aps() const noexcept;

  // Spot-style text that parse() reads back to the same formula.
  std::string to_string() const;

  friend bool operator==(Formula a, Formula b) noexcept { return a.n_ == b.n_; }
  // Arbitrary but deterministic within a process.
  friend bool operator<(Formula a, Formula b) noexcept;

  const detail::Node* node() const noexcept { return n_; }
  explicit Formula(const detail::Node* n) noexcept : n_(n) {}

 private:
  const detail::Node* n_;
};

// --- constructors (all simplify; see formula.cpp for the rules) ------------
Formula tt();
Formula ff();
Formula ap(std::string_view name);
Formula not_(Formula f);
Formula and_(std::vector<Formula> fs);
Formula or_(std::vector<Formula> fs);
inline Formula and_(Formula a, Formula b) { return and_(std::vector<Formula>{a, b}); }
inline Formula or_(Formula a, Formula b) { return or_(std::vector<Formula>{a, b}); }
Formula implies(Formula a, Formula b);
Formula equiv(Formula a, Formula b);
Formula X(Formula f);
Formula strong_X(Formula f);
Formula F(Formula f);
Formula G(Formula f);
Formula U(Formula a, Formula b);
Formula R(Formula a, Formula b);
Formula W(Formula a, Formula b);
Formula M(Formula a, Formula b);

// Negation normal form: only And/Or/X/X[!]/F/G/U/R/W/M above literals
// (atoms and negated atoms); -> and <-> are expanded.
Formula nnf(Formula f);

// The first sub-formula (in a left-to-right walk of the NNF) whose operator
// keeps `f` from being syntactically co-safe (a G, R or W), or nothing.
// Returned in NNF, as the co-safety check sees it.
std::optional<Formula> non_cosafe_subformula(Formula f);

}  // namespace ltlmp::ltl

template <>
struct std::hash<ltlmp::ltl::Formula> {
  std::size_t operator()(ltlmp::ltl::Formula f) const noexcept {
    return std::hash<const void*>{}(f.node());
  }
};
