#include <ltlmp/scene/scenario.hpp>

#include <algorithm>
#include <stdexcept>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/breadth_first_search.hpp>

namespace ltlmp::scene {

const std::string& Scenario::node_name(std::uint32_t node) const noexcept {
  return node < locations_.size() ? locations_[node].name
                                  : intermediates_[node - locations_.size()];
}

std::optional<std::uint32_t> Scenario::node_index(std::string_view name) const noexcept {
  for (std::uint32_t i = 0; i < num_nodes(); ++i)
    if (node_name(i) == name) return i;
  return std::nullopt;
}

std::optional<std::uint32_t> Scenario::object_index(std::string_view name) const noexcept {
  for (std::uint32_t i = 0; i < objects_.size(); ++i)
    if (objects_[i].name == name) return i;
  return std::nullopt;
}

bool Scenario::has_label(std::uint32_t loc, std::string_view label) const noexcept {
  if (loc >= locations_.size()) return false;
  const Location& l = locations_[loc];
  return l.name == label || std::find(l.labels.begin(), l.labels.end(), label) != l.labels.end();
}

std::optional<std::string> Scenario::task(std::string_view name) const {
  for (const auto& [n, f] : tasks_)
    if (n == name) return f;
  return std::nullopt;
}

std::string Scenario::one_arm_error() const {
  if (arms_.size() > 1)
    return "the scene has " + std::to_string(arms_.size()) + " arms; the one-arm abstractions plan for one (use the multi abstraction)";
  if (std::find(arms_[0].reach.begin(), arms_[0].reach.end(), false) != arms_[0].reach.end())
    return "arm '" + arms_[0].name + "' does not reach every node; the one-arm abstractions assume it does (use the multi abstraction)";
  return {};
}

void Scenario::finish() {
  // No robot.arms: one arm at the robot's start that reaches everything.
  if (arms_.empty()) arms_.push_back(Arm{"arm", robot_start_, std::vector<bool>(num_nodes(), true)});
  robot_start_ = arms_[0].start;
  if (handoff_.size() != num_nodes()) handoff_.assign(num_nodes(), false);
  all_labels_.clear();
  for (const Location& l : locations_) {
    all_labels_.push_back(l.name);
    all_labels_.insert(all_labels_.end(), l.labels.begin(), l.labels.end());
  }
  std::sort(all_labels_.begin(), all_labels_.end());
  all_labels_.erase(std::unique(all_labels_.begin(), all_labels_.end()), all_labels_.end());
  for (auto& adj : adjacency_) {
    std::sort(adj.begin(), adj.end());
    adj.erase(std::unique(adj.begin(), adj.end()), adj.end());
  }
  // Fewest hops between all pairs: a breadth-first search from every node
  // of the location graph (Boost.Graph), recording tree-edge distances.
  const std::size_t n = num_nodes();
  boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS> g(n);
  for (std::uint32_t u = 0; u < n; ++u)
    for (std::uint32_t v : adjacency_[u])
      if (u < v) boost::add_edge(u, v, g);
  hops_.assign(n * n, kNoPath);
  for (std::uint32_t s = 0; s < n; ++s) {
    std::uint32_t* d = &hops_[s * n];
    d[s] = 0;
    boost::breadth_first_search(
        g, s, boost::visitor(boost::make_bfs_visitor(boost::record_distances(d, boost::on_tree_edge()))));
  }
}

std::vector<std::uint32_t> Scenario::shortest_path(std::uint32_t from, std::uint32_t to) const {
  if (hops(from, to) == kNoPath) return {};
  std::vector<std::uint32_t> path{from};
  std::uint32_t u = from;
  while (u != to) {
    for (std::uint32_t v : adjacency_[u])
      if (hops(v, to) + 1 == hops(u, to)) { u = v; break; }
    path.push_back(u);
  }
  return path;
}

namespace {
std::string join(std::span<const std::string> xs) {
  std::string out;
  for (const auto& x : xs) out += (out.empty() ? "" : ", ") + x;
  return out;
}
}  // namespace

Scenario::PropositionLookup Scenario::proposition(std::string_view ap) const {
  const auto at = ap.find('@');
  if (at == std::string_view::npos) {
    std::vector<std::string> objs;
    for (const auto& o : objects_) objs.push_back(o.name);
    return {std::nullopt, "proposition '" + std::string(ap) +
                              "' is not of the form OBJECT@LABEL (objects: " + join(objs) +
                              "; labels: " + join(all_labels_) + ")"};
  }
  const std::string_view obj = ap.substr(0, at), label = ap.substr(at + 1);
  auto o = object_index(obj);
  if (!o) {
    std::vector<std::string> objs;
    for (const auto& x : objects_) objs.push_back(x.name);
    return {std::nullopt, "proposition '" + std::string(ap) + "' names unknown object '" +
                              std::string(obj) + "' (valid objects: " + join(objs) + ")"};
  }
  if (!std::binary_search(all_labels_.begin(), all_labels_.end(), label))
    return {std::nullopt, "proposition '" + std::string(ap) + "' names unknown label '" +
                              std::string(label) + "' (valid labels: " + join(all_labels_) + ")"};
  return {Proposition{*o, std::string(label)}, {}};
}

std::string Scenario::check_formula(const ltl::Formula& f) const {
  for (const ltl::Formula& a : f.aps()) {
    auto r = proposition(a.ap_name());
    if (!r.proposition) return r.error;
  }
  return {};
}

std::vector<std::uint64_t> Scenario::letter_masks(std::span<const std::string> aps) const {
  if (aps.size() > 64) throw std::invalid_argument("more than 64 propositions");
  std::vector<std::uint64_t> masks(objects_.size() * locations_.size(), 0);
  for (std::size_t i = 0; i < aps.size(); ++i) {
    auto r = proposition(aps[i]);
    if (!r.proposition) throw std::invalid_argument(r.error);
    for (std::uint32_t loc = 0; loc < locations_.size(); ++loc)
      if (has_label(loc, r.proposition->label))
        masks[r.proposition->object * locations_.size() + loc] |= std::uint64_t{1} << i;
  }
  return masks;
}

}  // namespace ltlmp::scene
