// A heuristic of one's own (docs/extending.md): anything callable on a
// product state returning a double (infinity prunes) plugs into
// search::best_first. This one is for tasks of the form F(object@label):
// the fewest location-graph hops from where the object is (or the end
// effector, when it is held) to a location with the label, each hop a HOLD
// move of weight 1 under the initial weights -- consistent, so A* stays
// optimal; `integral()` lets A* use the bucket queue.
//
//   custom_heuristic data/scenarios/baxter.yaml can trash
#include <cstdio>
#include <limits>
#include <string>

#include <ltlmp/abstraction/manipulation.hpp>
#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/ltl/parse.hpp>
#include <ltlmp/product/product.hpp>
#include <ltlmp/scene/load.hpp>
#include <ltlmp/search/best_first.hpp>

namespace {

using ltlmp::abstraction::Manipulation;
using Product = ltlmp::product::Product<Manipulation>;

class HopsToLabel {
 public:
  HopsToLabel(const Product& p, std::uint32_t object, const std::string& label) : p_(&p), object_(object) {
    const auto& s = p.abstraction().scenario();
    dist_.assign(s.num_nodes(), std::numeric_limits<double>::infinity());
    for (std::uint32_t n = 0; n < s.num_nodes(); ++n)
      for (std::uint32_t l = 0; l < s.num_locations(); ++l)
        if (s.has_label(l, label) && s.hops(n, l) != ltlmp::scene::Scenario::kNoPath)
          dist_[n] = std::min(dist_[n], static_cast<double>(s.hops(n, l)));
  }
  double operator()(std::uint64_t state) const {
    if (p_->is_goal(state)) return 0;
    const auto v = p_->node(state);
    const auto& a = p_->abstraction();
    std::uint32_t where = a.object_location(v, object_);
    if (where == ltlmp::abstraction::kGripper) where = a.ee(v);
    return dist_[where];
  }
  static constexpr bool integral() { return true; }

 private:
  const Product* p_;
  std::uint32_t object_;
  std::vector<double> dist_;
};

}  // namespace

int main(int argc, char** argv) {
  using namespace ltlmp;
  if (argc < 4) {
    std::fprintf(stderr, "usage: custom_heuristic SCENARIO OBJECT LABEL\n");
    return 2;
  }
  auto loaded = scene::load_scenario_file(argv[1]);
  if (!loaded) {
    std::fprintf(stderr, "%s\n", loaded.error.c_str());
    return 2;
  }
  const scene::Scenario& s = *loaded.scenario;
  const auto object = s.object_index(argv[2]);
  const std::string formula = std::string("F(") + argv[2] + "@" + argv[3] + ")";
  auto t = automaton::translate(formula);
  if (!object || !t || !s.check_formula(*ltl::parse(formula).formula).empty()) {
    std::fprintf(stderr, "unknown object or label in %s\n", formula.c_str());
    return 2;
  }
  Manipulation abs(s);
  Product p(abs, *t.dfa, s);
  auto mine = search::best_first(p, HopsToLabel(p, *object, argv[3]), search::AStar{});
  auto dijkstra = search::best_first(p);   // no heuristic: the reference
  std::printf("%s: A* with hops-to-label cost %g, %llu expanded; Dijkstra cost %g, %llu expanded\n",
              formula.c_str(), mine.cost, static_cast<unsigned long long>(mine.stats.expanded), dijkstra.cost,
              static_cast<unsigned long long>(dijkstra.stats.expanded));
  return mine && mine.cost == dijkstra.cost ? 0 : 1;
}
