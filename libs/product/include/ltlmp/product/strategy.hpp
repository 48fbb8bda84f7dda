#pragma once
// The guide searches' names: the enum, its names and their parser, apart
// from guide.hpp's templates so that front ends (the CLI, Python, sweep
// files) can parse a name without compiling the searches.
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace ltlmp::product {

// Dijkstra (the thesis' choice) and A* are optimal; weighted A* returns at
// most w times the optimum; greedy is fast with no bound; anytime returns
// greedy's guide first and improves it with restarting weighted A* (w = 5,
// 3, 2, 1.5, as Fast Downward's LAMA configuration does), ending with A*, so
// that when it finishes its guide is optimal (docs/search.md). BglDijkstra
// and BglAStar run Boost.Graph's algorithms on the same graph with the same
// heuristic (ltlmp::bgl), for comparison.
// Auto, the CLI's default: A* for GuideOptions::auto_astar_time_s (the
// optimum at once on small scenes), then the anytime schedule, whose first
// guide comes from greedy search (a plan fast on any scene the
// representation holds) and whose last round proves it optimal when the
// budget allows; GuideOptions::improve_time_s caps the improvement after
// the first guide.
enum class Strategy : std::uint8_t { Dijkstra, AStar, WeightedAStar, Greedy, Anytime, BglDijkstra, BglAStar, Auto };
std::string_view to_string(Strategy s) noexcept;
// The one list of strategies' names (to_string's), in the order the front
// ends show them, and its inverse: nullopt for a name not in it. The CLI,
// Python and sweep files all parse through these, so an unknown name is an
// error everywhere.
const std::vector<std::string_view>& strategy_names();
std::optional<Strategy> parse_strategy(std::string_view name) noexcept;

inline std::string_view to_string(Strategy s) noexcept {
  switch (s) {
    case Strategy::Dijkstra: return "dijkstra";
    case Strategy::AStar: return "astar";
    case Strategy::WeightedAStar: return "wastar";
    case Strategy::Greedy: return "greedy";
    case Strategy::Anytime: return "anytime";
    case Strategy::Auto: return "auto";
    case Strategy::BglDijkstra: return "bgl-dijkstra";
    case Strategy::BglAStar: return "bgl-astar";
  }
  return "?";
}

inline const std::vector<std::string_view>& strategy_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> n;
    for (Strategy s : {Strategy::Auto, Strategy::Dijkstra, Strategy::AStar, Strategy::WeightedAStar, Strategy::Greedy,
                       Strategy::Anytime, Strategy::BglDijkstra, Strategy::BglAStar})
      n.push_back(to_string(s));
    return n;
  }();
  return names;
}

inline std::optional<Strategy> parse_strategy(std::string_view name) noexcept {
  for (Strategy s : {Strategy::Auto, Strategy::Dijkstra, Strategy::AStar, Strategy::WeightedAStar, Strategy::Greedy,
                     Strategy::Anytime, Strategy::BglDijkstra, Strategy::BglAStar})
    if (to_string(s) == name) return s;
  return std::nullopt;
}

}  // namespace ltlmp::product
