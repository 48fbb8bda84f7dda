// The on-the-fly tier (Tier::Lazy) against the explicit one: the same
// language on random formulas and words, exact acceptance and sink, sound
// mandatory propositions, and the automatic choice between the tiers.
#include <catch2/catch.hpp>

#include <ltlmp/automaton/translate.hpp>

#include "evaluator.hpp"
#include "test_util.hpp"

using namespace ltlmp;
using automaton::Letter;
using automaton::Semantics;
using automaton::Tier;

namespace {

test::Word lazy_random_word(std::mt19937& rng, unsigned props, std::size_t len) {
  std::uniform_int_distribution<std::uint64_t> letter(0, (std::uint64_t{1} << props) - 1);
  test::Word w(len);
  for (auto& l : w) l = letter(rng);
  return w;
}

automaton::State run(const automaton::Dfa& d, const test::Word& w) {
  automaton::State s = d.initial();
  for (std::uint64_t l : w) s = d.step(s, test::to_dfa_letter(d, l));
  return s;
}

// The explicit and the on-the-fly DFA of f.
std::pair<automaton::Dfa, automaton::Dfa> both_tiers(const ltl::Formula& f, Semantics sem) {
  auto ex = automaton::translate(f, sem, Tier::Explicit);
  auto lz = automaton::translate(f, sem, Tier::Lazy);
  REQUIRE(ex.dfa);
  REQUIRE(lz.dfa);
  return {*std::move(ex.dfa), *std::move(lz.dfa)};
}

std::string phi3(unsigned k) {
  std::string f;
  for (unsigned i = 1; i <= k; ++i) f += (f.empty() ? "" : " & ") + ("F(snack@cus" + std::to_string(i) + ")");
  return f;
}

}  // namespace

TEST_CASE("lazy and explicit DFAs agree on acceptance, sink and mandatory propositions") {
  for (Semantics sem : {Semantics::CoSafe, Semantics::Ltlf}) {
    std::mt19937 rng(sem == Semantics::CoSafe ? 11 : 12);
    std::size_t words = 0, accepted = 0, mandatory_bits = 0;
    for (int n = 0; n < 1500; ++n) {
      const unsigned props = 1 + static_cast<unsigned>(rng() % 5);
      const ltl::Formula f = test::random_formula(rng, props, 4, sem == Semantics::CoSafe);
      const auto [ex, lz] = both_tiers(f, sem);
      REQUIRE_FALSE(ex.on_the_fly());
      REQUIRE(lz.on_the_fly());
      REQUIRE(lz.aps() == ex.aps());
      for (int i = 0; i < 20; ++i, ++words) {
        const test::Word w = lazy_random_word(rng, props, rng() % 7);
        const automaton::State se = run(ex, w), sl = run(lz, w);
        const bool acc = ex.accepting(se);
        accepted += acc;
        INFO(to_string(sem) << " formula " << f.to_string() << ", word length " << w.size());
        REQUIRE(lz.accepting(sl) == acc);
        // The lazy sink is the obligation `false`: a state the explicit DFA
        // maps to its sink may still be unsatisfiable without being `false`,
        // but `false` is always the explicit sink.
        if (lz.is_sink(sl)) REQUIRE(ex.is_sink(se));
        // Sound: the lazy mandatory set is within the exact one.
        const Letter ml = lz.mandatory(sl), me = ex.mandatory(se);
        REQUIRE((ml & ~me) == 0);
        mandatory_bits += static_cast<std::size_t>(std::popcount(ml));
      }
    }
    CHECK(accepted > words / 20);
    CHECK(mandatory_bits > words / 20);   // the lazy sets are not trivially empty
  }
}

TEST_CASE("explicit mandatory propositions occur in every accepted continuation") {
  std::mt19937 rng(5);
  std::size_t checked = 0;
  for (int n = 0; n < 800; ++n) {
    const unsigned props = 1 + static_cast<unsigned>(rng() % 4);
    const ltl::Formula f = test::random_formula(rng, props, 4, true);
    auto ex = automaton::translate(f, Semantics::Ltlf, Tier::Explicit);
    REQUIRE(ex.dfa);
    const automaton::Dfa& d = *ex.dfa;
    for (int i = 0; i < 10; ++i) {
      const test::Word u = lazy_random_word(rng, props, rng() % 4);
      const automaton::State s = run(d, u);
      const Letter m = d.mandatory(s);
      for (int k = 0; k < 30; ++k) {
        const test::Word v = lazy_random_word(rng, props, 1 + rng() % 5);
        automaton::State t = s;
        Letter seen = 0;
        for (std::uint64_t l : v) {
          const Letter dl = test::to_dfa_letter(d, l);
          seen |= dl;
          t = d.step(t, dl);
        }
        if (!d.accepting(t)) continue;
        ++checked;
        INFO("formula " << f.to_string());
        REQUIRE((m & ~seen) == 0);
      }
    }
  }
  CHECK(checked > 1000);
}

TEST_CASE("the lazy tier builds only the states a run visits") {
  auto r = automaton::translate(phi3(24), Semantics::CoSafe, Tier::Lazy);
  REQUIRE(r.dfa);
  const automaton::Dfa& d = *r.dfa;
  CHECK(d.num_states() == 1);
  automaton::State s = d.initial();
  CHECK(std::popcount(d.mandatory(s)) == 24);
  // Deliver to customers 1..24 in turn: one new state per delivery.
  for (unsigned i = 1; i <= 24; ++i) {
    CHECK_FALSE(d.accepting(s));
    const auto p = d.ap_index("snack@cus" + std::to_string(i));
    REQUIRE(p);
    s = d.step(s, Letter{1} << *p);
    s = d.step(s, 0);   // the snack in transit: no customer served, same state
    CHECK(std::popcount(d.mandatory(s)) == static_cast<int>(24 - i));
  }
  CHECK(d.accepting(s));
  CHECK(d.num_states() <= 26);
  CHECK(d.bytes() < (std::size_t{1} << 20));
  CHECK_FALSE(d.sink());
}

TEST_CASE("the lazy tier finds the rejecting sink and refutes non-good states") {
  auto r = automaton::translate("a U b", Semantics::CoSafe, Tier::Lazy);
  REQUIRE(r.dfa);
  const automaton::Dfa& d = *r.dfa;
  const Letter a = Letter{1} << *d.ap_index("a"), b = Letter{1} << *d.ap_index("b");
  const auto s = d.step(d.initial(), 0);
  CHECK(d.is_sink(s));
  CHECK(d.sink() == s);
  CHECK(d.distance(s) == automaton::kUnreachable);
  CHECK(d.accepting(d.step(d.step(d.initial(), a), b)));
  // Obligations that every letter discharges, though none is `true`: good
  // from the start (decided by the exact search, not by the empty word).
  auto t = automaton::translate("X X a | X X !a", Semantics::CoSafe, Tier::Lazy);
  REQUIRE(t.dfa);
  CHECK(t.dfa->accepting(t.dfa->initial()));
  auto u = automaton::translate("X X a | X !a", Semantics::CoSafe, Tier::Lazy);
  REQUIRE(u.dfa);
  const Letter ua = Letter{1} << *u.dfa->ap_index("a");
  CHECK_FALSE(u.dfa->accepting(u.dfa->initial()));
  CHECK(u.dfa->accepting(u.dfa->step(u.dfa->step(u.dfa->initial(), 0), 0)));
  CHECK_FALSE(u.dfa->accepting(u.dfa->step(u.dfa->step(u.dfa->initial(), 0), ua)));
}

TEST_CASE("auto picks the explicit tier for small tasks and the lazy one beyond its limits") {
  for (unsigned k : {2u, 5u, 8u}) {
    auto r = automaton::translate(phi3(k), Semantics::CoSafe, Tier::Auto);
    REQUIRE(r.dfa);
    CHECK_FALSE(r.dfa->on_the_fly());
    CHECK(r.dfa->num_states() == (std::size_t{1} << k));
  }
  for (unsigned k : {9u, 14u, 24u}) {
    auto r = automaton::translate(phi3(k), Semantics::CoSafe, Tier::Auto);
    REQUIRE(r.dfa);
    CHECK(r.dfa->on_the_fly());
  }
  CHECK(automaton::parse_tier("lazy") == Tier::Lazy);
  CHECK(automaton::parse_tier("explicit") == Tier::Explicit);
  CHECK(automaton::parse_tier("auto") == Tier::Auto);
  CHECK_FALSE(automaton::parse_tier("eager"));
  // Errors are the same in every tier.
  auto bad = automaton::translate("G a", Semantics::CoSafe, Tier::Lazy);
  CHECK_FALSE(bad.dfa);
  CHECK(bad.error.find("co-safe") != std::string::npos);
}

TEST_CASE("lazy landmark clauses: every accepted continuation makes one of each clause's propositions true") {
  for (Semantics sem : {Semantics::CoSafe, Semantics::Ltlf}) {
    std::mt19937 rng(sem == Semantics::CoSafe ? 21 : 22);
    std::size_t checked = 0, multi = 0;
    for (int n = 0; n < 800; ++n) {
      const unsigned props = 2 + static_cast<unsigned>(rng() % 3);
      const ltl::Formula f = test::random_formula(rng, props, 4, sem == Semantics::CoSafe);
      const auto [ex, lz] = both_tiers(f, sem);
      for (int i = 0; i < 8; ++i) {
        const test::Word u = lazy_random_word(rng, props, rng() % 4);
        const automaton::State sl = run(lz, u), se = run(ex, u);
        const std::vector<Letter> cs = lz.clauses(sl);
        for (Letter c : cs) multi += std::popcount(c) > 1;
        INFO(to_string(sem) << " formula " << f.to_string());
        // Units include the mandatory propositions, unless the extraction
        // found the state dead (the empty clause).
        Letter units = 0;
        bool dead = false;
        for (Letter c : cs) {
          if (std::popcount(c) == 1) units |= c;
          dead = dead || c == 0;
        }
        if (!dead) CHECK((lz.mandatory(sl) & ~units) == 0);
        for (int k = 0; k < 30; ++k) {
          const test::Word v = lazy_random_word(rng, props, 1 + rng() % 5);
          automaton::State t = se;
          Letter seen = 0;
          for (std::uint64_t l : v) {
            const Letter dl = test::to_dfa_letter(ex, l);
            seen |= dl;
            t = ex.step(t, dl);
          }
          if (!ex.accepting(t)) continue;
          ++checked;
          for (Letter c : cs) REQUIRE((c & seen) != 0);
        }
      }
    }
    CHECK(checked > 1000);
    CHECK(multi > 100);   // disjunctive clauses do occur
  }
}
