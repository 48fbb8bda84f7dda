#include "dead_facts.hpp"

#include <algorithm>
#include <fmt/core.h>

namespace ltlmp::planner::detail {
namespace {

// "a, b and c" of at most 8 names ("and 3 more" beyond).
std::string name_list(const std::vector<std::string>& names) {
  std::string out;
  const std::size_t shown = std::min<std::size_t>(names.size(), 8);
  for (std::size_t i = 0; i < shown; ++i) {
    if (i > 0) out += i + 1 == shown && names.size() == shown ? " and " : ", ";
    out += names[i];
  }
  if (names.size() > shown) out += fmt::format(" and {} more", names.size() - shown);
  return out;
}

}  // namespace

FoldedFacts fold_facts(const std::vector<DeadFact>& facts, const scene::Scenario& s,
                       const std::vector<std::pair<std::size_t, std::size_t>>& unreachable) {
  FoldedFacts out;
  std::vector<bool> done(facts.size(), false);
  std::vector<std::pair<std::size_t, std::size_t>> causes;  // (object, location), in order of discovery
  for (std::size_t i = 0; i < facts.size(); ++i) {
    if (done[i]) continue;
    // The facts of the same action, cause and held object: one per arrangement.
    std::vector<const DeadFact*> group;
    for (std::size_t j = i; j < facts.size(); ++j)
      if (!done[j] && facts[j].action == facts[i].action && facts[j].because == facts[i].because &&
          facts[j].held == facts[i].held && facts[j].placement.size() == facts[i].placement.size()) {
        done[j] = true;
        group.push_back(&facts[j]);
      }
    const DeadFact& f = facts[i];  // the group's first
    std::string state;
    std::vector<std::string> anywhere;
    std::size_t named = 0, resting = 0;
    for (std::size_t o = 0; o < f.placement.size(); ++o) {
      const bool same = std::all_of(group.begin(), group.end(), [&](const DeadFact* g) {
        return g->placement[o] == f.placement[o];
      });
      if (!same) {
        anywhere.push_back(s.objects()[o].name);
        continue;
      }
      if (f.placement[o] < 0) continue;
      const auto at = static_cast<std::size_t>(f.placement[o]);
      // An object that stays put in every folded state and cannot be
      // grasped there: what the facts wait for can never happen.
      if (std::find(unreachable.begin(), unreachable.end(), std::pair{at, o}) != unreachable.end() &&
          std::find(causes.begin(), causes.end(), std::pair{o, at}) == causes.end())
        causes.emplace_back(o, at);
      ++resting;
      if (named == 8) continue;
      state += fmt::format("{}{} rests at {}", state.empty() ? "" : ", ", s.objects()[o].name, s.locations()[at].name);
      ++named;
    }
    if (resting > named) state += fmt::format(" and {} more", resting - named);
    if (f.held) state += fmt::format("{}{} is held", state.empty() ? "" : ", ", s.objects()[*f.held].name);
    if (state.empty()) state = "nothing rests anywhere";
    // (Facts are distinct: a group of several differs in some placement.)
    if (!anywhere.empty())
      state += fmt::format(", wherever {} {} ({} arrangements)", name_list(anywhere),
                           anywhere.size() == 1 ? "rests" : "rest", group.size());
    out.facts.push_back(fmt::format("{} is impossible while {}: {}", f.action, state, f.because));
  }
  for (const auto& [o, l] : causes)
    out.causes.push_back(fmt::format("{} cannot be moved from {}: no grasp of it there has a pre-image "
                                     "(stats.unreachable)",
                                     s.objects()[o].name, s.locations()[l].name));
  return out;
}

void add_fact(std::vector<DeadFact>& facts, DeadFact fact) {
  if (std::find(facts.begin(), facts.end(), fact) == facts.end()) facts.push_back(std::move(fact));
}

namespace {
std::string minimal_text(const PlanExplanation& e) {
  std::string joined;
  for (const auto& c : e.conjuncts) joined += (joined.empty() ? "" : " & ") + c;
  return e.conjuncts.size() == 1 ? joined + " alone has no guide" : "these conjuncts together have none: " + joined;
}
}  // namespace

void explain_infeasible(PlanExplanation& e, const std::vector<DeadFact>& facts, const scene::Scenario& s,
                        const std::vector<std::pair<std::size_t, std::size_t>>& unreachable,
                        const std::string& abstraction, const std::string& formula) {
  // One fact per action and cause, the arrangements of objects that do not
  // matter folded; led by what cannot be moved.
  FoldedFacts folded = fold_facts(facts, s, unreachable);
  e.facts = std::move(folded.facts);
  e.causes = std::move(folded.causes);
  if (facts.empty()) {
    e.text = "no guide exists in the " + abstraction + " abstraction";
    if (!unreachable.empty()) e.text += " without the grasps and places that have no pre-image (stats.unreachable)";
  } else {
    e.text = facts.size() == 1
                 ? std::string("no guide remains once the transition that the geometry rules out is removed")
                 : fmt::format("no guide remains once the {} transitions that the geometry rules out are removed",
                               facts.size());
  }
  if (e.conjuncts.size() > 1 || (e.conjuncts.size() == 1 && e.conjuncts.front() != formula))
    e.text += "; " + minimal_text(e);
  if (!e.causes.empty()) {
    std::string lead;
    for (const auto& c : e.causes) lead += (lead.empty() ? "" : "; ") + c.substr(0, c.find(':'));
    e.text = lead + ", so " + e.text;
  }
}

}  // namespace ltlmp::planner::detail
