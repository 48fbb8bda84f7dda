// Hash-consing, construction-time simplification, the printer round trip,
// NNF, syntactic classes and aps().
#include <algorithm>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "helpers.hpp"

using namespace ltlmp::ltl;
using namespace ltlmp::ltl::test;

TEST_CASE("hash-consing: equal formulas are one node", "[formula]") {
  for (const char* text : {"a", "F a", "a U b", "F(a & F(b | !c))", "G F a -> X[!] b <-> c W d",
                           "\"drink 1 at bar\" M obj@label"}) {
    INFO(text);
    Formula f = must_parse(text), g = must_parse(text);
    CHECK(f == g);
    CHECK(f.node() == g.node());
    CHECK(f.id() == g.id());
    CHECK(std::hash<Formula>{}(f) == std::hash<Formula>{}(g));
  }
  CHECK(ap("a") == ap(std::string("a")));
  CHECK(ap("a") != ap("b"));
  CHECK(F(a()) == F(ap("a")));
  CHECK(U(a(), b()) != U(b(), a()));
  CHECK(must_parse("a & b") == must_parse("b & a"));
  CHECK(must_parse("a <-> b") == must_parse("b <-> a"));
  CHECK(Formula() == tt());
  CHECK(must_parse("a").size() == 1);
  CHECK(must_parse("F(a & b)").size() == 4);
}

TEST_CASE("operands and accessors", "[formula]") {
  Formula f = must_parse("a U (b | c)");
  REQUIRE(f.op() == Op::U);
  REQUIRE(f.arity() == 2);
  CHECK(f[0] == a());
  CHECK(f[1] == or_(b(), c()));
  CHECK(f.operands().size() == 2);
  CHECK(a().arity() == 0);
  CHECK(tt().arity() == 0);
  CHECK(F(a()).arity() == 1);
  CHECK(tt().is_constant());
  CHECK(ff().is_constant());
  CHECK(!a().is_constant());
  CHECK(must_parse("a & !b | c").is_boolean());
  CHECK(!must_parse("a & X b").is_boolean());
  CHECK(!must_parse("a U b").is_boolean());
}

TEST_CASE("simplification: boolean", "[formula][simplify]") {
  const Formula aa = a(), bb = b(), cc = c();
  CHECK(not_(tt()) == ff());
  CHECK(not_(ff()) == tt());
  CHECK(not_(not_(aa)) == aa);
  // Flattening, ordering, deduplication.
  Formula abc = and_({aa, bb, cc});
  CHECK(abc.op() == Op::And);
  CHECK(abc.arity() == 3);
  CHECK(and_(and_(aa, bb), cc) == abc);
  CHECK(and_(aa, and_(bb, cc)) == abc);
  CHECK(and_({cc, bb, aa}) == abc);
  CHECK(and_({aa, bb, aa, cc, bb}) == abc);
  CHECK(and_(aa, aa) == aa);
  CHECK(or_(aa, aa) == aa);
  CHECK(or_(or_(aa, bb), or_(cc, aa)) == or_({aa, bb, cc}));
  CHECK(must_parse("a & b & a & (c & b)") == abc);
  for (std::size_t i = 1; i < abc.arity(); ++i) CHECK(abc[i - 1].id() < abc[i].id());
  // Mixed nesting is kept.
  CHECK(and_(aa, or_(bb, cc)).arity() == 2);
  // true/false absorption.
  CHECK(and_(aa, tt()) == aa);
  CHECK(and_(aa, ff()) == ff());
  CHECK(or_(aa, ff()) == aa);
  CHECK(or_(aa, tt()) == tt());
  CHECK(and_(std::vector<Formula>{}) == tt());
  CHECK(or_(std::vector<Formula>{}) == ff());
  CHECK(and_({tt(), tt()}) == tt());
  CHECK(or_({ff(), ff()}) == ff());
  CHECK(and_({aa}) == aa);
  // Complements.
  CHECK(and_(aa, not_(aa)) == ff());
  CHECK(or_(aa, not_(aa)) == tt());
  CHECK(must_parse("a & b & !a") == ff());
  CHECK(must_parse("b | !a | c | a") == tt());
  CHECK(must_parse("F a & !F a") == ff());
  // The complement test looks at the flattened operands: a & b & !(a & b)
  // is not recognised (a missed simplification, not a wrong one).
  CHECK(must_parse("(a | b) & !(a | b)") == ff());
  // -> and <->.
  CHECK(implies(tt(), aa) == aa);
  CHECK(implies(ff(), aa) == tt());
  CHECK(implies(aa, tt()) == tt());
  CHECK(implies(aa, ff()) == not_(aa));
  CHECK(implies(aa, aa) == tt());
  CHECK(implies(aa, bb).op() == Op::Implies);
  CHECK(equiv(aa, aa) == tt());
  CHECK(equiv(aa, not_(aa)) == ff());
  CHECK(equiv(not_(aa), aa) == ff());
  CHECK(equiv(tt(), aa) == aa);
  CHECK(equiv(aa, tt()) == aa);
  CHECK(equiv(ff(), aa) == not_(aa));
  CHECK(equiv(aa, ff()) == not_(aa));
  CHECK(equiv(aa, bb) == equiv(bb, aa));
  CHECK(equiv(tt(), ff()) == ff());
}

TEST_CASE("simplification: temporal", "[formula][simplify]") {
  const Formula aa = a(), bb = b();
  CHECK(X(tt()) == tt());
  CHECK(X(ff()) != ff());  // under LTLf, X false holds at the last position
  CHECK(X(ff()).op() == Op::X);
  CHECK(strong_X(ff()) == ff());
  CHECK(strong_X(tt()).op() == Op::StrongX);
  CHECK(F(tt()) == tt());
  CHECK(F(ff()) == ff());
  CHECK(G(tt()) == tt());
  CHECK(G(ff()) == ff());
  CHECK(F(F(aa)) == F(aa));
  CHECK(G(G(aa)) == G(aa));
  CHECK(must_parse("F F F a") == F(aa));
  CHECK(must_parse("G G a") == G(aa));
  CHECK(must_parse("<>F a") == F(aa));
  CHECK(F(G(aa)) != G(aa));
  // U
  CHECK(U(aa, tt()) == tt());
  CHECK(U(aa, ff()) == ff());
  CHECK(U(ff(), bb) == bb);
  CHECK(U(aa, aa) == aa);
  CHECK(U(tt(), bb) == F(bb));
  CHECK(must_parse("true U b") == F(bb));
  // R
  CHECK(R(aa, ff()) == ff());
  CHECK(R(aa, tt()) == tt());
  CHECK(R(tt(), bb) == bb);
  CHECK(R(aa, aa) == aa);
  CHECK(R(ff(), bb) == G(bb));
  CHECK(must_parse("false R b") == G(bb));
  // W
  CHECK(W(aa, tt()) == tt());
  CHECK(W(tt(), bb) == tt());
  CHECK(W(ff(), bb) == bb);
  CHECK(W(aa, aa) == aa);
  CHECK(W(aa, ff()) == G(aa));
  // M
  CHECK(M(aa, ff()) == ff());
  CHECK(M(ff(), bb) == ff());
  CHECK(M(tt(), bb) == bb);
  CHECK(M(aa, aa) == aa);
  CHECK(M(aa, tt()) == F(aa));
  // Non-trivial ones stay.
  CHECK(U(aa, bb).op() == Op::U);
  CHECK(R(aa, bb).op() == Op::R);
  CHECK(W(aa, bb).op() == Op::W);
  CHECK(M(aa, bb).op() == Op::M);
}

TEST_CASE("printer output", "[formula][print]") {
  CHECK(a().to_string() == "a");
  CHECK(tt().to_string() == "true");
  CHECK(ff().to_string() == "false");
  CHECK(F(a()).to_string() == "F a");
  CHECK(G(F(a())).to_string() == "G F a");
  CHECK(not_(a()).to_string() == "!a");
  CHECK(strong_X(a()).to_string() == "X[!] a");
  CHECK(F(and_(a(), b())).to_string() == "F(a & b)");
  CHECK(U(a(), b()).to_string() == "a U b");
  CHECK(U(a(), U(b(), c())).to_string() == "a U b U c");
  CHECK(U(U(a(), b()), c()).to_string() == "(a U b) U c");
  CHECK(implies(implies(a(), b()), c()).to_string() == "(a -> b) -> c");
  CHECK(ap("drink 1 at bar").to_string() == "\"drink 1 at bar\"");
  CHECK(ap("obj@label").to_string() == "obj@label");
  CHECK(ap("a.b").to_string() == "a.b");
  // Atoms the lexer would read otherwise are quoted.
  CHECK(ap("Fa").to_string() == "\"Fa\"");
  CHECK(ap("GFa").to_string() == "\"GFa\"");
  CHECK(ap("X").to_string() == "\"X\"");
  CHECK(ap("U").to_string() == "\"U\"");
  CHECK(ap("true").to_string() == "\"true\"");
  CHECK(ap("1").to_string() == "\"1\"");
  CHECK(ap("").to_string() == "\"\"");
  CHECK(ap("say \"hi\"").to_string() == R"("say \"hi\"")");
}

namespace {

// Atoms that stress the printer's quoting.
const std::vector<std::string>& odd_atoms() {
  static const std::vector<std::string> names{
      "a", "b", "c", "obj@label", "a.b", "Fa", "Gb", "X", "U", "R", "W", "M", "true", "false",
      "1", "0", "42", "drink 1 at bar", "q\"uote", "back\\slash", "_", "Ua", "x[!]", "a&b", "<>"};
  return names;
}

Formula random_formula(std::mt19937& rng, int depth, bool odd) {
  std::uniform_int_distribution<int> pick(0, depth <= 0 ? 2 : 17);
  const auto& names = odd_atoms();
  auto atom = [&] {
    if (!odd) return ap(std::string(1, static_cast<char>('a' + std::uniform_int_distribution<int>(0, 3)(rng))));
    return ap(names[std::uniform_int_distribution<std::size_t>(0, names.size() - 1)(rng)]);
  };
  auto sub = [&] { return random_formula(rng, depth - 1, odd); };
  switch (pick(rng)) {
    case 0: return std::uniform_int_distribution<int>(0, 9)(rng) == 0 ? tt() : atom();
    case 1: return std::uniform_int_distribution<int>(0, 9)(rng) == 0 ? ff() : atom();
    case 2: return atom();
    case 3: return not_(sub());
    case 4: return X(sub());
    case 5: return strong_X(sub());
    case 6: return F(sub());
    case 7: return G(sub());
    case 8: return and_(sub(), sub());
    case 9: return or_({sub(), sub(), sub()});
    case 10: return implies(sub(), sub());
    case 11: return equiv(sub(), sub());
    case 12: return U(sub(), sub());
    case 13: return R(sub(), sub());
    case 14: return W(sub(), sub());
    case 15: return M(sub(), sub());
    case 16: return and_(sub(), or_(sub(), sub()));
    default: return not_(and_(sub(), sub()));
  }
}

}  // namespace

TEST_CASE("printer round trip: parse(print(f)) == f", "[formula][print]") {
  for (const char* text :
       {"a", "!a", "F a", "G F a", "X[!] a", "X X[!] a", "a U b", "a R b", "a W b", "a M b",
        "a U b U c", "(a U b) U c", "a -> b -> c", "(a -> b) -> c", "a <-> b", "(a <-> b) <-> c",
        "a <-> (b <-> c)", "!(a U b)", "!(a & b)", "!F a", "F(a & F(b & F c))",
        "(a | b) & (c | d)", "a & b | c & d", "(a -> b) & c", "a -> b & c", "a | b -> c",
        "F(a U b) R G c", "X(a -> b)", "G(a -> F b)", "a U (b R (c W d))", "((a U b) M c) W d",
        "\"drink 1 at bar\" U \"x\"", "F(drink1@cus1)", "!X a", "!X[!] a", "X false",
        "F(can@trash & F(snack@cus1 & F(tipjar@cus1)) & F(snack@cus2 & F(tipjar@cus2)))"}) {
    INFO(text);
    Formula f = must_parse(text);
    const std::string printed = f.to_string();
    INFO("printed: " << printed);
    CHECK(must_parse(printed) == f);
    CHECK(must_parse(printed).to_string() == printed);
  }
}

TEST_CASE("printer round trip on random formulas", "[formula][print][random]") {
  std::mt19937 rng(20150526);
  for (int i = 0; i < 4000; ++i) {
    Formula f = random_formula(rng, 1 + i % 6, i % 2 == 1);
    const std::string printed = f.to_string();
    ParseResult r = parse(printed);
    INFO("printed: " << printed << "\n" << r.error_report());
    REQUIRE(r.ok());
    REQUIRE(*r.formula == f);
    REQUIRE(r.formula->node() == f.node());
  }
}

TEST_CASE("negation normal form", "[formula][nnf]") {
  const Formula aa = a(), bb = b(), na = not_(a()), nb = not_(b());
  CHECK(nnf(must_parse("!(a U b)")) == R(na, nb));
  CHECK(nnf(must_parse("!(a R b)")) == U(na, nb));
  CHECK(nnf(must_parse("!(a W b)")) == M(na, nb));
  CHECK(nnf(must_parse("!(a M b)")) == W(na, nb));
  CHECK(nnf(must_parse("!X a")) == strong_X(na));
  CHECK(nnf(must_parse("!X[!] a")) == X(na));
  CHECK(nnf(must_parse("!F a")) == G(na));
  CHECK(nnf(must_parse("!G a")) == F(na));
  CHECK(nnf(must_parse("!(a & b)")) == or_(na, nb));
  CHECK(nnf(must_parse("!(a | b)")) == and_(na, nb));
  CHECK(nnf(must_parse("a -> b")) == or_(na, bb));
  CHECK(nnf(must_parse("!(a -> b)")) == and_(aa, nb));
  CHECK(nnf(must_parse("a <-> b")) == or_(and_(aa, bb), and_(na, nb)));
  CHECK(nnf(must_parse("!(a <-> b)")) == or_(and_(aa, nb), and_(na, bb)));
  CHECK(nnf(must_parse("!!a")) == aa);
  CHECK(nnf(na) == na);
  CHECK(nnf(tt()) == tt());
  CHECK(nnf(must_parse("!G F a")) == F(G(na)));
  CHECK(nnf(must_parse("!(F a -> G(b U c))")) == and_(F(aa), F(R(nb, not_(c())))));
  CHECK(nnf(must_parse("X !(a & X b)")) == X(or_(na, strong_X(nb))));
}

namespace {

// NNF shape: no ->, <->; negation only directly above atoms.
bool is_nnf(Formula f) {
  switch (f.op()) {
    case Op::Implies: case Op::Equiv: return false;
    case Op::Not: return f[0].op() == Op::Ap;
    default:
      for (Formula g : f.operands())
        if (!is_nnf(g)) return false;
      return true;
  }
}

bool has_op(Formula f, std::initializer_list<Op> ops) {
  for (Op op : ops)
    if (f.op() == op) return true;
  for (Formula g : f.operands())
    if (has_op(g, ops)) return true;
  return false;
}

}  // namespace

TEST_CASE("NNF shape and classes on random formulas", "[formula][nnf][random]") {
  std::mt19937 rng(7);
  for (int i = 0; i < 3000; ++i) {
    Formula f = random_formula(rng, 1 + i % 5, false);
    Formula n = nnf(f);
    INFO(f.to_string() << "  nnf: " << n.to_string());
    REQUIRE(is_nnf(n));
    CHECK(nnf(n) == n);
    // The cached syntactic classes are sound for the NNF's operators. (They
    // are structural, so they may be conservative where simplifying the NNF
    // drops the offending operator: a & !(a | F c) has NNF false.)
    const bool cosafe_ops = !has_op(n, {Op::G, Op::R, Op::W});
    if (f.is_syntactic_cosafe()) CHECK(cosafe_ops);
    if (f.is_syntactic_safety()) CHECK(!has_op(n, {Op::F, Op::U, Op::M, Op::StrongX}));
    CHECK(n.is_syntactic_cosafe() == cosafe_ops);
    // The witness exists exactly when the NNF has G, R or W, and is one of them.
    auto bad = non_cosafe_subformula(f);
    if (f.is_syntactic_cosafe()) CHECK(!bad);
    if (!cosafe_ops) {
      REQUIRE(bad.has_value());
      CHECK(has_op(*bad, {Op::G, Op::R, Op::W}));
    }
    // aps() of the NNF are those of the formula (simplification may drop some).
    for (Formula p : n.aps())
      CHECK(std::find(f.aps().begin(), f.aps().end(), p) != f.aps().end());
  }
}

TEST_CASE("syntactic co-safety", "[formula][cosafe]") {
  for (const char* text :
       {"a", "!a", "true", "false", "F a", "X a", "X[!] a", "a U b", "a M b", "!(a R b)", "!(a W b)",
        "!G a", "F(a & F b)", "a & F b | X c", "!(a -> G b)", "G a -> F b", "!X !F a",
        "F a & F b & F c", "(a U b) M (c & X d)", "a -> b", "a <-> b", "X false"}) {
    INFO(text);
    Formula f = must_parse(text);
    CHECK(f.is_syntactic_cosafe());
    CHECK(!non_cosafe_subformula(f));
  }
  struct Case {
    const char* text;
    const char* offending;  // the sub-formula named, in NNF
  };
  for (const Case& c : {Case{"G a", "G a"}, Case{"a R b", "a R b"}, Case{"a W b", "a W b"},
                        Case{"!F a", "G !a"}, Case{"F G a", "G a"}, Case{"!(a U b)", "!a R !b"},
                        Case{"a -> G b", "G b"}, Case{"!(a M b)", "!a W !b"},
                        Case{"F(a & X G b)", "G b"}, Case{"F a & (b R c)", "b R c"},
                        Case{"G F a", "G F a"}, Case{"F a <-> b", nullptr},
                        Case{"F a -> b", "G !a"}, Case{"X !(a U b)", "!a R !b"},
                        Case{"false R b", "G b"}, Case{"a W false", "G a"}}) {
    INFO(c.text);
    Formula f = must_parse(c.text);
    CHECK(!f.is_syntactic_cosafe());
    auto bad = non_cosafe_subformula(f);
    REQUIRE(bad.has_value());
    CHECK((bad->op() == Op::G || bad->op() == Op::R || bad->op() == Op::W));
    if (c.offending) CHECK(bad->to_string() == c.offending);
    CHECK(bad->is_syntactic_cosafe() == false);
  }
}

TEST_CASE("co-safety flag is structural", "[formula][cosafe]") {
  // NNF simplifies a & !a & G !c to false, which has no G: the witness search
  // finds nothing although the structural flag says "not co-safe".
  Formula f = must_parse("a & !(a | F c)");
  CHECK(nnf(f) == ff());
  CHECK(!f.is_syntactic_cosafe());
  CHECK(!non_cosafe_subformula(f));
}

TEST_CASE("syntactic safety", "[formula]") {
  CHECK(must_parse("G a").is_syntactic_safety());
  CHECK(must_parse("a R b").is_syntactic_safety());
  CHECK(must_parse("a W b").is_syntactic_safety());
  CHECK(must_parse("X a").is_syntactic_safety());
  CHECK(must_parse("!F a").is_syntactic_safety());
  CHECK(!must_parse("F a").is_syntactic_safety());
  CHECK(!must_parse("a U b").is_syntactic_safety());
  CHECK(!must_parse("X[!] a").is_syntactic_safety());
  CHECK(!must_parse("!X a").is_syntactic_safety());
  CHECK(must_parse("!X[!] a").is_syntactic_safety());
  CHECK(!must_parse("a M b").is_syntactic_safety());
  CHECK(a().is_syntactic_safety());
}

TEST_CASE("aps() is the sorted set of propositions", "[formula]") {
  auto names = [](Formula f) {
    std::vector<std::string> out;
    for (Formula p : f.aps()) {
      CHECK(p.op() == Op::Ap);
      out.push_back(p.ap_name());
    }
    return out;
  };
  using V = std::vector<std::string>;
  CHECK(names(tt()).empty());
  CHECK(names(must_parse("a")) == V{"a"});
  CHECK(names(must_parse("c U (b & F a) | X a")) == V{"a", "b", "c"});
  CHECK(names(must_parse("zeta & alpha & \"m n\" & F alpha")) == V{"alpha", "m n", "zeta"});
  CHECK(names(must_parse("snack@cus2 & F(snack@cus1 U can@trash)")) ==
        V{"can@trash", "snack@cus1", "snack@cus2"});
  CHECK(names(must_parse("a & !a | b")) == V{"b"});  // simplified away
  // Sorted and unique on random formulas.
  std::mt19937 rng(99);
  for (int i = 0; i < 500; ++i) {
    Formula f = random_formula(rng, 4, true);
    V n = names(f);
    CHECK(std::is_sorted(n.begin(), n.end()));
    CHECK(std::set<std::string>(n.begin(), n.end()).size() == n.size());
  }
}
