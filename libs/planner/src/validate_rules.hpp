#pragma once
// The rule check of plan validation (validate.cpp) shared with the check of
// several arms' steps (validate_arms.cpp): steps decoded against the
// scenario, and the six rules of thesis Fig. 4.2 on one end effector.
// Internal to the planner library.
#include <cstdint>
#include <fmt/core.h>
#include <optional>
#include <string>
#include <vector>

#include <ltlmp/abstraction/abstraction.hpp>
#include <ltlmp/planner/plan_file.hpp>
#include <ltlmp/planner/validate.hpp>
#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::planner::rules {

constexpr std::uint32_t kHeld = 0xffffffffu;   // object position: in the gripper
constexpr std::uint32_t kBad = 0xfffffffeu;    // object position: unknown

enum class Act { Move, Grasp, Hold, Place };
inline const char* name(Act a) {
  switch (a) {
    case Act::Move: return "MOVE";
    case Act::Grasp: return "GRASP";
    case Act::Hold: return "HOLD";
    case Act::Place: return "PLACE";
  }
  return "?";
}

// A step decoded against the scenario; ok is false when a field is unknown
// (then edges into and out of it are not checked).
struct Node {
  bool ok = false;
  Act action = Act::Move;
  std::uint32_t ee = 0;
  std::optional<std::uint32_t> holding;
  std::vector<std::uint32_t> pos;   // per scenario object: node index or kHeld
};

struct Ctx {
  const scene::Scenario& s;
  ValidationReport& r;
  void step(std::size_t i, std::string msg) { r.problems.push_back({Problem::Kind::Step, i, std::move(msg)}); }
  void plan(std::string msg) { r.problems.push_back({Problem::Kind::Plan, std::nullopt, std::move(msg)}); }
  void internal(std::string msg) { r.problems.push_back({Problem::Kind::Internal, std::nullopt, std::move(msg)}); }
  std::string where(std::uint32_t p) const { return p == kHeld ? "the gripper" : s.node_name(p); }
  const std::string& obj(std::uint32_t o) const { return s.objects()[o].name; }
  std::string list_nodes() const {
    std::string out;
    for (std::uint32_t n = 0; n < s.num_nodes(); ++n) out += (n ? ", " : "") + s.node_name(n);
    return out;
  }
  std::string list_objects() const {
    std::string out;
    for (std::uint32_t o = 0; o < s.num_objects(); ++o) out += (o ? ", " : "") + obj(o);
    return out;
  }
};

// Decodes step i's action, end effector, holding and objects (one arm).
Node decode(Ctx& c, std::size_t i, const PlanStep& st);
std::optional<std::uint32_t> object_at(const Node& n, std::uint32_t loc);
bool adjacent(const scene::Scenario& s, std::uint32_t a, std::uint32_t b);
// The edge a (step i-1) -> b (step i), by the six rules of thesis Fig. 4.2;
// problems go to c.
void check_edge(Ctx& c, std::size_t i, const Node& a, const Node& b);

// Several arms (validate_arms.cpp): checks the steps of a multi-arm plan —
// each arm's part, the initial node, every edge (one arm's rule, or a
// handoff), the cost — and gives each step's object positions (kHeld when
// held) for the word; `ok` is false where a step could not be decoded.
struct ArmSteps {
  std::vector<std::vector<std::uint32_t>> pos;
  bool ok = true;
  std::vector<abstraction::Step> steps;   // when ok: the steps decoded (for the makespan)
};
ArmSteps check_arm_steps(Ctx& c, const PlanFile& plan);

// The abstraction's own word on the edge from step a to step b (the rule
// check's independent witness): an internal problem when it disagrees with
// `rules_ok`. `which` names the abstraction in the message.
template <class Abs>
void cross_check_edge(Ctx& c, std::size_t i, const Abs& abs, const abstraction::Step& a, const abstraction::Step& b,
                      bool rules_ok, const char* which) {
  const auto from = abs.encode(a), to = abs.encode(b);
  bool edge = false;
  abs.for_each_successor(from, [&](const typename Abs::node_type& n, abstraction::Rule) { edge |= n == to; });
  if (edge != rules_ok)
    c.internal(fmt::format("step {} -> {}: the rule check says {} but the {} abstraction {}", i - 1, i,
                           rules_ok ? "edge" : "no edge", which, edge ? "has the edge" : "has no such edge"));
}

}  // namespace ltlmp::planner::rules
