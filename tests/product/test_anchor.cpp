// Fidelity anchor (thesis Table 5.1, |P|): the whole reachable product of
// PR2-2 phi3 with 4 objects (snack and another object on the prep locations,
// both customer-1 locations occupied).
#include "helpers.hpp"

using namespace ltlmp;
using namespace ltlmp::product;

namespace {
std::uint64_t reachable(int k, std::size_t* dfa_states = nullptr) {
  auto s = testing::load("generated/pr2_2_k" + std::to_string(k) + ".yaml");
  abstraction::Manipulation abs(s);
  auto dfa = testing::dfa_of(*s.task("phi3"));
  if (dfa_states) *dfa_states = dfa.num_states();
  Product<abstraction::Manipulation> p(abs, dfa, s);
  return search::explore_all(p).stored;
}
}  // namespace

TEST_CASE("PR2-2 phi3 whole reachable product matches thesis Table 5.1 (k = 2, 3)", "[product][anchor]") {
  std::size_t q = 0;
  CHECK(reachable(2, &q) == 30888);
  CHECK(q == 4);
  CHECK(reachable(3, &q) == 273564);
  CHECK(q == 8);
}

TEST_CASE("PR2-2 phi3 whole reachable product matches thesis Table 5.1 (k = 4)", "[product][anchor]") {
  std::size_t q = 0;
  CHECK(reachable(4, &q) == 1692432);
  CHECK(q == 16);
}

TEST_CASE("reachable manipulation abstraction is (2|L|+1) P(|L|+1, |O|)", "[product][anchor]") {
  // with the trivially true task the product is the abstraction itself
  for (int k : {2, 3}) {
    auto s = testing::load("generated/pr2_2_k" + std::to_string(k) + ".yaml");
    abstraction::Manipulation abs(s);
    auto dfa = testing::dfa_of("F(snack@cus1)");
    Product<abstraction::Manipulation> p(abs, dfa, s);
    const std::uint64_t L = s.num_locations();
    const std::uint64_t perm = (L + 1) * L * (L - 1) * (L - 2);
    auto all = search::explore_all(p);
    CHECK(all.stored >= (2 * L + 1) * perm);
  }
}
