#pragma once
// Boost.Graph's view of any search::ImplicitGraph (the product, its symmetry
// quotient, an abstraction wrapped as a graph, a user's own): an
// IncidenceGraph whose vertex descriptor is the packed state and whose
// out-edges are generated on the fly, so that BGL's algorithms for implicit
// graphs (astar_search_no_init, dijkstra_shortest_paths_no_init,
// breadth_first_visit) run on it with associative property maps. Written
// once over the ImplicitGraph concept; it adds nothing to the graphs.
//
//   ltlmp::bgl::ImplicitGraphView view(product);
//   BOOST_CONCEPT_ASSERT((boost::IncidenceGraphConcept<decltype(view)>));
//
// out_edges(v, g) materialises v's successors into a vector shared by the
// iterators (BGL iterates them once per examined vertex); `generated`
// counts the edges produced.

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <memory>
#include <utility>
#include <vector>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <ltlmp/search/graph.hpp>

namespace ltlmp::bgl {

template <search::ImplicitGraph G>
class ImplicitGraphView {
 public:
  using state_type = typename G::state_type;
  struct Edge {
    state_type source{}, target{};
    double weight = 0;
    friend bool operator==(const Edge& a, const Edge& b) noexcept {
      return a.source == b.source && a.target == b.target && a.weight == b.weight;
    }
  };
  using Edges = std::vector<Edge>;

  // A forward iterator over one vertex's out-edges; it keeps them alive.
  class EdgeIterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = Edge;
    using difference_type = std::ptrdiff_t;
    using pointer = const Edge*;
    using reference = const Edge&;
    EdgeIterator() = default;
    EdgeIterator(std::shared_ptr<const Edges> edges, std::size_t i) : edges_(std::move(edges)), i_(i) {}
    reference operator*() const { return (*edges_)[i_]; }
    pointer operator->() const { return &(*edges_)[i_]; }
    EdgeIterator& operator++() {
      ++i_;
      return *this;
    }
    EdgeIterator operator++(int) {
      EdgeIterator t = *this;
      ++i_;
      return t;
    }
    friend bool operator==(const EdgeIterator& a, const EdgeIterator& b) noexcept {
      return a.edges_ == b.edges_ && a.i_ == b.i_;
    }
    friend bool operator!=(const EdgeIterator& a, const EdgeIterator& b) noexcept { return !(a == b); }

   private:
    std::shared_ptr<const Edges> edges_;
    std::size_t i_ = 0;
  };

  explicit ImplicitGraphView(const G& g) : g_(&g) {}
  const G& graph() const noexcept { return *g_; }

  std::pair<EdgeIterator, EdgeIterator> out_edges(const state_type& v) const {
    auto edges = std::make_shared<Edges>();
    g_->for_each_successor(v, [&](const state_type& t, double c) { edges->push_back({v, t, c}); });
    generated += edges->size();
    std::shared_ptr<const Edges> shared = std::move(edges);
    const std::size_t n = shared->size();
    return {EdgeIterator(shared, 0), EdgeIterator(shared, n)};
  }

  mutable std::uint64_t generated = 0;

 private:
  const G* g_;
};

// The edge weight as a readable property map (key: the view's edges).
template <class Edge>
struct EdgeWeightMap {};

template <class G>
std::pair<typename ImplicitGraphView<G>::EdgeIterator, typename ImplicitGraphView<G>::EdgeIterator> out_edges(
    const typename ImplicitGraphView<G>::state_type& v, const ImplicitGraphView<G>& g) {
  return g.out_edges(v);
}
template <class G>
typename ImplicitGraphView<G>::state_type source(const typename ImplicitGraphView<G>::Edge& e,
                                                 const ImplicitGraphView<G>&) {
  return e.source;
}
template <class G>
typename ImplicitGraphView<G>::state_type target(const typename ImplicitGraphView<G>::Edge& e,
                                                 const ImplicitGraphView<G>&) {
  return e.target;
}
template <class G>
std::size_t out_degree(const typename ImplicitGraphView<G>::state_type& v, const ImplicitGraphView<G>& g) {
  auto [b, e] = g.out_edges(v);
  return static_cast<std::size_t>(std::distance(b, e));
}
template <class Edge>
double get(EdgeWeightMap<Edge>, const Edge& e) {
  return e.weight;
}

// Hash of packed states, for associative property maps.
struct StateHash {
  template <class S>
  std::size_t operator()(const S& s) const noexcept {
    return static_cast<std::size_t>(search::state_hash(s));
  }
};

}  // namespace ltlmp::bgl

namespace boost {

template <class G>
struct graph_traits<ltlmp::bgl::ImplicitGraphView<G>> {
  using View = ltlmp::bgl::ImplicitGraphView<G>;
  using vertex_descriptor = typename View::state_type;
  using edge_descriptor = typename View::Edge;
  using directed_category = directed_tag;
  using edge_parallel_category = allow_parallel_edge_tag;
  using traversal_category = incidence_graph_tag;
  using out_edge_iterator = typename View::EdgeIterator;
  using degree_size_type = std::size_t;
  // Not a VertexListGraph: the vertices are not known up front (so BGL
  // keeps per-vertex data in maps that grow, indexed by an index map).
  static vertex_descriptor null_vertex() { return vertex_descriptor{}; }
};

template <class Edge>
struct property_traits<ltlmp::bgl::EdgeWeightMap<Edge>> {
  using value_type = double;
  using reference = double;
  using key_type = Edge;
  using category = readable_property_map_tag;
};

}  // namespace boost
