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
  if (!g.step.arms.empty()) {
    p.arm = s.arms()[g.step.arm].name;
    for (std::size_t k = 0; k < g.step.arms.size(); ++k) {
      const auto& a = g.step.arms[k];
      PlanArm pa;
      pa.name = s.arms()[k].name;
      pa.action = std::string(abstraction::to_string(a.action));
      pa.ee = s.node_name(a.ee);
      if (a.holding) pa.holding = s.objects()[*a.holding].name;
      p.arms.push_back(std::move(pa));
    }
  }
  return p;
}

namespace {
// A guide of several arms, one line per action of an arm (runs of one
// arm's moves or carries merged), each named by its arm.
std::vector<std::string> readable_arms(const scene::Scenario& s, const std::vector<product::GuideStep>& steps,
                                       const product::Schedule* times) {
  std::vector<std::string> out;
  std::size_t i = 1;
  while (i < steps.size()) {
    const std::size_t lines = out.size();
    const auto& prev = steps[i - 1].step;
    const auto& cur = steps[i].step;
    const std::uint32_t k = cur.arm;
    const auto& arm = s.arms()[k].name;
    const auto &was = prev.arms[k], &now = cur.arms[k];
    std::size_t j = i;
    if (was.action == now.action && (now.action == Action::Move || now.action == Action::Hold)) {
      std::vector<std::string> via;
      while (j + 1 < steps.size() && steps[j + 1].step.arm == k && steps[j + 1].step.arms[k].action == now.action &&
             steps[j + 1].step.arms[k].ee != steps[j].step.arms[k].ee) {
        via.push_back(node_name(s, steps[j].step.arms[k].ee));
        ++j;
      }
      const auto& last = steps[j].step.arms[k];
      std::string line = now.action == Action::Move
                             ? fmt::format("{}: move to {}", arm, node_name(s, last.ee))
                             : fmt::format("{}: carry {} to {}", arm, s.objects()[*last.holding].name, node_name(s, last.ee));
      if (!via.empty()) {
        line += " (via";
        for (const auto& v : via) line += " " + v;
        line += ")";
      }
      out.push_back(line);
    } else if (now.action == Action::Hold && was.action == Action::Grasp) {
      out.push_back(fmt::format("{}: grasp {} at {}", arm, s.objects()[*now.holding].name, node_name(s, now.ee)));
    } else if (now.action == Action::Move && was.action == Action::Place) {
      out.push_back(fmt::format("{}: place {} at {}", arm, s.objects()[*was.holding].name, node_name(s, now.ee)));
    } else if (now.action == Action::Hold && was.action == Action::Move) {
      std::string giver = "?";
      for (std::size_t t = 0; t < cur.arms.size(); ++t)
        if (prev.arms[t].holding == now.holding && t != k) giver = s.arms()[t].name;
      out.push_back(fmt::format("{}: hand {} to {} at {}", giver, s.objects()[*now.holding].name, arm, node_name(s, now.ee)));
    }
    if (times && out.size() > lines && j < times->start.size()) {
      const double a = times->start[i], b = times->end[j];
      out.back() = (b > a ? fmt::format("[{}-{}] ", a, b) : fmt::format("[{}] ", a)) + out.back();
    }
    if (steps[j].dfa_state != steps[i - 1].dfa_state && !out.empty())
      out.back() += fmt::format("   [task state {} -> {}]", steps[i - 1].dfa_state, steps[j].dfa_state);
    i = j + 1;
  }
  return out;
}
}  // namespace

std::vector<std::string> readable_guide(const scene::Scenario& s, const std::vector<product::GuideStep>& steps,
                                        const product::Schedule* times) {
  if (!steps.empty() && !steps[0].step.arms.empty()) return readable_arms(s, steps, times);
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
  out.arm = step.arm;
  for (const auto& a : step.arms)
    out.arms.push_back({a.action, r.node_of[a.ee],
                        a.holding ? std::optional<std::uint32_t>(r.object_of[*a.holding]) : std::nullopt});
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
  auto reduced_object = [&](std::uint32_t o) -> std::optional<std::uint32_t> {
    const auto it = std::find(r.object_of.begin(), r.object_of.end(), o);
    if (it == r.object_of.end()) return std::nullopt;   // a left-out object
    return static_cast<std::uint32_t>(it - r.object_of.begin());
  };
  if (step.holding) {
    out.holding = reduced_object(*step.holding);
    if (!out.holding) return std::nullopt;
  }
  out.arm = step.arm;
  for (const auto& a : step.arms) {
    abstraction::ArmStep m{a.action, a.ee < r.reduced_node_.size() ? r.reduced_node(a.ee) : kNone, std::nullopt};
    if (m.ee == kNone) return std::nullopt;
    if (a.holding) {
      m.holding = reduced_object(*a.holding);
      if (!m.holding) return std::nullopt;
    }
    out.arms.push_back(m);
  }
  return out;
}

}  // namespace ltlmp::planner
