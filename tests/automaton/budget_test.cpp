// The explicit translation's budget (translate.hpp, TranslateBudget): a
// formula whose explicit automaton is huge stops at once naming the budget
// passed, instead of running on for minutes and gigabytes; the automatic
// tier answers it on the fly; small formulas are unaffected.
#include <catch2/catch.hpp>

#include <string>

#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/ltl/parse.hpp>

using namespace ltlmp;

namespace {
// F p0 & ... & F p(n-1): 2^n states, 2^n edges out of the initial one.
std::string many_eventually(int n) {
  std::string f;
  for (int i = 0; i < n; ++i) f += (i ? " & F(p" : "F(p") + std::to_string(i) + ")";
  return f;
}
}  // namespace

TEST_CASE("translate: the explicit tier stops at its memory budget, even inside one state's edges",
          "[automaton][budget]") {
  automaton::TranslateBudget b;
  b.max_memory = std::size_t{64} << 20;
  // 2^40 edges out of the initial state: the budget is met while they are cut.
  const auto r = automaton::translate(many_eventually(40), automaton::Semantics::CoSafe, automaton::Tier::Explicit, b);
  REQUIRE_FALSE(r);
  CHECK(r.budget == "memory");
  CHECK(r.error.find("memory budget of 64 MiB") != std::string::npos);
  CHECK(r.error.find("on the fly") != std::string::npos);
  // The automatic tier: on the fly, at once.
  const auto a = automaton::translate(many_eventually(40), automaton::Semantics::CoSafe, automaton::Tier::Auto, b);
  REQUIRE(a);
  CHECK(a.dfa->on_the_fly());
  CHECK(a.budget.empty());
}

TEST_CASE("translate: the explicit tier stops at its state budget, counted before minimisation", "[automaton][budget]") {
  // F a & F b: 5 progression states (the formula itself, then the
  // obligations after none, a, b or both were seen; minimised: 4); 4 is too
  // few, 5 enough.
  automaton::TranslateBudget b;
  b.max_states = 4;
  auto r = automaton::translate(std::string_view("F a & F b"), automaton::Semantics::CoSafe, automaton::Tier::Explicit, b);
  REQUIRE_FALSE(r);
  CHECK(r.budget == "states");
  CHECK(r.error.find("budget of 4 states before minimisation") != std::string::npos);
  b.max_states = 5;
  r = automaton::translate(std::string_view("F a & F b"), automaton::Semantics::CoSafe, automaton::Tier::Explicit, b);
  REQUIRE(r);
  CHECK(r.dfa->num_states() == 4);
#ifndef LTLMP_SANITIZED  // 2 s here, 40 under the sanitizers (the path is the one above)
  // The default budget: F p0 & ... & F p20 has 2^21 states before
  // minimisation, past the default 2^20; the two-argument form uses it.
  r = automaton::translate(std::string_view(many_eventually(21)));
  REQUIRE_FALSE(r);
  CHECK(r.budget == "states");
#endif
  // Bad input is no budget.
  r = automaton::translate(std::string_view("F a & !F b"));
  REQUIRE_FALSE(r);
  CHECK(r.budget.empty());
  CHECK(r.error.find("co-safe") != std::string::npos);
}
