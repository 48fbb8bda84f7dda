// Scenario files (docs/scenarios.md, contracts §4) as `task-plan` reads them:
// load, then each named task checked against the scene and translated
// (planner::task_dfa, the CLI's --task path), then the relevance reduction
// the search runs on. A refused task is exit 2 in the CLI
// (std::invalid_argument here); anything else escaping is a bug.
#include <ltlmp/planner/task_plan.hpp>
#include <ltlmp/scene/load.hpp>
#include <ltlmp/scene/relevance.hpp>

#include <stdexcept>

#include "common.hpp"

using namespace ltlmp;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto loaded = scene::load_scenario_string(fuzz::text(data, size), "<fuzz>");
  if (!loaded) return 0;
  const scene::Scenario& s = *loaded.scenario;
  for (const auto& [name, formula] : s.tasks()) {
    try {
      const auto t = planner::task_dfa(s, "<fuzz>", name, "", automaton::Semantics::CoSafe);
      const auto r = scene::reduce_irrelevant(s, t.dfa.aps());
      if (r && r->scenario.objects().size() + r->dropped.size() != s.objects().size())
        fuzz::wrong("relevance loses track of objects");
    } catch (const std::invalid_argument&) {
    }
  }
  return 0;
}
