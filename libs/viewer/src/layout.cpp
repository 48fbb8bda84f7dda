// The 2D schematic's node positions, computed here so the page only draws.
// Intermediate areas sit on a horizontal line; each location of interest is
// placed on a circle around the intermediate area it hangs off (the one of
// its neighbours with the fewest locations so far, so the two areas of an
// aisle share the load), in scenario order, so the locations of one label
// stay together. Locations with no intermediate neighbour go on an outer
// ring. Units are arbitrary; the page fits the drawing to its canvas.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "parts.hpp"

namespace ltlmp::viewer::detail {

nlohmann::json schematic_layout(const scene::Scenario& s) {
  const std::size_t nloc = s.num_locations(), nodes = s.num_nodes();
  const std::size_t nhub = nodes - nloc;
  std::vector<double> x(nodes, 0), y(nodes, 0);
  std::vector<std::vector<std::uint32_t>> clients(nhub);
  std::vector<std::uint32_t> loose;
  for (std::uint32_t l = 0; l < nloc; ++l) {
    std::optional<std::uint32_t> best;
    for (std::uint32_t n : s.adjacency()[l])
      if (!s.is_location(n) && (!best || clients[n - nloc].size() < clients[*best - nloc].size())) best = n;
    if (best)
      clients[*best - nloc].push_back(l);
    else
      loose.push_back(l);
  }
  std::size_t most = 1;
  for (const auto& c : clients) most = std::max(most, c.size());
  // Radius so that neighbouring locations on a circle are about 1 apart.
  const double radius = std::max(1.5, static_cast<double>(most) / (2 * std::numbers::pi) * 1.2);
  for (std::size_t h = 0; h < nhub; ++h) {
    const double cx = static_cast<double>(h) * 2.4 * radius, cy = 0;
    x[nloc + h] = cx;
    y[nloc + h] = cy;
    const auto& c = clients[h];
    for (std::size_t k = 0; k < c.size(); ++k) {
      // Start at the top, clockwise.
      const double a = std::numbers::pi / 2 - 2 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(c.size());
      x[c[k]] = cx + radius * std::cos(a);
      y[c[k]] = cy + radius * std::sin(a);
    }
  }
  if (!loose.empty()) {
    const double cx = nhub > 0 ? static_cast<double>(nhub - 1) * 1.2 * radius : 0;
    const double r = nhub > 0 ? radius * (1.6 + 1.2 * static_cast<double>(nhub - 1))
                              : std::max(1.5, static_cast<double>(loose.size()) / (2 * std::numbers::pi) * 1.2);
    for (std::size_t k = 0; k < loose.size(); ++k) {
      const double a = std::numbers::pi / 2 - 2 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(loose.size());
      x[loose[k]] = cx + r * std::cos(a);
      y[loose[k]] = r * std::sin(a);
    }
  }
  nlohmann::json out = nlohmann::json::object();
  auto& jn = out["nodes"] = nlohmann::json::array();
  for (std::uint32_t n = 0; n < nodes; ++n) {
    nlohmann::json node{{"name", s.node_name(n)}, {"x", std::round(x[n] * 1000) / 1000},
                        {"y", std::round(y[n] * 1000) / 1000}, {"location", s.is_location(n)}};
    if (s.is_location(n)) node["labels"] = s.locations()[n].labels;
    jn.push_back(std::move(node));
  }
  auto& je = out["edges"] = nlohmann::json::array();
  for (std::uint32_t n = 0; n < nodes; ++n)
    for (std::uint32_t m : s.adjacency()[n])
      if (n < m) je.push_back({n, m});
  return out;
}

}  // namespace ltlmp::viewer::detail
