#pragma once
// The product's quotient by its symmetries (symmetry.hpp): the same implicit
// graph, but every state is replaced by the canonical member of its orbit,
// so a search stores one state per orbit. Satisfies search::ImplicitGraph;
// heuristics written for the product evaluate its (canonical, hence real)
// states unchanged.

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <ltlmp/product/product.hpp>
#include <ltlmp/product/symmetry.hpp>

namespace ltlmp::product {

template <abstraction::Abstraction A>
class ReducedProduct {
 public:
  using state_type = typename Product<A>::state_type;

  ReducedProduct(const Product<A>& p, const Symmetry<A>& sym) : p_(&p), sym_(&sym) {}

  const Product<A>& product() const noexcept { return *p_; }
  state_type canonical(const state_type& s) const { return p_->pack(sym_->canonical(p_->node(s)), p_->dfa_state(s)); }

  state_type initial() const { return canonical(p_->initial()); }
  bool is_goal(const state_type& s) const { return p_->is_goal(s); }
  std::size_t bytes() const noexcept { return p_->bytes(); }
  bool integral_costs() const noexcept { return p_->integral_costs(); }

  template <class F>
  void for_each_successor(const state_type& s, F&& f) const {
    p_->for_each_successor(s, [&](const state_type& t, double c) { f(canonical(t), c); });
  }

  // A path of the product whose states have the canonical forms of `path`
  // (a path of this graph from initial()), each edge the cheapest that
  // does: its cost (added to *cost) is at most that of `path`. Throws
  // std::logic_error when `path` is not a path of this graph.
  std::vector<state_type> concretize(const std::vector<state_type>& path, double* cost = nullptr) const {
    std::vector<state_type> out;
    if (path.empty()) return out;
    out.push_back(p_->initial());
    for (std::size_t k = 1; k < path.size(); ++k) {
      bool found = false;
      state_type best{};
      double best_cost = std::numeric_limits<double>::infinity();
      p_->for_each_successor(out.back(), [&](const state_type& t, double c) {
        if (c < best_cost && canonical(t) == path[k]) {
          best = t;
          best_cost = c;
          found = true;
        }
      });
      if (!found) throw std::logic_error("reduced guide: no product edge realises step " + std::to_string(k));
      out.push_back(best);
      if (cost) *cost += best_cost;
    }
    return out;
  }

 private:
  const Product<A>* p_;
  const Symmetry<A>* sym_;
};

}  // namespace ltlmp::product
