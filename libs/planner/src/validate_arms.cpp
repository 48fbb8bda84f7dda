// Validation of multi-arm steps (docs/validate.md, "Several arms"): each
// step's arms against the scenario's (names, reach), the objects against
// what the arms hold, the initial node, and every edge — one arm's step by
// the six rules of thesis Fig. 4.2 on that arm's end effector (the others
// standing still), or a handoff — written from docs/abstractions.md, with
// the multi-arm abstraction's successor function as a second opinion.
#include <algorithm>
#include <cmath>
#include <fmt/core.h>

#include <ltlmp/abstraction/multi_arm.hpp>

#include "validate_rules.hpp"

namespace ltlmp::planner::rules {
namespace {

// One step of several arms: each arm's part as a one-arm Node (its action,
// end effector and held object; pos: every object, kHeld for held ones)
// and which arm holds each object.
struct ArmNode {
  bool ok = false;
  std::uint32_t arm = 0;               // the acting arm
  std::vector<Node> arms;
  std::vector<std::uint32_t> holder;   // by object: arm index or kNoArm
};
constexpr std::uint32_t kNoArm = 0xffffffffu;

ArmNode decode_arms(Ctx& c, std::size_t i, const PlanStep& st) {
  const scene::Scenario& s = c.s;
  ArmNode n;
  bool ok = true;
  if (st.arms.size() != s.num_arms()) {
    c.step(i, fmt::format("{} arms listed; the scenario has {}", st.arms.size(), s.num_arms()));
    return n;
  }
  auto known = std::find_if(s.arms().begin(), s.arms().end(), [&](const scene::Arm& a) { return a.name == st.arm; });
  if (known == s.arms().end()) {
    std::string names;
    for (const auto& a : s.arms()) names += (names.empty() ? "" : ", ") + a.name;
    c.step(i, fmt::format("arm '{}' is not one of the scenario's ({})", st.arm, names));
    ok = false;
  } else {
    n.arm = static_cast<std::uint32_t>(known - s.arms().begin());
  }
  n.holder.assign(s.num_objects(), kNoArm);
  for (std::size_t k = 0; k < st.arms.size(); ++k) {
    const PlanArm& a = st.arms[k];
    const scene::Arm& arm = s.arms()[k];
    if (a.name != arm.name) {
      c.step(i, fmt::format("arms[{}] is '{}'; the scenario's arm {} is '{}' (arms in the scenario's order)", k, a.name,
                            k, arm.name));
      ok = false;
    }
    // The arm's part, decoded as a one-arm step with the step's objects.
    PlanStep one{a.action, a.ee, a.holding, st.objects, st.dfa_state, "", {}};
    const std::size_t before = c.r.problems.size();
    Node m = decode(c, i, one);
    // decode() checks the gripper against `holding` for one arm: objects
    // held by the other arms are reported here instead.
    c.r.problems.erase(std::remove_if(c.r.problems.begin() + static_cast<std::ptrdiff_t>(before), c.r.problems.end(),
                                      [](const Problem& p) {
                                        return p.message.find("in the gripper but holding is") != std::string::npos;
                                      }),
                       c.r.problems.end());
    for (std::size_t p = before; p < c.r.problems.size(); ++p) c.r.problems[p].message = a.name + ": " + c.r.problems[p].message;
    if (c.r.problems.size() > before) ok = false;
    if (auto e = s.node_index(a.ee); e && !arm.reach[*e]) {
      c.step(i, fmt::format("{} at {}, which the arm does not reach (robot.arms[{}].reach)", a.name, a.ee, k));
      ok = false;
    }
    if (m.holding) {
      if (n.holder[*m.holding] != kNoArm) {
        c.step(i, fmt::format("{} and {} both hold {}", s.arms()[n.holder[*m.holding]].name, a.name, c.obj(*m.holding)));
        ok = false;
      } else {
        n.holder[*m.holding] = static_cast<std::uint32_t>(k);
      }
    }
    n.arms.push_back(std::move(m));
  }
  // Objects in "gripper" are exactly those some arm holds; the acting arm's
  // part is the step's action/ee/holding.
  // Only when every part decoded: an object missing from `objects` has no
  // position to name (fuzzing finding 11: naming it read past the nodes).
  if (ok && !n.arms.empty() && n.arms[0].pos.size() == s.num_objects())
    for (std::uint32_t o = 0; o < s.num_objects(); ++o) {
      const bool held = n.arms[0].pos[o] == kHeld;
      if (held && n.holder[o] == kNoArm) {
        c.step(i, fmt::format("objects puts {} in a gripper but no arm holds it", c.obj(o)));
        ok = false;
      } else if (!held && n.holder[o] != kNoArm) {
        c.step(i, fmt::format("{} holds {} but objects puts it at {}", s.arms()[n.holder[o]].name, c.obj(o),
                              c.where(n.arms[0].pos[o])));
        ok = false;
      }
    }
  if (ok) {
    const PlanArm& a = st.arms[n.arm];
    if (st.action != a.action || st.ee != a.ee || st.holding != a.holding) {
      c.step(i, fmt::format("action/ee/holding ({} at {}) are not those of arm {} ({} at {})", st.action, st.ee, st.arm,
                            a.action, a.ee));
      ok = false;
    }
  }
  n.ok = ok;
  return n;
}

bool same_arm(const Node& a, const Node& b) { return a.action == b.action && a.ee == b.ee && a.holding == b.holding; }

// Edge a (step i-1) -> b (step i).
void check_arm_edge(Ctx& c, std::size_t i, const ArmNode& a, const ArmNode& b) {
  const scene::Scenario& s = c.s;
  std::vector<std::uint32_t> changed;
  for (std::uint32_t k = 0; k < a.arms.size(); ++k)
    if (!same_arm(a.arms[k], b.arms[k])) changed.push_back(k);
  if (changed.empty()) {
    c.step(i, "no arm acts (every arm's action, end effector and held object are as in the step before)");
    return;
  }
  if (changed.size() == 1) {
    const std::uint32_t k = changed[0];
    if (b.arm != k)
      c.step(i, fmt::format("arm is '{}' but '{}' is the one that acts", s.arms()[b.arm].name, s.arms()[k].name));
    const Node &x = a.arms[k], &y = b.arms[k];
    if (x.action == Act::Grasp && y.action == Act::Hold && !object_at(x, x.ee)) {
      c.step(i, fmt::format("{}: GRASP -> HOLD at {}: grasping nothing (no object is there)", s.arms()[k].name,
                            s.node_name(x.ee)));
      return;
    }
    if (x.action == Act::Place && y.action == Act::Move)
      if (auto o = object_at(x, x.ee)) {
        c.step(i, fmt::format("{}: PLACE -> MOVE at {} onto an occupied location ({} is there)", s.arms()[k].name,
                              s.node_name(x.ee), c.obj(*o)));
        return;
      }
    const std::size_t before = c.r.problems.size();
    check_edge(c, i, a.arms[k], b.arms[k]);
    for (std::size_t p = before; p < c.r.problems.size(); ++p)
      c.r.problems[p].message = s.arms()[k].name + ": " + c.r.problems[p].message;
    return;
  }
  // A handoff: the giver HOLD -> MOVE, the receiver MOVE -> HOLD with its
  // object, both at one handoff node, nothing else changing.
  const auto giver = std::find_if(changed.begin(), changed.end(), [&](std::uint32_t k) {
    return a.arms[k].action == Act::Hold && b.arms[k].action == Act::Move;
  });
  const auto taker = std::find_if(changed.begin(), changed.end(), [&](std::uint32_t k) {
    return a.arms[k].action == Act::Move && b.arms[k].action == Act::Hold;
  });
  if (changed.size() != 2 || giver == changed.end() || taker == changed.end()) {
    std::string names;
    for (auto k : changed) names += (names.empty() ? "" : ", ") + s.arms()[k].name;
    c.step(i, fmt::format("{} arms act at once ({}) and it is no handoff (one arm HOLD -> MOVE, another MOVE -> HOLD)",
                          changed.size(), names));
    return;
  }
  const Node &g0 = a.arms[*giver], &g1 = b.arms[*giver], &t0 = a.arms[*taker], &t1 = b.arms[*taker];
  const std::string& gn = s.arms()[*giver].name;
  const std::string& tn = s.arms()[*taker].name;
  if (b.arm != *taker) c.step(i, fmt::format("arm is '{}' but a handoff is the receiver's ('{}')", s.arms()[b.arm].name, tn));
  if (g0.ee != g1.ee || t0.ee != t1.ee)
    c.step(i, fmt::format("handoff from {} to {}: the end effectors stay where they are", gn, tn));
  else if (g0.ee != t0.ee)
    c.step(i, fmt::format("handoff from {} at {} to {} at {}: both must be at one node", gn, s.node_name(g0.ee), tn,
                          s.node_name(t0.ee)));
  else if (!s.is_handoff(g0.ee))
    c.step(i, fmt::format("handoff at {}, which is not a handoff node (robot.handoff)", s.node_name(g0.ee)));
  if (t1.holding != g0.holding)
    c.step(i, fmt::format("{} receives {} but {} held {}", tn, t1.holding ? c.obj(*t1.holding) : "nothing", gn,
                          g0.holding ? c.obj(*g0.holding) : "nothing"));
  for (std::uint32_t o = 0; o < a.arms[0].pos.size(); ++o)
    if (a.arms[0].pos[o] != b.arms[0].pos[o])
      c.step(i, fmt::format("{} moved from {} to {} during a handoff", c.obj(o), c.where(a.arms[0].pos[o]),
                            c.where(b.arms[0].pos[o])));
}

}  // namespace

ArmSteps check_arm_steps(Ctx& c, const PlanFile& plan) {
  const scene::Scenario& s = c.s;
  ArmSteps out;
  std::vector<ArmNode> nodes;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    if (plan.steps[i].arms.empty()) {
      c.step(i, "no arms listed (a multi-arm step lists every arm: docs/plan-format.md)");
      nodes.emplace_back();
      continue;
    }
    nodes.push_back(decode_arms(c, i, plan.steps[i]));
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    out.ok = out.ok && nodes[i].ok;
    out.pos.push_back(nodes[i].ok ? nodes[i].arms[0].pos : std::vector<std::uint32_t>{});
  }
  // No node-level dead ends here: with several arms an arm may enter GRASP
  // where another arm will put an object down, or PLACE where another will
  // take one away; the edge out of it is what must find the object, or the
  // spot free (check_arm_edge).
  // The initial node: every arm in MOVE at its start, empty; initial placements.
  if (!nodes.empty() && nodes[0].ok) {
    std::vector<std::string> diff;
    for (std::size_t k = 0; k < s.num_arms(); ++k) {
      const Node& n = nodes[0].arms[k];
      if (n.action != Act::Move) diff.push_back(fmt::format("{} in {}", s.arms()[k].name, name(n.action)));
      if (n.ee != s.arms()[k].start) diff.push_back(fmt::format("{} at {} (starts at {})", s.arms()[k].name,
                                                                s.node_name(n.ee), s.node_name(s.arms()[k].start)));
      if (n.holding) diff.push_back(fmt::format("{} holding {}", s.arms()[k].name, c.obj(*n.holding)));
    }
    for (std::uint32_t o = 0; o < s.num_objects(); ++o)
      if (out.pos[0][o] != s.objects()[o].at)
        diff.push_back(fmt::format("{} at {} (starts at {})", c.obj(o), c.where(out.pos[0][o]), s.node_name(s.objects()[o].at)));
    if (!diff.empty()) {
      std::string d;
      for (const auto& x : diff) d += (d.empty() ? "" : ", ") + x;
      c.step(0, fmt::format("not the initial node (every arm in MOVE at its start, empty, initial placements): {}", d));
    }
  }
  // Edges, with the abstraction's successor function as a second opinion.
  using Wide = abstraction::BasicMultiArm<abstraction::NodeWords<abstraction::kMaxWords>>;
  std::optional<Wide> abs;
  try {
    abs.emplace(s);
  } catch (const std::length_error&) {
    // too large to pack: the rule check stands alone
  }
  auto to_step = [&](const ArmNode& n) {
    abstraction::Step st;
    st.objects = n.arms[0].pos;
    for (auto& p : st.objects)
      if (p == kHeld) p = abstraction::kGripper;
    for (const Node& a : n.arms)
      st.arms.push_back({static_cast<abstraction::Action>(static_cast<int>(a.action)), a.ee, a.holding});
    return st;
  };
  double cost = 0;
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    const ArmNode &a = nodes[i - 1], &b = nodes[i];
    if (!a.ok || !b.ok) continue;
    const std::size_t before = c.r.problems.size();
    check_arm_edge(c, i, a, b);
    bool rules_ok = c.r.problems.size() == before;
    // Cost: a move or carry of the acting arm, or a handoff.
    std::uint32_t changed = 0;
    for (std::size_t k = 0; k < a.arms.size(); ++k) changed += same_arm(a.arms[k], b.arms[k]) ? 0 : 1;
    const Node &x = a.arms[b.arm], &y = b.arms[b.arm];
    if (changed == 2 || (changed == 1 && x.action == y.action && (x.action == Act::Move || x.action == Act::Hold))) cost += 1;
    if (abs) cross_check_edge(c, i, *abs, to_step(a), to_step(b), rules_ok, "multi-arm");
  }
  if (!plan.cost) c.plan(fmt::format("cost is null; the steps cost {} under the initial weights", cost));
  else if (std::abs(*plan.cost - cost) > 1e-9)
    c.plan(fmt::format("cost {} but the steps cost {} under the initial weights (1 per MOVE -> MOVE and HOLD -> HOLD "
                       "of the arm that acts, 1 per handoff)",
                       *plan.cost, cost));
  if (out.ok)
    for (const ArmNode& n : nodes) out.steps.push_back(to_step(n));
  return out;
}

}  // namespace ltlmp::planner::rules
