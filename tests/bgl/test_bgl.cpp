// Boost.Graph on the product: the adapter satisfies BGL's concepts, and
// BGL's A* and Dijkstra return our engine's optimal costs.
#include <catch2/catch.hpp>

#include <random>

#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/graph_concepts.hpp>
#include <boost/pending/queue.hpp>

#include <ltlmp/abstraction/manipulation.hpp>
#include <ltlmp/abstraction/naive.hpp>
#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/bgl/implicit_graph.hpp>
#include <ltlmp/bgl/search.hpp>
#include <ltlmp/product/guide.hpp>
#include <ltlmp/product/heuristic.hpp>
#include <ltlmp/product/product.hpp>
#include <ltlmp/scene/load.hpp>
#include <ltlmp/search/best_first.hpp>

#include "random_graph.hpp"

using namespace ltlmp;
using test::RandomGraph;

namespace {
// An infinite chain: only a budget ends a search on it.
struct Chain {
  using state_type = std::uint64_t;
  state_type initial() const { return 0; }
  bool is_goal(state_type) const { return false; }
  template <class F> void for_each_successor(state_type s, F&& f) const { f(s + 1, 1.0); }
};
}  // namespace

using ProductView = bgl::ImplicitGraphView<product::Product<abstraction::Manipulation>>;
BOOST_CONCEPT_ASSERT((boost::IncidenceGraphConcept<bgl::ImplicitGraphView<RandomGraph>>));
BOOST_CONCEPT_ASSERT((boost::IncidenceGraphConcept<ProductView>));
BOOST_CONCEPT_ASSERT((boost::ReadablePropertyMapConcept<bgl::EdgeWeightMap<ProductView::Edge>, ProductView::Edge>));
BOOST_CONCEPT_ASSERT((boost::ReadWritePropertyMapConcept<bgl::DefaultMap<std::uint64_t, double>, std::uint64_t>));

TEST_CASE("BGL's Dijkstra and A* on random implicit graphs: the least costs, valid paths", "[bgl]") {
  std::mt19937 rng(19);
  for (int trial = 0; trial < 200; ++trial) {
    RandomGraph g = test::make(rng, 40);
    const auto h = test::distances_to_goal(g);
    auto ours = search::best_first(g);
    auto d = bgl::dijkstra(g);
    auto a = bgl::astar(g, [&](std::uint64_t s) { return h[s]; });
    REQUIRE(d.status == ours.status);
    REQUIRE(a.status == ours.status);
    if (!ours) continue;
    CHECK(d.cost == ours.cost);
    CHECK(a.cost == ours.cost);
    for (const auto* r : {&d, &a}) {
      REQUIRE(r->path.front() == 0);
      REQUIRE(r->path.back() == g.goal);
      double c = 0;
      for (std::size_t i = 1; i < r->path.size(); ++i) {
        double best = search::kInfinity;
        for (auto [t, w] : g.adj[r->path[i - 1]]) if (t == r->path[i]) best = std::min(best, w);
        REQUIRE(best < search::kInfinity);
        c += best;
      }
      CHECK(c == r->cost);
    }
    CHECK(a.stats.expanded <= d.stats.expanded);
  }
}

TEST_CASE("BGL's breadth_first_visit on the product view counts the reachable product", "[bgl]") {
  auto r = scene::load_scenario_file(std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/generated/pr2_2_k2.yaml");
  REQUIRE(r);
  auto t = automaton::translate(*r.scenario->task("phi3"));
  REQUIRE(t);
  abstraction::Manipulation abs(*r.scenario);
  product::Product<abstraction::Manipulation> p(abs, *t.dfa, *r.scenario);
  ProductView view(p);
  bgl::DefaultMap<std::uint64_t, boost::default_color_type> color(boost::white_color);
  boost::queue<std::uint64_t> q;
  std::size_t seen = 0;
  struct Count : boost::default_bfs_visitor {
    std::size_t* n;
    void discover_vertex(std::uint64_t, const ProductView&) const { ++*n; }
  } vis;
  vis.n = &seen;
  boost::breadth_first_visit(view, p.initial(), q, vis, color);
  CHECK(seen == 30888);   // thesis Table 5.1, PR2-2 k = 2
  CHECK(seen == search::explore_all(p).stored);
}

TEST_CASE("the bgl strategies return our optimal costs on random scenes under weight changes", "[bgl]") {
  std::mt19937 rng(2015);
  int solved = 0;
  for (int trial = 0; trial < 80; ++trial) {
    std::uniform_int_distribution<int> nl(3, 5), coin(0, 1), lab(0, 2);
    const int L = nl(rng), O = std::min(L - 1, 1 + coin(rng) + coin(rng));
    std::string y = "locations:\n";
    const char* labels[] = {"a", "b", "c"};
    for (int i = 0; i < L; ++i)   // L0 is a, L1 b; the others at random
      y += "  - {name: L" + std::to_string(i) + ", labels: [" +
           (i < 2 ? labels[i] : coin(rng) ? labels[lab(rng)] : "") + "]}\n";
    y += "objects:\n";
    for (int o = 0; o < O; ++o) y += "  - {name: o" + std::to_string(o) + ", at: L" + std::to_string(L - 1 - o) + "}\n";
    auto loaded = scene::load_scenario_string(y);
    REQUIRE(loaded);
    const auto& s = *loaded.scenario;
    const std::string f = coin(rng) ? "F(o0@a) & F(o0@b)" : "F(o0@L1 & F(o0@a))";
    auto dfa = automaton::translate(f);
    REQUIRE(dfa);
    auto run = [&](auto abs) {
      using A = decltype(abs);
      product::Product<A> p(abs, *dfa.dfa, s);
      std::uniform_real_distribution<double> amount(0.5, 3.0);
      for (int round = 0; round < 3; ++round) {
        auto ours = product::find_guide(p, product::Strategy::AStar);
        auto bd = product::find_guide(p, product::Strategy::BglDijkstra);
        auto ba = product::find_guide(p, product::Strategy::BglAStar);
        INFO(y << f << " / " << abs.name() << " / round " << round);
        REQUIRE(bd.status == ours.status);
        REQUIRE(ba.status == ours.status);
        if (!ours) break;
        ++solved;
        CHECK(bd.cost == Approx(ours.cost).margin(1e-9));
        CHECK(ba.cost == Approx(ours.cost).margin(1e-9));
        CHECK(bd.optimal);
        CHECK(ba.optimal);
        CHECK(dfa.dfa->accepting(ba.steps.back().dfa_state));
        CHECK(ba.initial_cost == product::initial_cost(ba.steps));
        for (std::size_t i = 1; i < ours.states.size(); ++i) {
          const auto a = p.node(ours.states[i - 1]), b = p.node(ours.states[i]);
          if (coin(rng)) p.raise_weight(a, b, amount(rng));
          else p.zero_weight(a, b);
        }
      }
    };
    run(abstraction::Manipulation(s));
    run(abstraction::Naive(s));
  }
  CHECK(solved > 150);
}

TEST_CASE("the bgl searches stop on budgets and say which", "[bgl]") {
  Chain chain;
  auto r = bgl::dijkstra(chain, search::StopCondition::nodes(2000));
  CHECK(r.status == search::Status::Stopped);
  CHECK(r.stats.stop_reason == search::StopReason::Stored);
  auto t = bgl::astar(chain, [](std::uint64_t) { return 0.0; }, search::StopCondition::time(0.05));
  CHECK(t.status == search::Status::Stopped);
  CHECK(t.stats.stop_reason == search::StopReason::Time);
}
