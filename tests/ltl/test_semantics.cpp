// Semantic checks with an evaluator written here (LTLf: LTL over finite,
// non-empty words, where X is the weak and X[!] the strong next):
//  - a random syntax tree, written out fully parenthesised in randomly chosen
//    spellings, parses to a formula with the tree's meaning (so neither the
//    parser nor the simplifying constructors change the meaning);
//  - nnf(f) has the meaning of f.
// Every construction-time rule is claimed valid under LTLf (formula.cpp).
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "helpers.hpp"

using namespace ltlmp::ltl;
using namespace ltlmp::ltl::test;

namespace {

using Word = std::vector<unsigned>;  // bit i: proposition i holds

// A syntax tree that no constructor has simplified.
struct Tree {
  enum Kind { True, False, Ap, Not, X, SX, F, G, And, Or, Implies, Equiv, U, R, W, M } kind;
  unsigned ap = 0;
  std::unique_ptr<Tree> l, r;
};

constexpr unsigned kAps = 3;
const char* const kApNames[kAps] = {"p", "q", "r.s@t"};

std::unique_ptr<Tree> random_tree(std::mt19937& rng, int depth) {
  auto t = std::make_unique<Tree>();
  std::uniform_int_distribution<int> pick(0, depth <= 0 ? 2 : 15);
  int k = pick(rng);
  if (k <= 2) {
    const int leaf = std::uniform_int_distribution<int>(0, 9)(rng);
    t->kind = leaf == 0 ? Tree::True : leaf == 1 ? Tree::False : Tree::Ap;
    t->ap = std::uniform_int_distribution<unsigned>(0, kAps - 1)(rng);
    return t;
  }
  t->kind = static_cast<Tree::Kind>(k);
  t->l = random_tree(rng, depth - 1);
  if (k >= Tree::And) t->r = random_tree(rng, depth - 1);
  return t;
}

template <std::size_t N>
const char* one_of(std::mt19937& rng, const char* const (&options)[N]) {
  return options[std::uniform_int_distribution<std::size_t>(0, N - 1)(rng)];
}

// Fully parenthesised text in a random spelling of each operator.
std::string write(const Tree& t, std::mt19937& rng) {
  static const char* const kTrue[] = {"true", "1"};
  static const char* const kFalse[] = {"false", "0"};
  static const char* const kNot[] = {"!", "~", "! "};
  static const char* const kF[] = {"F", "<>", "F "};
  static const char* const kG[] = {"G", "[]", "G "};
  static const char* const kAnd[] = {" & ", "&", " && ", " /\\ "};
  static const char* const kOr[] = {" | ", "|", " || ", " \\/ "};
  static const char* const kImp[] = {" -> ", "->", " => "};
  static const char* const kEqv[] = {" <-> ", "<->", " <=> "};
  auto paren = [&](const Tree& s) { return "(" + write(s, rng) + ")"; };
  switch (t.kind) {
    case Tree::True: return one_of(rng, kTrue);
    case Tree::False: return one_of(rng, kFalse);
    case Tree::Ap: {
      const std::string name = kApNames[t.ap];
      return std::uniform_int_distribution<int>(0, 3)(rng) == 0 ? "\"" + name + "\"" : name;
    }
    case Tree::Not: return one_of(rng, kNot) + paren(*t.l);
    case Tree::X: return "X" + paren(*t.l);
    case Tree::SX: return "X[!]" + paren(*t.l);
    case Tree::F: return one_of(rng, kF) + paren(*t.l);
    case Tree::G: return one_of(rng, kG) + paren(*t.l);
    case Tree::And: return paren(*t.l) + one_of(rng, kAnd) + paren(*t.r);
    case Tree::Or: return paren(*t.l) + one_of(rng, kOr) + paren(*t.r);
    case Tree::Implies: return paren(*t.l) + one_of(rng, kImp) + paren(*t.r);
    case Tree::Equiv: return paren(*t.l) + one_of(rng, kEqv) + paren(*t.r);
    case Tree::U: return paren(*t.l) + " U " + paren(*t.r);
    case Tree::R: return paren(*t.l) + " R " + paren(*t.r);
    case Tree::W: return paren(*t.l) + " W " + paren(*t.r);
    case Tree::M: return paren(*t.l) + " M " + paren(*t.r);
  }
  return "?";
}

// LTLf semantics of the tree at position i of w (0 <= i < w.size()).
bool holds(const Tree& t, const Word& w, std::size_t i) {
  const std::size_t n = w.size();
  auto l = [&](std::size_t j) { return holds(*t.l, w, j); };
  auto r = [&](std::size_t j) { return holds(*t.r, w, j); };
  switch (t.kind) {
    case Tree::True: return true;
    case Tree::False: return false;
    case Tree::Ap: return (w[i] >> t.ap) & 1u;
    case Tree::Not: return !l(i);
    case Tree::X: return i + 1 >= n || l(i + 1);
    case Tree::SX: return i + 1 < n && l(i + 1);
    case Tree::F:
      for (std::size_t j = i; j < n; ++j)
        if (l(j)) return true;
      return false;
    case Tree::G:
      for (std::size_t j = i; j < n; ++j)
        if (!l(j)) return false;
      return true;
    case Tree::And: return l(i) && r(i);
    case Tree::Or: return l(i) || r(i);
    case Tree::Implies: return !l(i) || r(i);
    case Tree::Equiv: return l(i) == r(i);
    case Tree::U: case Tree::M:  // M: b U (a & b)
      for (std::size_t j = i; j < n; ++j) {
        if (t.kind == Tree::U ? r(j) : (l(j) && r(j))) return true;
        if (!(t.kind == Tree::U ? l(j) : r(j))) return false;
      }
      return false;
    case Tree::R: case Tree::W:  // R: b W (a & b);  W: a U b | G a
      for (std::size_t j = i; j < n; ++j) {
        if (t.kind == Tree::R ? (l(j) && r(j)) : r(j)) return true;
        if (!(t.kind == Tree::R ? r(j) : l(j))) return false;
      }
      return true;
  }
  return false;
}

// LTLf semantics of a Formula, by name of its propositions.
bool holds(Formula f, const Word& w, std::size_t i) {
  const std::size_t n = w.size();
  auto sub = [&](std::size_t k, std::size_t j) { return holds(f[k], w, j); };
  switch (f.op()) {
    case Op::True: return true;
    case Op::False: return false;
    case Op::Ap:
      for (unsigned k = 0; k < kAps; ++k)
        if (f.ap_name() == kApNames[k]) return (w[i] >> k) & 1u;
      FAIL("unknown proposition " << f.ap_name());
      return false;
    case Op::Not: return !sub(0, i);
    case Op::X: return i + 1 >= n || sub(0, i + 1);
    case Op::StrongX: return i + 1 < n && sub(0, i + 1);
    case Op::F:
      for (std::size_t j = i; j < n; ++j)
        if (sub(0, j)) return true;
      return false;
    case Op::G:
      for (std::size_t j = i; j < n; ++j)
        if (!sub(0, j)) return false;
      return true;
    case Op::And:
      for (std::size_t k = 0; k < f.arity(); ++k)
        if (!sub(k, i)) return false;
      return true;
    case Op::Or:
      for (std::size_t k = 0; k < f.arity(); ++k)
        if (sub(k, i)) return true;
      return false;
    case Op::Implies: return !sub(0, i) || sub(1, i);
    case Op::Equiv: return sub(0, i) == sub(1, i);
    case Op::U:
      for (std::size_t j = i; j < n; ++j) {
        if (sub(1, j)) return true;
        if (!sub(0, j)) return false;
      }
      return false;
    case Op::M:
      for (std::size_t j = i; j < n; ++j) {
        if (sub(0, j) && sub(1, j)) return true;
        if (!sub(1, j)) return false;
      }
      return false;
    case Op::R:
      for (std::size_t j = i; j < n; ++j) {
        if (sub(0, j) && sub(1, j)) return true;
        if (!sub(1, j)) return false;
      }
      return true;
    case Op::W:
      for (std::size_t j = i; j < n; ++j) {
        if (sub(1, j)) return true;
        if (!sub(0, j)) return false;
      }
      return true;
  }
  return false;
}

Word random_word(std::mt19937& rng) {
  Word w(std::uniform_int_distribution<std::size_t>(1, 6)(rng));
  for (unsigned& l : w) l = std::uniform_int_distribution<unsigned>(0, (1u << kAps) - 1)(rng);
  return w;
}

}  // namespace

TEST_CASE("parsing and simplification preserve LTLf meaning", "[semantics][random]") {
  std::mt19937 rng(2013);
  int pairs = 0;
  for (int i = 0; i < 3000; ++i) {
    auto tree = random_tree(rng, 1 + i % 5);
    const std::string text = write(*tree, rng);
    ParseResult r = parse(text);
    INFO("text: " << text << "\n" << r.error_report());
    REQUIRE(r.ok());
    const Formula f = *r.formula;
    INFO("parsed: " << f.to_string());
    for (int k = 0; k < 8; ++k, ++pairs) {
      const Word w = random_word(rng);
      REQUIRE(holds(f, w, 0) == holds(*tree, w, 0));
    }
  }
  CHECK(pairs == 24000);
}

TEST_CASE("NNF preserves LTLf meaning", "[semantics][nnf][random]") {
  std::mt19937 rng(1977);
  for (int i = 0; i < 3000; ++i) {
    auto tree = random_tree(rng, 1 + i % 5);
    const Formula f = must_parse(write(*tree, rng));
    const Formula n = nnf(f);
    const Formula nn = nnf(not_(f));
    INFO("f: " << f.to_string() << "\nnnf: " << n.to_string() << "\nnnf(!f): " << nn.to_string());
    for (int k = 0; k < 8; ++k) {
      const Word w = random_word(rng);
      const bool v = holds(f, w, 0);
      REQUIRE(holds(n, w, 0) == v);
      REQUIRE(holds(nn, w, 0) == !v);
    }
  }
}

TEST_CASE("semantic spot checks of the evaluator", "[semantics]") {
  // p=1, q=2: guard against an evaluator that agrees with a buggy library.
  const Word w{1, 1, 2};
  CHECK(holds(must_parse("p U q"), w, 0));
  CHECK(!holds(must_parse("q U p"), Word{0, 1}, 0));
  CHECK(holds(must_parse("X X q"), w, 0));
  CHECK(holds(must_parse("X X X q"), w, 0));        // weak next at the end
  CHECK(!holds(must_parse("X X X[!] q"), w, 0));    // strong next at the end
  CHECK(holds(must_parse("G(p | q)"), w, 0));
  CHECK(!holds(must_parse("G p"), w, 0));
  CHECK(holds(must_parse("q R p"), Word{1, 1}, 0));  // G p on a finite word
  CHECK(!holds(must_parse("q M p"), Word{1, 1}, 0));
  CHECK(holds(must_parse("q M p"), Word{1, 3}, 0));
  CHECK(holds(must_parse("p W q"), Word{1, 1}, 0));
  CHECK(!holds(must_parse("p U q"), Word{1, 1}, 0));
}
