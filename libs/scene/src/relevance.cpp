#include <ltlmp/scene/relevance.hpp>

#include <algorithm>
#include <map>

#include "builder.hpp"

namespace ltlmp::scene {

namespace {
constexpr std::uint32_t kNone = 0xffffffffu;
}

std::optional<Reduction> reduce_irrelevant(const Scenario& s, std::span<const std::string> aps) {
  return reduce_irrelevant(s, aps, {});
}

std::optional<Reduction> reduce_irrelevant(const Scenario& s, std::span<const std::string> aps,
                                           std::span<const std::uint32_t> also_named) {
  const auto L = static_cast<std::uint32_t>(s.num_locations());
  const auto n = static_cast<std::uint32_t>(s.num_objects());
  std::vector<bool> named(n, false);
  for (auto o : also_named)
    if (o < n) named[o] = true;
  std::vector<std::string> labels;
  for (const auto& ap : aps) {
    auto p = s.proposition(ap).proposition;
    if (!p) return std::nullopt;   // not this scene's atom: nothing is known to be irrelevant
    named[p->object] = true;
    labels.push_back(p->label);
  }
  // No arm's start is ever freed (the reduced scene keeps its node).
  auto starts_arm = [&](std::uint32_t l) {
    return std::any_of(s.arms().begin(), s.arms().end(), [&](const Arm& a) { return a.start == l; });
  };
  auto inert = [&](std::uint32_t l) {
    return !starts_arm(l) && std::none_of(labels.begin(), labels.end(), [&](const std::string& lab) { return s.has_label(l, lab); });
  };
  // Twin classes of inert locations: the same neighbour set, reached by the
  // same arms, a handoff spot or not (with several arms, a twin must serve
  // each arm as the freed spot would). The key: neighbours, then per arm
  // whether it reaches l, then the handoff flag (kNone separates them).
  std::map<std::vector<std::uint32_t>, std::vector<std::uint32_t>> classes;
  for (std::uint32_t l = 0; l < L; ++l)
    if (inert(l)) {
      std::vector<std::uint32_t> key = s.adjacency()[l];
      key.push_back(kNone);
      for (const Arm& a : s.arms()) key.push_back(a.reach[l] ? 1 : 0);
      key.push_back(s.is_handoff(l) ? 1 : 0);
      classes[key].push_back(l);
    }
  std::vector<std::uint32_t> class_of(L, 0xffffffffu), size;
  for (const auto& [nb, locs] : classes) {
    for (auto l : locs) class_of[l] = static_cast<std::uint32_t>(size.size());
    size.push_back(static_cast<std::uint32_t>(locs.size()));
  }
  // Candidates per class: unnamed objects starting there.
  std::vector<std::uint32_t> cand(size.size(), 0);
  for (std::uint32_t o = 0; o < n; ++o)
    if (!named[o] && class_of[s.objects()[o].at] != 0xffffffffu) ++cand[class_of[s.objects()[o].at]];
  // Greatest fixpoint: a class keeps its candidates while |T| >= n - |U \ T|
  // (equivalently |T| - |U ∩ T| >= n - |U|); dropping a class can only make
  // the others' condition harder.
  std::vector<bool> keep(size.size());
  for (std::size_t c = 0; c < size.size(); ++c) keep[c] = cand[c] > 0;
  for (bool changed = true; changed;) {
    changed = false;
    std::uint32_t total = 0;
    for (std::size_t c = 0; c < size.size(); ++c)
      if (keep[c]) total += cand[c];
    for (std::size_t c = 0; c < size.size(); ++c)
      if (keep[c] && size[c] + (total - cand[c]) < n) keep[c] = false, changed = true;
  }
  Reduction r;
  std::vector<bool> drop_loc(L, false);
  for (std::uint32_t o = 0; o < n; ++o) {
    const auto at = s.objects()[o].at;
    if (!named[o] && class_of[at] != 0xffffffffu && keep[class_of[at]]) {
      r.dropped.push_back(o);
      r.freed.push_back(at);
      drop_loc[at] = true;
    }
  }
  // Nothing left to plan for (every object dropped) is not worth a scene.
  if (r.dropped.empty() || r.dropped.size() == n) return std::nullopt;

  // Node numbering: kept locations of interest, then the intermediates. The
  // freed spots go: each has a kept twin (|T| - |U ∩ T| >= n - |U| >= 1)
  // with its neighbours, so no distance between the other nodes changes.
  r.reduced_node_.assign(s.num_nodes(), kNone);
  for (std::uint32_t l = 0; l < L; ++l)
    if (!drop_loc[l]) r.node_of.push_back(l);
  for (std::uint32_t k = L; k < s.num_nodes(); ++k) r.node_of.push_back(k);
  for (std::uint32_t k = 0; k < r.node_of.size(); ++k) r.reduced_node_[r.node_of[k]] = k;

  ScenarioBuilder b;
  b.name() = s.name();
  b.path() = s.path();
  for (std::uint32_t l = 0; l < L; ++l)
    if (!drop_loc[l]) b.locations().push_back(s.locations()[l]);
  for (std::uint32_t k = static_cast<std::uint32_t>(b.locations().size()); k < r.node_of.size(); ++k)
    b.intermediates().push_back(s.node_name(r.node_of[k]));
  for (std::uint32_t o = 0; o < n; ++o) {
    if (std::binary_search(r.dropped.begin(), r.dropped.end(), o)) continue;
    r.object_of.push_back(o);
    b.objects().push_back(Object{s.objects()[o].name, r.reduced_node_[s.objects()[o].at]});
  }
  b.robot_start() = r.reduced_node_[s.robot_start()];
  if (s.declares_arms()) {
    for (const Arm& a : s.arms()) {
      Arm m{a.name, r.reduced_node_[a.start], {}};
      for (auto k : r.node_of) m.reach.push_back(a.reach[k]);
      b.arms().push_back(std::move(m));
    }
    b.declares_arms() = true;
    for (auto k : r.node_of) b.handoff().push_back(s.is_handoff(k));
  }
  b.adjacency().resize(r.node_of.size());
  for (std::uint32_t k = 0; k < r.node_of.size(); ++k) {
    for (auto m : s.adjacency()[r.node_of[k]])
      if (r.reduced_node_[m] != kNone) b.adjacency()[k].push_back(r.reduced_node_[m]);
    std::sort(b.adjacency()[k].begin(), b.adjacency()[k].end());
  }
  b.tasks() = s.tasks();
  b.geometry() = s.geometry_yaml();
  r.scenario = b.finish();
  return r;
}

}  // namespace ltlmp::scene
