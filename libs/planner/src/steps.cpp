#include "ltlmp/planner/steps.hpp"

#include <algorithm>

#include <fmt/core.h>

namespace ltlmp::planner {

using abstraction::Action;
using abstraction::kGripper;

std::string node_name(const scene::Scenario& s, std::uint32_t node) {
  return node == kGripper ? "gripper" : s.node_name(node);
}

PlanStep to_plan_step(const scene::Scenario& s, const product::GuideStep& g) {
  PlanStep p;
  p.action = std::string(abstraction::to_string(g.step.action));
  p.ee = s.node_name(g.step.ee);
  if (g.step.holding) p.holding = s.objects()[*g.step.holding].name;
  for (std::size_t o = 0; o < s.num_objects(); ++o) p.objects.emplace_back(s.objects()[o].name, node_name(s, g.step.objects[o]));
  p.dfa_state = g.dfa_state;
  return p;
}

std::vector<std::string> readable_guide(const scene::Scenario& s, const std::vector<product::GuideStep>& steps) {
  std::vector<std::string> out;
  std::size_t i = 1;
  while (i < steps.size()) {
    const auto& prev = steps[i - 1].step;
    const auto& cur = steps[i].step;
    if (cur.action == prev.action && (cur.action == Action::Move || cur.action == Action::Hold)) {
      std::size_t j = i;
      std::vector<std::string> via;
      while (j + 1 < steps.size() && steps[j + 1].step.action == cur.action) via.push_back(node_name(s, steps[j++].step.ee));
      const auto& last = steps[j].step;
      std::string line = cur.action == Action::Move
                             ? fmt::format("move to {}", node_name(s, last.ee))
                             : fmt::format("carry {} to {}", s.objects()[*last.holding].name, node_name(s, last.ee));
      if (!via.empty()) {
        line += " (via";
        for (const auto& v : via) line += " " + v;
        line += ")";
      }
      out.push_back(line);
      i = j + 1;
      continue;
    }
    if (cur.action == Action::Hold && prev.action == Action::Grasp)
      out.push_back(fmt::format("grasp {} at {}", s.objects()[*cur.holding].name, node_name(s, cur.ee)));
    else if (cur.action == Action::Move && prev.action == Action::Place)
      out.push_back(fmt::format("place {} at {}", s.objects()[*prev.holding].name, node_name(s, cur.ee)));
    if (steps[i].dfa_state != steps[i - 1].dfa_state && !out.empty())
      out.back() += fmt::format("   [task state {} -> {}]", steps[i - 1].dfa_state, steps[i].dfa_state);
    ++i;
  }
  return out;
}

abstraction::Step lift(const scene::Reduction& r, const scene::Scenario& original, const abstraction::Step& step) {
  abstraction::Step out;
  out.action = step.action;
  out.ee = r.node_of[step.ee];
  if (step.holding) out.holding = r.object_of[*step.holding];
  // Every original object, in order: a left-out one where it starts, else
  // the reduced step's (renumbered).
  out.objects.reserve(original.num_objects());
  std::size_t next = 0;
  for (std::uint32_t o = 0; o < original.num_objects(); ++o) {
    if (next < r.object_of.size() && r.object_of[next] == o) {
      const std::uint32_t at = step.objects[next++];
      out.objects.push_back(at == abstraction::kGripper ? abstraction::kGripper : r.node_of[at]);
    } else {
      out.objects.push_back(original.objects()[o].at);
    }
  }
  return out;
}

std::optional<abstraction::Step> lower(const scene::Reduction& r, const scene::Scenario& original,
                                       const abstraction::Step& step) {
  constexpr std::uint32_t kNone = 0xffffffffu;
  if (step.objects.size() != original.num_objects() || step.ee >= r.reduced_node_.size()) return std::nullopt;
  for (auto o : r.dropped)
    if (step.objects[o] != original.objects()[o].at) return std::nullopt;
  abstraction::Step out;
  out.action = step.action;
  out.ee = r.reduced_node(step.ee);
  if (out.ee == kNone) return std::nullopt;
  out.objects.reserve(r.object_of.size());
  for (std::uint32_t k = 0; k < r.object_of.size(); ++k) {
    const std::uint32_t at = step.objects[r.object_of[k]];
    if (at == abstraction::kGripper) {
      out.objects.push_back(at);
      continue;
    }
    if (at >= r.reduced_node_.size() || r.reduced_node(at) == kNone) return std::nullopt;
    out.objects.push_back(r.reduced_node(at));
  }
  if (step.holding) {
    const auto it = std::find(r.object_of.begin(), r.object_of.end(), *step.holding);
    if (it == r.object_of.end()) return std::nullopt;  // a left-out object held
    out.holding = static_cast<std::uint32_t>(it - r.object_of.begin());
  }
  return out;
}

}  // namespace ltlmp::planner
