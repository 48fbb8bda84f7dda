// A search strategy of one's own on the product (docs/extending.md):
// beam search, i.e. breadth-first search that keeps only the `width` states
// of lowest heuristic value per layer. It needs nothing but the
// search::ImplicitGraph concept (initial, is_goal, for_each_successor) and a
// heuristic callable on states, so it runs on the product, on its symmetry
// quotient or on any graph of one's own. No bound on the cost; fast and
// memory-flat.
//
//   beam_search data/scenarios/baxter.yaml phi4 [width]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include <ltlmp/abstraction/manipulation.hpp>
#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/product/guide.hpp>
#include <ltlmp/product/heuristic.hpp>
#include <ltlmp/product/product.hpp>
#include <ltlmp/scene/load.hpp>
#include <ltlmp/search/graph.hpp>

namespace {

template <ltlmp::search::ImplicitGraph G, class H>
std::vector<typename G::state_type> beam_search(const G& g, H&& h, std::size_t width, double& cost) {
  using S = typename G::state_type;
  struct Node {
    S state;
    double g;
    std::size_t parent;   // index into `all`
  };
  std::vector<Node> all{{g.initial(), 0.0, 0}};
  std::vector<std::size_t> layer{0};
  std::unordered_map<std::uint64_t, double> best_g;   // by state hash: skip states reached cheaper
  for (int depth = 0; depth < 10000 && !layer.empty(); ++depth) {
    std::vector<std::pair<double, std::size_t>> next;
    for (std::size_t i : layer) {
      if (g.is_goal(all[i].state)) {   // reconstruct
        cost = all[i].g;
        std::vector<S> path;
        for (std::size_t k = i;; k = all[k].parent) {
          path.push_back(all[k].state);
          if (k == 0) break;
        }
        std::reverse(path.begin(), path.end());
        return path;
      }
      const Node cur = all[i];
      g.for_each_successor(cur.state, [&](const S& t, double c) {
        const double gt = cur.g + c;
        const auto key = ltlmp::search::state_hash(t);
        if (auto it = best_g.find(key); it != best_g.end() && it->second <= gt) return;
        best_g[key] = gt;
        const double ht = h(t);
        if (ht == std::numeric_limits<double>::infinity()) return;
        all.push_back({t, gt, i});
        next.emplace_back(gt + ht, all.size() - 1);
      });
    }
    std::sort(next.begin(), next.end());
    if (next.size() > width) next.resize(width);
    layer.clear();
    for (auto& [f, i] : next) layer.push_back(i);
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ltlmp;
  if (argc < 3) {
    std::fprintf(stderr, "usage: beam_search SCENARIO TASK [WIDTH]\n");
    return 2;
  }
  auto loaded = scene::load_scenario_file(argv[1]);
  if (!loaded) {
    std::fprintf(stderr, "%s\n", loaded.error.c_str());
    return 2;
  }
  const scene::Scenario& s = *loaded.scenario;
  auto t = automaton::translate(s.task(argv[2]).value_or("false"));
  if (!t) {
    std::fprintf(stderr, "%s\n", t.error.c_str());
    return 2;
  }
  const std::size_t width = argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 16;
  abstraction::Manipulation abs(s);
  product::Product<abstraction::Manipulation> p(abs, *t.dfa, s);
  product::CarryHeuristic<abstraction::Manipulation> h(p, /*blocking=*/true);
  double cost = 0;
  auto path = beam_search(p, h, width, cost);
  if (path.empty()) {
    std::printf("beam search (width %zu): no guide\n", width);
    return 1;
  }
  // The library's explicit steps and initial-weight cost, as for any guide.
  auto steps = product::explain(p, path);
  const auto optimum = product::find_guide(p, product::Strategy::AStar);
  std::printf("beam search (width %zu): cost %g, %zu steps (A*: %g)\n", width, product::initial_cost(steps),
              steps.size(), optimum.initial_cost);
  return 0;
}
