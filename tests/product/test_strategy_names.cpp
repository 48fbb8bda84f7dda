// The one list of guide searches' names (product/strategy.hpp) that the
// CLI, Python and sweep files parse through: every strategy round-trips,
// an unknown name is refused (it once became Dijkstra in the CLI).
#include <catch2/catch.hpp>

#include <set>
#include <string>

#include <ltlmp/product/strategy.hpp>

using ltlmp::product::parse_strategy;
using ltlmp::product::Strategy;
using ltlmp::product::strategy_names;

TEST_CASE("every strategy's name parses back to it, and unknown names are refused", "[product][strategy]") {
  const std::set<std::string_view> names(strategy_names().begin(), strategy_names().end());
  CHECK(names.size() == strategy_names().size());  // no name twice
  CHECK(names.size() == 8);
  for (Strategy s : {Strategy::Dijkstra, Strategy::AStar, Strategy::WeightedAStar, Strategy::Greedy, Strategy::Anytime,
                     Strategy::BglDijkstra, Strategy::BglAStar, Strategy::Auto}) {
    const auto n = ltlmp::product::to_string(s);
    CHECK(names.contains(n));
    REQUIRE(parse_strategy(n));
    CHECK(*parse_strategy(n) == s);
  }
  for (const char* bad : {"", "Dijkstra", "a*", "bfs", "dijkstra ", "wa*"}) CHECK_FALSE(parse_strategy(bad));
  CHECK(strategy_names().front() == "auto");  // the CLI's default first
}
