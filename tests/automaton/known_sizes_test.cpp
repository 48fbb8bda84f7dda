// Sizes of minimal complete DFAs that are known by hand, and the thesis'
// task formulas (docs/automata.md compares them with Table 5.1).
#include <catch2/catch.hpp>

#include <ltlmp/automaton/translate.hpp>

#include "test_util.hpp"

using namespace ltlmp;

namespace {
automaton::Dfa dfa_of(const std::string& f, automaton::Semantics s = automaton::Semantics::CoSafe) {
  auto r = automaton::translate(f, s);
  INFO(f << ": " << r.error);
  REQUIRE(r.dfa);
  return *r.dfa;
}
}  // namespace

TEST_CASE("F a has 2 states and no sink") {
  auto d = dfa_of("F a");
  CHECK(d.num_states() == 2);
  CHECK_FALSE(d.sink());
  CHECK(d.distance(d.initial()) == 1);
}

TEST_CASE("a U b has 3 states including a rejecting sink") {
  auto d = dfa_of("a U b");
  CHECK(d.num_states() == 3);
  REQUIRE(d.sink());
  CHECK(d.distance(*d.sink()) == automaton::kUnreachable);
  // !a & !b from the start falls into the sink.
  CHECK(d.is_sink(d.step(d.initial(), 0)));
}

TEST_CASE("F a & F b & F c has 8 states") { CHECK(dfa_of("F a & F b & F c").num_states() == 8); }

TEST_CASE("phi3,k has 2^k states for k = 2..12") {
  for (int k = 2; k <= 12; ++k) {
    auto d = dfa_of(test::task_formula("phi3_k" + std::to_string(k)));
    INFO("k = " << k);
    CHECK(d.num_states() == (std::size_t{1} << k));
    CHECK(d.num_accepting() == 1);
    CHECK(d.distance(d.initial()) == 1);  // one letter can serve every customer
    CHECK_FALSE(d.sink());
  }
}

TEST_CASE("thesis task formulas: phi1, phi2 (k = 3), phi4") {
  CHECK(dfa_of(test::task_formula("phi1")).num_states() == 2);
  // 1 state before drink1 is served and drink2 is back, then 3 progress
  // stages (snack pending, tip jar pending, done) for each of 3 customers.
  auto phi2 = dfa_of(test::task_formula("phi2_k3"));
  CHECK(phi2.num_states() == 1 + 27);
  auto phi4 = dfa_of(test::task_formula("phi4"));
  CHECK(phi4.num_states() == 1 + 9);
  // The DFA knows nothing of physics: one letter may make every proposition
  // true at once.
  CHECK(phi4.distance(phi4.initial()) == 1);
  CHECK(test::no_equivalent_states(phi2));
  CHECK(test::no_equivalent_states(phi4));
}

TEST_CASE("constants and trivial formulas") {
  auto t = dfa_of("true");
  CHECK(t.num_states() == 1);
  CHECK(t.accepting(t.initial()));
  auto f = dfa_of("false");
  CHECK(f.num_states() == 1);
  CHECK(f.is_sink(f.initial()));
  // LTLf: X[!] true needs a second letter, X true does not.
  auto sx = dfa_of("X[!] true", automaton::Semantics::Ltlf);
  CHECK_FALSE(sx.accepting(sx.initial()));
  CHECK_FALSE(sx.accepting(sx.step(sx.initial(), 0)));
  CHECK(sx.accepting(sx.step(sx.step(sx.initial(), 0), 0)));
  auto wx = dfa_of("X false", automaton::Semantics::Ltlf);  // "the word ends now"
  CHECK(wx.accepting(wx.step(wx.initial(), 0)));
  CHECK_FALSE(wx.accepting(wx.step(wx.step(wx.initial(), 0), 0)));
}

TEST_CASE("non-co-safe formulas are refused with the offending sub-formula named") {
  for (const char* f : {"G a", "a R b", "a W b", "!F a", "F G a", "!(a U b)", "F a & (b -> G c)"}) {
    auto r = automaton::translate(f);
    INFO(f << " -> " << r.error);
    CHECK_FALSE(r.dfa);
    CHECK(r.error.find("not syntactically co-safe") != std::string::npos);
  }
  auto r = automaton::translate("F a & !F b");
  CHECK(r.error.find("G !b") != std::string::npos);
  CHECK(automaton::translate("G a", automaton::Semantics::Ltlf).dfa);
}

TEST_CASE("more than 64 propositions are refused") {
  std::string f;
  for (int i = 0; i < 65; ++i) f += (i ? " | p" : "p") + std::to_string(i);
  auto r = automaton::translate("F(" + f + ")");
  CHECK_FALSE(r.dfa);
  CHECK(r.error.find("65 propositions") != std::string::npos);
}

TEST_CASE("parse errors reach translate's caller as a report") {
  auto r = automaton::translate("F (a &");
  CHECK_FALSE(r.dfa);
  CHECK(r.error.find("column") != std::string::npos);
  CHECK(r.error.find('^') != std::string::npos);
}
