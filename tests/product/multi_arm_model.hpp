#pragma once
// An independent model of the multi-arm abstraction (docs/abstractions.md,
// "Several arms") on plain structs, with a Dijkstra of its own over it and
// the DFA, and random two-arm scenes: what test_multi_arm and
// test_makespan compare the library with.
#include <limits>
#include <map>
#include <queue>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <ltlmp/automaton/dfa.hpp>
#include <ltlmp/scene/scenario.hpp>

#include <initializer_list>
#include <optional>

#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/product/guide.hpp>

#include "helpers.hpp"
#include "random_tasks.hpp"

namespace multi_model {

using namespace ltlmp;

// ---- An independent model: the semantics written out on plain structs. ----
struct Model {
  std::vector<int> pos;          // location, or -1 - k when arm k holds it
  std::vector<int> ee, held, act;   // per arm; held -1: none; act 0 MOVE 1 GRASP 2 HOLD 3 PLACE
  auto key() const { return std::tie(pos, ee, held, act); }
  bool operator<(const Model& o) const { return key() < o.key(); }
};

// Successors with their weights, straight from docs/abstractions.md.
inline std::vector<std::pair<Model, double>> successors(const scene::Scenario& s, const Model& m) {
  std::vector<std::pair<Model, double>> out;
  const int L = static_cast<int>(s.num_locations());
  auto at = [&](int loc) {
    for (std::size_t i = 0; i < m.pos.size(); ++i)
      if (m.pos[i] == loc) return static_cast<int>(i);
    return -1;
  };
  for (std::size_t k = 0; k < s.num_arms(); ++k) {
    const auto& arm = s.arms()[k];
    const int e = m.ee[k];
    auto moves = [&](double w) {
      for (auto v : s.adjacency()[static_cast<std::size_t>(e)])
        if (arm.reach[v]) {
          Model n = m;
          n.ee[k] = static_cast<int>(v);
          out.push_back({n, w});
        }
    };
    switch (m.act[k]) {
      case 0:
        moves(1);
        if (e < L) { Model n = m; n.act[k] = 1; out.push_back({n, 0}); }
        break;
      case 1:
        if (const int i = at(e); i >= 0) {
          Model n = m;
          n.pos[static_cast<std::size_t>(i)] = -1 - static_cast<int>(k);
          n.held[k] = i;
          n.act[k] = 2;
          out.push_back({n, 0});
        }
        break;
      case 2:
        moves(1);
        if (e < L) { Model n = m; n.act[k] = 3; out.push_back({n, 0}); }
        if (s.is_handoff(static_cast<std::uint32_t>(e)))
          for (std::size_t t = 0; t < s.num_arms(); ++t)
            if (t != k && m.ee[t] == e && m.act[t] == 0) {
              Model n = m;
              n.pos[static_cast<std::size_t>(m.held[k])] = -1 - static_cast<int>(t);
              n.held[t] = m.held[k];
              n.act[t] = 2;
              n.held[k] = -1;
              n.act[k] = 0;
              out.push_back({n, 1});
            }
        break;
      case 3:
        if (at(e) < 0) {
          Model n = m;
          n.pos[static_cast<std::size_t>(m.held[k])] = e;
          n.held[k] = -1;
          n.act[k] = 0;
          out.push_back({n, 0});
        }
        break;
      default: break;
    }
  }
  return out;
}

inline Model initial_model(const scene::Scenario& s) {
  Model m;
  for (const auto& o : s.objects()) m.pos.push_back(static_cast<int>(o.at));
  for (const auto& a : s.arms()) {
    m.ee.push_back(static_cast<int>(a.start));
    m.held.push_back(-1);
    m.act.push_back(0);
  }
  return m;
}

// The letter of a model over the DFA's propositions, from the labels.
inline automaton::Letter letter_of(const scene::Scenario& s, const automaton::Dfa& dfa, const Model& m) {
  automaton::Letter l = 0;
  for (std::size_t i = 0; i < dfa.aps().size(); ++i) {
    const auto p = s.proposition(dfa.aps()[i]).proposition;
    const int at = m.pos[p->object];
    if (at >= 0 && s.has_label(static_cast<std::uint32_t>(at), p->label)) l |= automaton::Letter{1} << i;
  }
  return l;
}

// Least cost to acceptance in the model x DFA (infinity: none).
inline double model_optimum(const scene::Scenario& s, const automaton::Dfa& dfa) {
  using Node = std::pair<Model, automaton::State>;
  std::map<Node, double> dist;
  using Item = std::pair<double, Node>;
  auto cmp = [](const Item& a, const Item& b) { return a.first > b.first; };
  std::priority_queue<Item, std::vector<Item>, decltype(cmp)> open(cmp);
  const Model m0 = initial_model(s);
  const auto q0 = dfa.step(dfa.initial(), letter_of(s, dfa, m0));
  if (dfa.is_sink(q0)) return std::numeric_limits<double>::infinity();
  dist[{m0, q0}] = 0;
  open.push({0, {m0, q0}});
  while (!open.empty()) {
    auto [d, n] = open.top();
    open.pop();
    if (d > dist[n]) continue;
    if (dfa.accepting(n.second)) return d;
    const auto l = letter_of(s, dfa, n.first);
    for (auto& [m, w] : successors(s, n.first)) {
      const auto lm = letter_of(s, dfa, m);
      const auto q = lm == l ? n.second : dfa.step(n.second, lm);
      if (dfa.is_sink(q)) continue;
      Node next{m, q};
      auto it = dist.find(next);
      if (it == dist.end() || d + w < it->second) {
        dist[next] = d + w;
        open.push({d + w, next});
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

// A random scene of two arms: the random one-arm scene's locations, objects
// and graph, each arm reaching a random part of it (always where it starts).
inline std::string random_two_arm_scene(std::mt19937& rng) {
  std::string y = testing::random_scenario(rng);
  const bool graph = y.find("location_graph") != std::string::npos;
  std::vector<std::string> nodes;
  for (std::size_t p = y.find("name: L"); p != std::string::npos; p = y.find("name: L", p + 1))
    nodes.push_back(y.substr(p + 6, y.find(',', p) - p - 6));
  const std::vector<std::string> inter = graph ? std::vector<std::string>{"M", "N"} : std::vector<std::string>{"I"};
  std::uniform_int_distribution<int> coin(0, 3);
  y += "robot:\n  arms:\n";
  for (int k = 0; k < 2; ++k) {
    const std::string start = inter[static_cast<std::size_t>(k) % inter.size()];
    y += "    - {name: arm" + std::to_string(k) + ", at: " + start + ", reach: [" + start;
    for (const auto& n : inter)
      if (n != start && coin(rng) != 0) y += ", " + n;
    for (const auto& n : nodes)
      if (coin(rng) != 0) y += ", " + n;
    y += "]}\n";
  }
  return y;
}

// A random two-arm scene and a formula over it that translates.
struct TwoArmCase {
  std::string yaml, formula;
  scene::Scenario scene;
  automaton::Dfa dfa;
};
inline std::optional<TwoArmCase> random_two_arm_case(std::mt19937& rng) {
  std::string yaml = random_two_arm_scene(rng);
  auto s = testing::from_yaml(yaml);
  std::string f = testing::random_formula(rng, s);
  auto t = automaton::translate(f);
  if (!t) return std::nullopt;
  return TwoArmCase{std::move(yaml), std::move(f), std::move(s), std::move(*t.dfa)};
}

// f(scene, formula, dfa) for `count` random two-arm cases (scenes whose
// formula does not translate are drawn again), the case in the messages.
template <class F>
void for_each_two_arm_case(std::mt19937& rng, int count, F&& f) {
  for (int done = 0; done < count;)
    if (const auto c = random_two_arm_case(rng)) {
      ++done;
      INFO(c->yaml << c->formula);
      f(c->scene, c->formula, c->dfa);
    }
}

// One guide per strategy, in order, under `cost`; they must agree on the
// status (solved, or infeasible).
template <class P>
std::vector<product::Guide<typename P::state_type>> agreeing_guides(const P& p, product::Cost cost,
                                                                   std::initializer_list<product::Strategy> strategies) {
  std::vector<product::Guide<typename P::state_type>> out;
  for (const auto st : strategies) {
    product::GuideOptions o;
    o.strategy = st;
    o.cost = cost;
    out.push_back(product::find_guide(p, o));
    REQUIRE(out.back().status == out.front().status);
  }
  return out;
}

}  // namespace multi_model
