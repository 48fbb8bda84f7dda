// The DFAs agree with the independent evaluator of evaluator.hpp on random
// (formula, word) pairs, and are minimal.
#include <catch2/catch.hpp>

#include <ltlmp/automaton/translate.hpp>

#include "evaluator.hpp"
#include "test_util.hpp"

using namespace ltlmp;

namespace {

std::vector<std::string> names(unsigned props) {
  std::vector<std::string> v;
  for (unsigned i = 0; i < props; ++i) v.push_back("p" + std::to_string(i));
  return v;
}

test::Word random_word(std::mt19937& rng, unsigned props, std::size_t len) {
  std::uniform_int_distribution<std::uint64_t> letter(0, (std::uint64_t{1} << props) - 1);
  test::Word w(len);
  for (auto& l : w) l = letter(rng);
  return w;
}

}  // namespace

TEST_CASE("LTLf DFAs agree with the finite-trace semantics on 10,000 random pairs") {
  std::mt19937 rng(20261212);
  std::size_t pairs = 0, accepted = 0, formulas = 0;
  while (pairs < 10000) {
    const unsigned props = 1 + static_cast<unsigned>(rng() % 5);
    const ltl::Formula f = test::random_formula(rng, props, 4, /*cosafe_ops=*/false);
    auto r = automaton::translate(f, automaton::Semantics::Ltlf);
    REQUIRE(r.dfa);
    ++formulas;
    if (formulas % 10 == 0) {
      INFO(f.to_string());
      CHECK(test::no_equivalent_states(*r.dfa));
    }
    test::Evaluator ev(names(props));
    for (int i = 0; i < 25; ++i, ++pairs) {
      const test::Word w = random_word(rng, props, 1 + rng() % 7);
      const bool expected = ev.holds_finite(f, w);
      accepted += expected;
      const bool got = test::dfa_accepts(*r.dfa, w);
      if (got != expected) {
        INFO("formula " << f.to_string() << ", word length " << w.size());
        CHECK(got == expected);
      }
    }
  }
  // The sample is not degenerate: both verdicts are common.
  CHECK(accepted > pairs / 10);
  CHECK(accepted < pairs * 9 / 10);
}

// A co-safe prefix is good when every infinite continuation satisfies the
// formula. The evaluator decides it from two sound sides:
//  - bad: some continuation u x y^omega violates the formula (sampled lassos);
//  - good: every extension by N letters is an informative prefix (the finite
//    word itself witnesses the formula), which covers every continuation.
// Pairs it cannot decide are skipped; 10,000 decided pairs are required.
TEST_CASE("co-safe DFAs accept exactly the good prefixes on 10,000 decided random pairs") {
  std::mt19937 rng(7);
  std::size_t decided = 0, undecided = 0, good = 0, tried = 0;
  while (decided < 10000 && tried < 40000) {
    const unsigned props = 1 + static_cast<unsigned>(rng() % 5);
    const ltl::Formula f = test::random_formula(rng, props, 4, /*cosafe_ops=*/true);
    REQUIRE(f.is_syntactic_cosafe());
    auto r = automaton::translate(f);
    REQUIRE(r.dfa);
    if (tried % 50 == 0) {
      INFO(f.to_string());
      CHECK(test::no_equivalent_states(*r.dfa));
    }
    test::Evaluator ev(names(props));
    // Extensions of N letters, N as large as keeps 2^(props*N) <= 1024.
    const unsigned n_ext = std::max(1u, 10u / props);
    const std::uint64_t ext_count = std::uint64_t{1} << (props * n_ext);
    for (int i = 0; i < 10; ++i, ++tried) {
      const test::Word u = random_word(rng, props, 1 + rng() % 5);
      bool bad = false;
      for (int k = 0; k < 48 && !bad; ++k) {
        test::Word x = u, extra = random_word(rng, props, rng() % 3);
        x.insert(x.end(), extra.begin(), extra.end());
        bad = !ev.holds_lasso(f, x, random_word(rng, props, 1 + rng() % 3));
      }
      bool proven_good = false;
      if (!bad) {
        proven_good = true;
        const std::uint64_t mask = (std::uint64_t{1} << props) - 1;
        for (std::uint64_t e = 0; e < ext_count && proven_good; ++e) {
          test::Word w = u;
          for (unsigned j = 0; j < n_ext; ++j) w.push_back((e >> (j * props)) & mask);
          proven_good = ev.holds_finite(f, w, /*all_strong=*/true);
        }
      }
      if (!bad && !proven_good) {
        ++undecided;
        continue;
      }
      ++decided;
      good += proven_good;
      const bool got = test::dfa_accepts(*r.dfa, u);
      if (got != proven_good) {
        INFO("formula " << f.to_string() << ", prefix length " << u.size() << ", evaluator says "
                        << (proven_good ? "good" : "bad"));
        CHECK(got == proven_good);
      }
    }
  }
  CHECK(decided >= 10000);
  CHECK(good > decided / 20);
  CHECK(undecided < decided / 4);
}

TEST_CASE("step agrees with the edge cubes, which are disjoint and complete") {
  std::mt19937 rng(99);
  for (int i = 0; i < 300; ++i) {
    const unsigned props = 1 + static_cast<unsigned>(rng() % 5);
    auto r = automaton::translate(test::random_formula(rng, props, 4, false), automaton::Semantics::Ltlf);
    REQUIRE(r.dfa);
    const auto& d = *r.dfa;
    const std::uint64_t letters = std::uint64_t{1} << d.aps().size();
    for (automaton::State s = 0; s < d.num_states(); ++s)
      for (std::uint64_t l = 0; l < letters; ++l) {
        int hits = 0;
        automaton::State target = 0;
        for (const auto& e : d.edges(s))
          if (e.cube.contains(l)) ++hits, target = e.target;
        REQUIRE(hits == 1);
        REQUIRE(d.step(s, l) == target);
        // Bits outside the support do not change the step.
        REQUIRE(d.step(s, l & d.support(s)) == target);
      }
  }
}
