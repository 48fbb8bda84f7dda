// The syntax of contracts §1 / docs/ltl.md: every form, precedence and
// associativity, compared against formulas built with the constructors.
#include "helpers.hpp"

using namespace ltlmp::ltl;
using namespace ltlmp::ltl::test;

TEST_CASE("constants", "[parse]") {
  CHECK(must_parse("true") == tt());
  CHECK(must_parse("1") == tt());
  CHECK(must_parse("false") == ff());
  CHECK(must_parse("0") == ff());
  CHECK(must_parse("  true  ") == tt());
  CHECK(must_parse("(((0)))") == ff());
  CHECK(must_parse("1 & a") == a());
  CHECK(must_parse("0 | a") == a());
}

TEST_CASE("identifiers", "[parse]") {
  for (const char* name : {"a", "abc", "A", "_", "_x", "a1", "a_b", "a.b", "a.b.c", "obj@label",
                           "can@A2", "drink1@cus1", "snack@cus12", "a@", "x.y@z.w", "Ufoo", "Rx",
                           "W1", "Mx", "true1", "falsey", "trueish", "Z9", "u", "r", "w", "m", "f",
                           "g", "x"}) {
    INFO(name);
    Formula f = must_parse(name);
    REQUIRE(f.op() == Op::Ap);
    CHECK(f.ap_name() == name);
    CHECK(f == ap(name));
  }
}

TEST_CASE("quoted atoms", "[parse]") {
  CHECK(must_parse("\"drink 1 at bar\"") == ap("drink 1 at bar"));
  CHECK(must_parse("\"drink 1 at bar\"").ap_name() == "drink 1 at bar");
  // A quoted keyword, number or operator word is a proposition.
  CHECK(must_parse("\"true\"") == ap("true"));
  CHECK(must_parse("\"true\"") != tt());
  CHECK(must_parse("\"1\"") == ap("1"));
  CHECK(must_parse("\"2\"") == ap("2"));
  CHECK(must_parse("\"U\"") == ap("U"));
  CHECK(must_parse("\"Fred\"") == ap("Fred"));
  CHECK(must_parse("\"a & b\"") == ap("a & b"));
  // Backslash escapes the next character.
  CHECK(must_parse(R"("say \"hi\"")") == ap("say \"hi\""));
  CHECK(must_parse(R"("back\\slash")") == ap("back\\slash"));
  // A quoted name equal to a plain identifier is the same proposition.
  CHECK(must_parse("\"a\"") == a());
  CHECK(must_parse("F \"x y\" & \"x y\" U b") == and_(F(ap("x y")), U(ap("x y"), b())));
  CHECK(must_parse("\"p\"&\"q\"") == and_(ap("p"), ap("q")));
}

TEST_CASE("unary operators", "[parse]") {
  CHECK(must_parse("!a") == not_(a()));
  CHECK(must_parse("~a") == not_(a()));
  CHECK(must_parse("! a") == not_(a()));
  CHECK(must_parse("!!a") == a());
  CHECK(must_parse("~!a") == a());
  CHECK(must_parse("X a") == X(a()));
  CHECK(must_parse("X[!] a") == strong_X(a()));
  CHECK(must_parse("X[!]a") == strong_X(a()));
  CHECK(must_parse("F a") == F(a()));
  CHECK(must_parse("<> a") == F(a()));
  CHECK(must_parse("<>a") == F(a()));
  CHECK(must_parse("G a") == G(a()));
  CHECK(must_parse("[] a") == G(a()));
  CHECK(must_parse("[]a") == G(a()));
  CHECK(must_parse("[]<>a") == G(F(a())));
  CHECK(must_parse("<>[]a") == F(G(a())));
  CHECK(must_parse("X X a") == X(X(a())));
  CHECK(must_parse("X[!] X[!] a") == strong_X(strong_X(a())));
  CHECK(must_parse("X(a)") == X(a()));
  CHECK(must_parse("F(a)") == F(a()));
  CHECK(must_parse("G(a & b)") == G(and_(a(), b())));
  CHECK(X(a()) != strong_X(a()));
}

TEST_CASE("F G X words split as in Spot", "[parse]") {
  CHECK(must_parse("GFa") == G(F(a())));
  CHECK(must_parse("FGa") == F(G(a())));
  CHECK(must_parse("Fa") == F(a()));
  CHECK(must_parse("Xa") == X(a()));
  CHECK(must_parse("XXa") == X(X(a())));
  CHECK(must_parse("XFGa") == X(F(G(a()))));
  CHECK(must_parse("GFa & FGb") == and_(G(F(a())), F(G(b()))));
  CHECK(must_parse("Fdrink1@cus1") == F(ap("drink1@cus1")));
  CHECK(must_parse("F(drink1@cus1)") == F(ap("drink1@cus1")));
  CHECK(must_parse("X[!]Fa") == strong_X(F(a())));
  CHECK(must_parse("Fred") == F(ap("red")));
  // Words not starting with F, G or X stay whole.
  CHECK(must_parse("aFb") == ap("aFb"));
  CHECK(must_parse("Ua") == ap("Ua"));
  CHECK(must_parse("aUb") == ap("aUb"));
}

TEST_CASE("binary operators and their spellings", "[parse]") {
  const Formula aa = a(), bb = b();
  CHECK(must_parse("a <-> b") == equiv(aa, bb));
  CHECK(must_parse("a <=> b") == equiv(aa, bb));
  CHECK(must_parse("a -> b") == implies(aa, bb));
  CHECK(must_parse("a => b") == implies(aa, bb));
  CHECK(must_parse("a | b") == or_(aa, bb));
  CHECK(must_parse("a || b") == or_(aa, bb));
  CHECK(must_parse("a \\/ b") == or_(aa, bb));
  CHECK(must_parse("a & b") == and_(aa, bb));
  CHECK(must_parse("a && b") == and_(aa, bb));
  CHECK(must_parse("a /\\ b") == and_(aa, bb));
  CHECK(must_parse("a U b") == U(aa, bb));
  CHECK(must_parse("a R b") == R(aa, bb));
  CHECK(must_parse("a W b") == W(aa, bb));
  CHECK(must_parse("a M b") == M(aa, bb));
  // Without spaces.
  CHECK(must_parse("a<->b") == equiv(aa, bb));
  CHECK(must_parse("a<=>b") == equiv(aa, bb));
  CHECK(must_parse("a->b") == implies(aa, bb));
  CHECK(must_parse("a=>b") == implies(aa, bb));
  CHECK(must_parse("a|b") == or_(aa, bb));
  CHECK(must_parse("a||b") == or_(aa, bb));
  CHECK(must_parse("a\\/b") == or_(aa, bb));
  CHECK(must_parse("a&b") == and_(aa, bb));
  CHECK(must_parse("a&&b") == and_(aa, bb));
  CHECK(must_parse("a/\\b") == and_(aa, bb));
  CHECK(must_parse("(a)U(b)") == U(aa, bb));
  CHECK(must_parse("!a&!b") == and_(not_(aa), not_(bb)));
  // Whitespace of every kind.
  CHECK(must_parse("\ta\n&\r\nb ") == and_(aa, bb));
}

TEST_CASE("precedence", "[parse]") {
  const Formula aa = a(), bb = b(), cc = c(), dd = d();
  // & binds tighter than |, | tighter than ->, -> tighter than <->.
  CHECK(must_parse("a | b & c") == or_(aa, and_(bb, cc)));
  CHECK(must_parse("a & b | c") == or_(and_(aa, bb), cc));
  CHECK(must_parse("a -> b | c") == implies(aa, or_(bb, cc)));
  CHECK(must_parse("a | b -> c") == implies(or_(aa, bb), cc));
  CHECK(must_parse("a <-> b -> c") == equiv(aa, implies(bb, cc)));
  CHECK(must_parse("a -> b <-> c") == equiv(implies(aa, bb), cc));
  CHECK(must_parse("a & b -> c | d") == implies(and_(aa, bb), or_(cc, dd)));
  // U R W M bind tighter than &.
  CHECK(must_parse("a U b & c") == and_(U(aa, bb), cc));
  CHECK(must_parse("a & b U c") == and_(aa, U(bb, cc)));
  CHECK(must_parse("a | b R c") == or_(aa, R(bb, cc)));
  CHECK(must_parse("a W b | c M d") == or_(W(aa, bb), M(cc, dd)));
  // Unary operators bind tightest.
  CHECK(must_parse("!a U b") == U(not_(aa), bb));
  CHECK(must_parse("F a U b") == U(F(aa), bb));
  CHECK(must_parse("a U G b") == U(aa, G(bb)));
  CHECK(must_parse("X a & b") == and_(X(aa), bb));
  CHECK(must_parse("!a & b") == and_(not_(aa), bb));
  CHECK(must_parse("!(a & b)") == not_(and_(aa, bb)));
  CHECK(must_parse("F a & F b") == and_(F(aa), F(bb)));
  CHECK(must_parse("G a -> F b") == implies(G(aa), F(bb)));
  // Parentheses override.
  CHECK(must_parse("(a | b) & c") == and_(or_(aa, bb), cc));
  CHECK(must_parse("a U (b & c)") == U(aa, and_(bb, cc)));
  CHECK(must_parse("(a -> b) -> c") == implies(implies(aa, bb), cc));
}

TEST_CASE("associativity", "[parse]") {
  const Formula aa = a(), bb = b(), cc = c();
  // -> and U R W M are right associative.
  CHECK(must_parse("a -> b -> c") == implies(aa, implies(bb, cc)));
  CHECK(must_parse("a => b -> c") == implies(aa, implies(bb, cc)));
  CHECK(must_parse("a U b U c") == U(aa, U(bb, cc)));
  CHECK(must_parse("a R b R c") == R(aa, R(bb, cc)));
  CHECK(must_parse("a W b W c") == W(aa, W(bb, cc)));
  CHECK(must_parse("a M b M c") == M(aa, M(bb, cc)));
  CHECK(must_parse("a U b R c") == U(aa, R(bb, cc)));
  CHECK(must_parse("a R b U c") == R(aa, U(bb, cc)));
  CHECK(must_parse("a W b M c") == W(aa, M(bb, cc)));
  CHECK(must_parse("a U b U c") != U(U(aa, bb), cc));
  // <-> is left associative.
  CHECK(must_parse("a <-> b <-> c") == equiv(equiv(aa, bb), cc));
  // & and | are n-ary: any grouping gives the same flat node.
  CHECK(must_parse("a & b & c") == and_({aa, bb, cc}));
  CHECK(must_parse("(a & b) & c") == must_parse("a & (b & c)"));
  CHECK(must_parse("a | b | c") == or_({aa, bb, cc}));
  CHECK(must_parse("(a | b) | c") == must_parse("a | (b | c)"));
  CHECK(must_parse("a & b & c").arity() == 3);
}

TEST_CASE("thesis task files parse", "[parse]") {
  Formula phi4 = must_parse("F(can@trash & F(snack@cus1 & F(tipjar@cus1)) & F(snack@cus2 & F(tipjar@cus2)))");
  CHECK(phi4.op() == Op::F);
  CHECK(phi4.aps().size() == 5);
  CHECK(phi4.is_syntactic_cosafe());
  Formula phi3 = must_parse("F(snack@cus1) & F(snack@cus2) & F(snack@cus3)");
  CHECK(phi3.op() == Op::And);
  CHECK(phi3.arity() == 3);
}
