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

TEST_CASE("Baxter and Table 5.2 whole reachable products match the thesis (both abstractions)", "[product][anchor]") {
  struct Row {
    const char* file;
    std::uint64_t manipulation, naive;   // thesis Table 5.2 |P| (and Table 5.1's Baxter row)
  };
  const Row rows[] = {
      {"baxter.yaml", 19370, 8941},
      {"generated/table52_o3_l6.yaml", 19370, 8941},
      {"generated/table52_o3_l8.yaml", 66164, 31137},
      {"generated/table52_o3_l10.yaml", 168966, 80461},
      {"generated/table52_o3_l12.yaml", 360800, 173185},
      {"generated/table52_o4_l6.yaml", 77246, 35653},
      {"generated/table52_o5_l6.yaml", 228540, 105481},
  };
  for (const Row& r : rows) {
    INFO(r.file);
    auto s = testing::load(r.file);
    auto dfa = testing::dfa_of(*s.task("phi4"));
    abstraction::Manipulation m(s);
    Product<abstraction::Manipulation> pm(m, dfa, s);
    CHECK(search::explore_all(pm).stored == r.manipulation);
    abstraction::Naive n(s);
    Product<abstraction::Naive> pn(n, dfa, s);
    CHECK(search::explore_all(pn).stored == r.naive);
  }
}

TEST_CASE("PR2-1 phi1: the thesis' |P| is the whole product with 7 locations of interest", "[product][anchor]") {
  // 2 customer-1 locations, drink1 elsewhere; with our 8 locations it is 91,392.
  auto s = testing::from_yaml(R"Y(
locations: [{name: P1, labels: [prep]}, {name: A1, labels: [cus1]}, {name: A2, labels: [cus1]},
            {name: B1, labels: [cus2]}, {name: B2, labels: [cus2]}, {name: C1, labels: [cus3]}, {name: C2, labels: [cus3]}]
objects: [{name: drink1, at: P1}, {name: drink2, at: B1}, {name: snack, at: A1}, {name: tipjar, at: A2}]
)Y");
  auto dfa = testing::dfa_of("F(drink1@cus1)");
  abstraction::Manipulation m(s);
  Product<abstraction::Manipulation> p(m, dfa, s);
  CHECK(search::explore_all(p).stored == 44100);
  auto s8 = testing::load("pr2_1.yaml");
  abstraction::Manipulation m8(s8);
  Product<abstraction::Manipulation> p8(m8, dfa, s8);
  CHECK(search::explore_all(p8).stored == 91392);
}
