// HOA and DOT export, HOA import.
#include <catch2/catch.hpp>

#include <ltlmp/automaton/io.hpp>
#include <ltlmp/automaton/translate.hpp>

#include "test_util.hpp"

using namespace ltlmp;

TEST_CASE("HOA export re-imports to the same language") {
  std::mt19937 rng(5);
  for (int i = 0; i < 200; ++i) {
    const unsigned props = 1 + static_cast<unsigned>(rng() % 4);
    auto r = automaton::translate(test::random_formula(rng, props, 4, true));
    REQUIRE(r.dfa);
    const std::string hoa = automaton::to_hoa(*r.dfa, "x");
    auto back = automaton::from_hoa(hoa);
    INFO(hoa << back.error);
    REQUIRE(back.dfa);
    CHECK(back.dfa->num_states() == r.dfa->num_states());
    CHECK(test::equivalent(*back.dfa, *r.dfa));
  }
}

TEST_CASE("HOA export has the header Spot's autfilt expects") {
  auto r = automaton::translate("a U b");
  const std::string hoa = automaton::to_hoa(*r.dfa, "a U b");
  CHECK(hoa.rfind("HOA: v1\n", 0) == 0);
  CHECK(hoa.find("acc-name: Buchi\nAcceptance: 1 Inf(0)\n") != std::string::npos);
  CHECK(hoa.find("AP: 2 \"a\" \"b\"") != std::string::npos);
  CHECK(hoa.find("deterministic") != std::string::npos);
  CHECK(hoa.find("[t] 2") != std::string::npos);  // accepting state absorbs
  CHECK(hoa.find("--END--") != std::string::npos);
}

TEST_CASE("HOA import reads a Spot-style incomplete, transition-based automaton") {
  // What `ltl2tgba -D 'a U b'` writes (transition-based mark, no sink).
  const char* hoa = R"(HOA: v1
name: "a U b"
States: 2
Start: 1
AP: 2 "a" "b"
acc-name: Buchi
Acceptance: 1 Inf(0)
properties: trans-labels explicit-labels trans-acc deterministic
properties: stutter-invariant terminal
--BODY--
State: 0
[t] 0 {0}
State: 1
[1] 0
[0&!1] 1
--END--
)";
  auto imported = automaton::from_hoa(hoa);
  INFO(imported.error);
  REQUIRE(imported.dfa);
  auto expected = automaton::translate("a U b");
  CHECK(imported.dfa->num_states() == 3);
  CHECK(test::equivalent(*imported.dfa, *expected.dfa));
}

TEST_CASE("HOA import: state-based marks, comments and parenthesised labels") {
  const char* hoa = R"(HOA: v1 /* F(a & b) */
States: 2 Start: 0 AP: 2 "a" "b"
Acceptance: 1 Inf(0)
--BODY--
State: 0 "wait"
[!(0 & 1)] 0
[0 & 1] 1
State: 1 {0}
[t] 1
--END--)";
  auto imported = automaton::from_hoa(hoa);
  INFO(imported.error);
  REQUIRE(imported.dfa);
  CHECK(test::equivalent(*imported.dfa, *automaton::translate("F(a & b)").dfa));
}

TEST_CASE("HOA import refuses what it cannot read, saying where") {
  const std::pair<const char*, const char*> bad[] = {
      {"", "HOA: v1"},
      {"HOA: v2\n", "v1"},
      {"HOA: v1\nStates: 1\nStart: 0\nAP: 0\nAcceptance: 1 Inf(0)\n--BODY--\nState: 0\n[t] 0\n[t] 0\n--END--", "not deterministic"},
      {"HOA: v1\nStates: 1\nStart: 0\nStart: 0\nAP: 0\nAcceptance: 1 Inf(0)\n--BODY--\n--END--", "Start"},
      {"HOA: v1\nStates: 1\nStart: 0\nAP: 1 \"a\"\nAcceptance: 2 Inf(0)&Inf(1)\n--BODY--\n--END--", "acceptance"},
      {"HOA: v1\nStates: 1\nStart: 0\nAP: 1 \"a\"\nAcceptance: 1 Inf(0)\n--BODY--\nState: 0\n[3] 0\n--END--", "proposition 3"},
      {"HOA: v1\nStates: 1\nStart: 0\nAP: 1 \"a\"\nAcceptance: 1 Inf(0)\n--BODY--\nState: 0\n[0] 4\n--END--", "out of range"},
      {"HOA: v1\nStates: 1\nStart: 0\nAP: 1 \"a\"\nAcceptance: 1 Inf(0)\n--BODY--\nState: 0\n0 0\n--END--", "implicit labels"},
      {"HOA: v1\nStates: 1\nAP: 1 \"a\"\nAcceptance: 1 Inf(0)\n--BODY--\n--END--", "Start"},
  };
  for (const auto& [text, needle] : bad) {
    auto r = automaton::from_hoa(text);
    INFO(text << "\n=> " << r.error);
    CHECK_FALSE(r.dfa);
    CHECK(r.error.find(needle) != std::string::npos);
    CHECK(r.error.rfind("line ", 0) == 0);
  }
}

TEST_CASE("DOT export names the propositions and marks accepting states") {
  auto r = automaton::translate("F(snack@cus1)");
  const std::string dot = automaton::to_dot(*r.dfa, "phi");
  CHECK(dot.rfind("digraph \"phi\"", 0) == 0);
  CHECK(dot.find("doublecircle") != std::string::npos);
  CHECK(dot.find("snack@cus1") != std::string::npos);
}
