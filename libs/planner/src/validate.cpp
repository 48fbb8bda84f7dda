// Task-level plan validation (docs/validate.md): steps, abstraction edges,
// cost, the word and the formula. Written from contracts §2 and §5 and thesis
// Sec. 4.1 directly, without the abstraction's successor function or the
// product, so that it can catch their mistakes.
#include <ltlmp/planner/validate.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fmt/core.h>
#include <map>
#include <set>
#include <stdexcept>
#include <unordered_map>

#include <ltlmp/abstraction/manipulation.hpp>
#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/ltl/parse.hpp>
#include <ltlmp/product/schedule.hpp>

#include "validate_rules.hpp"

namespace ltlmp::planner::rules {

Node decode(Ctx& c, std::size_t i, const PlanStep& st) {
  Node n;
  bool ok = true;
  if (st.action == "MOVE") n.action = Act::Move;
  else if (st.action == "GRASP") n.action = Act::Grasp;
  else if (st.action == "HOLD") n.action = Act::Hold;
  else if (st.action == "PLACE") n.action = Act::Place;
  else {
    c.step(i, fmt::format("unknown action '{}' (MOVE, GRASP, HOLD or PLACE)", st.action));
    ok = false;
  }
  if (auto e = c.s.node_index(st.ee)) {
    n.ee = *e;
    if (ok && (n.action == Act::Grasp || n.action == Act::Place) && !c.s.is_location(n.ee)) {
      c.step(i, fmt::format("{} at {}, which is not a location of interest", name(n.action), st.ee));
      ok = false;
    }
  } else {
    c.step(i, fmt::format("unknown end-effector node '{}' (nodes: {})", st.ee, c.list_nodes()));
    ok = false;
  }
  if (st.holding) {
    if (auto o = c.s.object_index(*st.holding)) n.holding = *o;
    else {
      c.step(i, fmt::format("holding unknown object '{}' (objects: {})", *st.holding, c.list_objects()));
      ok = false;
    }
  }
  if (ok && (n.action == Act::Move || n.action == Act::Grasp) && st.holding) {
    c.step(i, fmt::format("{} holding {}: the gripper is empty in MOVE and GRASP nodes", name(n.action), *st.holding));
    ok = false;
  }
  if (ok && (n.action == Act::Hold || n.action == Act::Place) && !st.holding) {
    c.step(i, fmt::format("{} with an empty gripper (holding is null)", name(n.action)));
    ok = false;
  }
  // objects: every scenario object exactly once, at a location of interest or "gripper".
  n.pos.assign(c.s.num_objects(), kBad);
  for (const auto& [oname, loc] : st.objects) {
    auto o = c.s.object_index(oname);
    if (!o) {
      c.step(i, fmt::format("unknown object '{}' (objects: {})", oname, c.list_objects()));
      ok = false;
      continue;
    }
    if (n.pos[*o] != kBad) {
      c.step(i, fmt::format("object {} listed twice", oname));
      ok = false;
      continue;
    }
    if (loc == "gripper") {
      n.pos[*o] = kHeld;
    } else if (auto l = c.s.node_index(loc)) {
      if (!c.s.is_location(*l)) {
        c.step(i, fmt::format("object {} at {}, which is not a location of interest", oname, loc));
        ok = false;
      }
      n.pos[*o] = *l;
    } else {
      c.step(i, fmt::format("object {} at unknown location '{}' (nodes: {})", oname, loc, c.list_nodes()));
      ok = false;
      n.pos[*o] = kHeld;   // known to be bad; keeps the "listed twice" check meaningful
    }
  }
  for (std::uint32_t o = 0; o < c.s.num_objects(); ++o)
    if (n.pos[o] == kBad) {
      c.step(i, fmt::format("object {} missing from objects", c.obj(o)));
      ok = false;
    }
  if (!ok) return n;
  // Holding consistent with "gripper", one object per location.
  for (std::uint32_t o = 0; o < c.s.num_objects(); ++o) {
    const bool held = n.pos[o] == kHeld;
    if (held && n.holding != o) {
      c.step(i, n.holding ? fmt::format("objects puts {} in the gripper but holding is {}", c.obj(o), c.obj(*n.holding))
                          : fmt::format("objects puts {} in the gripper but holding is null", c.obj(o)));
      ok = false;
    } else if (!held && n.holding == o) {
      c.step(i, fmt::format("holding {} but objects puts it at {}", c.obj(o), c.where(n.pos[o])));
      ok = false;
    }
  }
  for (std::uint32_t a = 0; a < c.s.num_objects(); ++a)
    for (std::uint32_t b = a + 1; b < c.s.num_objects(); ++b)
      if (n.pos[a] != kHeld && n.pos[a] == n.pos[b]) {
        c.step(i, fmt::format("{} and {} are both at {}", c.obj(a), c.obj(b), c.where(n.pos[a])));
        ok = false;
      }
  n.ok = ok;
  return n;
}

std::optional<std::uint32_t> object_at(const Node& n, std::uint32_t loc) {
  for (std::uint32_t o = 0; o < n.pos.size(); ++o)
    if (n.pos[o] == loc) return o;
  return std::nullopt;
}

bool adjacent(const scene::Scenario& s, std::uint32_t a, std::uint32_t b) {
  const auto& adj = s.adjacency()[a];
  return std::binary_search(adj.begin(), adj.end(), b);
}

namespace {
// Objects other than `except` must not move; reports the first that does.
bool same_objects(Ctx& c, std::size_t i, const Node& a, const Node& b, const char* rule,
                  std::optional<std::uint32_t> except = std::nullopt) {
  for (std::uint32_t o = 0; o < a.pos.size(); ++o)
    if (o != except && a.pos[o] != b.pos[o]) {
      c.step(i, fmt::format("{} moved from {} to {} without being carried ({} leaves it in place)", c.obj(o),
                            c.where(a.pos[o]), c.where(b.pos[o]), rule));
      return false;
    }
  return true;
}

}  // namespace

// The edge a (step i-1) -> b (step i), by the six rules of thesis Fig. 4.2.
void check_edge(Ctx& c, std::size_t i, const Node& a, const Node& b) {
  const auto& s = c.s;
  const std::string from = s.node_name(a.ee), to = s.node_name(b.ee);
  auto travel = [&](const char* rule) {
    if (a.ee == b.ee)
      c.step(i, fmt::format("{} stays at {} ({}: the end effector moves to an adjacent node)", name(b.action), to, rule));
    else if (!adjacent(s, a.ee, b.ee))
      c.step(i, fmt::format("{} from {} to {}: not adjacent in the location graph ({})", name(b.action), from, to, rule));
  };
  auto in_place = [&](const char* rule) {
    if (a.ee != b.ee)
      c.step(i, fmt::format("{} -> {} moves the end effector from {} to {} ({}: it stays)", name(a.action),
                            name(b.action), from, to, rule));
  };
  switch (a.action) {
    case Act::Move:
      if (b.action == Act::Move) {   // rule 5
        travel("rule 5, MOVE -> MOVE");
        same_objects(c, i, a, b, "rule 5, MOVE -> MOVE");
        return;
      }
      if (b.action == Act::Grasp) {   // rule 6
        in_place("rule 6, MOVE -> GRASP");
        same_objects(c, i, a, b, "rule 6, MOVE -> GRASP");
        return;
      }
      break;
    case Act::Grasp:
      if (b.action == Act::Hold) {   // rule 1
        in_place("rule 1, GRASP -> HOLD");
        const auto o = object_at(a, a.ee);
        if (!o) return;   // reported at the GRASP step (grasping nothing)
        if (b.holding != o) {
          c.step(i, fmt::format("HOLD holding {} after grasping at {}, where {} is (rule 1, GRASP -> HOLD)",
                                c.obj(*b.holding), from, c.obj(*o)));
          return;
        }
        same_objects(c, i, a, b, "rule 1, GRASP -> HOLD", o);
        return;
      }
      break;
    case Act::Hold:
      if (b.action == Act::Hold) {   // rule 2
        travel("rule 2, HOLD -> HOLD");
        if (a.holding != b.holding)
          c.step(i, fmt::format("holding changes from {} to {} while carrying (rule 2, HOLD -> HOLD)", c.obj(*a.holding),
                                c.obj(*b.holding)));
        else
          same_objects(c, i, a, b, "rule 2, HOLD -> HOLD", a.holding);
        return;
      }
      if (b.action == Act::Place) {   // rule 3
        in_place("rule 3, HOLD -> PLACE");
        if (a.holding != b.holding)
          c.step(i, fmt::format("holding changes from {} to {} (rule 3, HOLD -> PLACE)", c.obj(*a.holding),
                                c.obj(*b.holding)));
        else
          same_objects(c, i, a, b, "rule 3, HOLD -> PLACE");
        return;
      }
      break;
    case Act::Place:
      if (b.action == Act::Move) {   // rule 4
        in_place("rule 4, PLACE -> MOVE");
        if (object_at(a, a.ee)) return;   // reported at the PLACE step (occupied)
        const std::uint32_t o = *a.holding;
        if (b.pos[o] != a.ee) {
          c.step(i, fmt::format("{} placed at {} but objects puts it at {} (rule 4, PLACE -> MOVE)", c.obj(o), from,
                                c.where(b.pos[o])));
          return;
        }
        same_objects(c, i, a, b, "rule 4, PLACE -> MOVE", o);
        return;
      }
      break;
  }
  static const char* next[] = {"MOVE or GRASP", "HOLD", "HOLD or PLACE", "MOVE"};
  c.step(i, fmt::format("no rule leads from {} to {} (a {} node is followed by {}; a step may be missing)",
                        name(a.action), name(b.action), name(a.action), next[static_cast<int>(a.action)]));
}

}  // namespace ltlmp::planner::rules

namespace ltlmp::planner {
namespace {

using namespace rules;

// --- the formula on a finite word -------------------------------------------
// Direct recursive evaluation on the NNF, memoised per (sub-formula, position).
// Co-safe: the strong finite-trace reading, in which every obligation must be
// fulfilled inside the word (X needs a next letter, F/U/M a witness, G/R/W
// never hold): a word satisfying it is an informative good prefix, so every
// continuation satisfies the formula. LTLf: the finite-trace semantics
// (X[!] strong, X weak, G/R/W up to the end of the word).
class Evaluator {
 public:
  Evaluator(std::vector<std::set<std::string>> word, bool ltlf) : w_(std::move(word)), ltlf_(ltlf) {}
  bool holds(ltl::Formula f) { return sat(ltl::nnf(f), 0); }

 private:
  bool sat(ltl::Formula f, std::size_t i) {
    const std::size_t n = w_.size();
    if (i >= n) return false;
    const std::uint64_t key = (static_cast<std::uint64_t>(f.id()) << 20) | i;
    if (auto it = memo_.find(key); it != memo_.end()) return it->second;
    bool v = false;
    using ltl::Op;
    switch (f.op()) {
      case Op::True: v = true; break;
      case Op::False: v = false; break;
      case Op::Ap: v = w_[i].count(f.ap_name()) != 0; break;
      case Op::Not: v = w_[i].count(f[0].ap_name()) == 0; break;   // NNF: only above atoms
      case Op::And: v = std::all_of(f.operands().begin(), f.operands().end(), [&](auto g) { return sat(g, i); }); break;
      case Op::Or: v = std::any_of(f.operands().begin(), f.operands().end(), [&](auto g) { return sat(g, i); }); break;
      case Op::StrongX: v = i + 1 < n && sat(f[0], i + 1); break;
      case Op::X: v = ltlf_ ? (i + 1 >= n || sat(f[0], i + 1)) : (i + 1 < n && sat(f[0], i + 1)); break;
      case Op::F:
        for (std::size_t j = i; j < n && !v; ++j) v = sat(f[0], j);
        break;
      case Op::G:
        v = ltlf_;
        for (std::size_t j = i; j < n && v; ++j) v = sat(f[0], j);
        break;
      case Op::U:   // a U b
        for (std::size_t j = i; j < n; ++j) {
          if (sat(f[1], j)) { v = true; break; }
          if (!sat(f[0], j)) break;
        }
        break;
      case Op::M:   // a M b = b U (a & b)
        for (std::size_t j = i; j < n; ++j) {
          if (!sat(f[1], j)) break;
          if (sat(f[0], j)) { v = true; break; }
        }
        break;
      case Op::R:   // a R b = b W (a & b)
      case Op::W: { // a W b = a U b | G a
        if (!ltlf_) break;
        const bool release = f.op() == Op::R;
        const ltl::Formula keep = release ? f[1] : f[0];
        v = true;
        for (std::size_t j = i; j < n; ++j) {
          if (release ? (sat(f[0], j) && sat(f[1], j)) : sat(f[1], j)) break;
          if (!sat(keep, j)) { v = false; break; }
        }
        break;
      }
      case Op::Implies: case Op::Equiv: break;   // not in NNF
    }
    memo_.emplace(key, v);
    return v;
  }

  std::vector<std::set<std::string>> w_;
  bool ltlf_;
  std::unordered_map<std::uint64_t, bool> memo_;
};

std::string letter_text(const std::set<std::string>& l) {
  std::string out = "{";
  for (const auto& a : l) out += (out.size() > 1 ? ", " : "") + a;
  return out + "}";
}

// One arm: each step decoded, dead ends, the initial node, every edge by the
// rules (with the manipulation abstraction as a second opinion), the cost.
void check_one_arm_steps(Ctx& c, const PlanFile& plan, std::vector<Node>& nodes) {
  const scene::Scenario& s = c.s;
  ValidationReport& r = c.r;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) nodes.push_back(decode(c, i, plan.steps[i]));

  // Node-level dead ends: grasping nothing, placing onto an occupied location.
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Node& n = nodes[i];
    if (!n.ok) continue;
    if (n.action == Act::Grasp && !object_at(n, n.ee))
      c.step(i, fmt::format("GRASP at {}: grasping nothing (no object is there)", s.node_name(n.ee)));
    if (n.action == Act::Place)
      if (auto o = object_at(n, n.ee))
        c.step(i, fmt::format("PLACE at {} onto an occupied location ({} is there)", s.node_name(n.ee), c.obj(*o)));
  }

  // The initial node: MOVE at the robot's start, empty gripper, initial placements.
  if (const Node& n0 = nodes[0]; n0.ok) {
    std::vector<std::string> diff;
    if (n0.action != Act::Move) diff.push_back(fmt::format("action {}", name(n0.action)));
    if (n0.ee != s.robot_start()) diff.push_back(fmt::format("end effector at {}", s.node_name(n0.ee)));
    if (n0.holding) diff.push_back(fmt::format("holding {}", c.obj(*n0.holding)));
    for (std::uint32_t o = 0; o < s.num_objects(); ++o)
      if (n0.pos[o] != s.objects()[o].at)
        diff.push_back(fmt::format("{} at {} (starts at {})", c.obj(o), c.where(n0.pos[o]), s.node_name(s.objects()[o].at)));
    if (!diff.empty()) {
      std::string d;
      for (const auto& x : diff) d += (d.empty() ? "" : ", ") + x;
      c.step(0, fmt::format("not the initial node (MOVE at {}, empty gripper, initial placements): {}",
                            s.node_name(s.robot_start()), d));
    }
  }

  // Edges, and the manipulation abstraction's successor function as a second
  // opinion: a disagreement with the rule check is an internal error.
  using Wide = abstraction::BasicManipulation<abstraction::NodeWords<abstraction::kMaxWords>>;
  std::optional<Wide> abs;
  try {
    abs.emplace(s);
  } catch (const std::length_error&) {
    // too large to pack: the rule check stands alone
  }
  auto to_step = [](const Node& n) {
    abstraction::Step st;
    st.action = static_cast<abstraction::Action>(static_cast<int>(n.action));
    st.ee = n.ee;
    st.holding = n.holding;
    st.objects = n.pos;
    return st;
  };
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    const Node &a = nodes[i - 1], &b = nodes[i];
    if (!a.ok || !b.ok) continue;
    const std::size_t before = r.problems.size();
    check_edge(c, i, a, b);
    bool rules_ok = r.problems.size() == before;
    if ((a.action == Act::Grasp && !object_at(a, a.ee)) || (a.action == Act::Place && object_at(a, a.ee)))
      rules_ok = false;   // a dead end, reported at step i - 1
    if (abs) cross_check_edge(c, i, *abs, to_step(a), to_step(b), rules_ok, "manipulation");
  }

  // Cost under the initial weights.
  double cost = 0;
  for (std::size_t i = 1; i < plan.steps.size(); ++i) {
    const auto& a = plan.steps[i - 1].action;
    if (a == plan.steps[i].action && (a == "MOVE" || a == "HOLD")) cost += 1;
  }
  if (!plan.cost) c.plan(fmt::format("cost is null; the steps cost {} under the initial weights", cost));
  else if (std::abs(*plan.cost - cost) > 1e-9)
    c.plan(fmt::format("cost {} but the steps cost {} under the initial weights (1 per MOVE -> MOVE and HOLD -> HOLD)",
                       *plan.cost, cost));

}

}  // namespace

std::string Problem::text() const {
  switch (kind) {
    case Kind::Step: return fmt::format("step {}: {}", index.value_or(0), message);
    case Kind::Motion: return fmt::format("motion {}: {}", index.value_or(0), message);
    case Kind::Internal: return "internal error: " + message;
    case Kind::Plan: break;
  }
  return "plan: " + message;
}

std::vector<std::string> ValidationReport::lines() const {
  std::vector<std::string> out;
  for (const auto& p : problems) out.push_back(p.text());
  return out;
}

// stats.makespan and the steps' start and end, when the plan gives them:
// with several arms the schedule of the steps with the arms at once
// (docs/plan-format.md "Makespan"; the letter over the formula's
// propositions), with one arm the makespan is the cost.
void check_makespan(Ctx& c, const PlanFile& plan, const ArmSteps& arms, const std::vector<scene::Proposition>& props) {
  const bool timed = std::any_of(plan.steps.begin(), plan.steps.end(), [](const PlanStep& st) { return st.start.has_value(); });
  if ((!plan.stats.makespan && !timed) || !plan.cost) return;
  if (plan.abstraction == "multi" && arms.steps.empty()) return;   // the steps did not decode: reported
  std::optional<product::Schedule> sch;
  if (!arms.steps.empty())
    sch = product::schedule(arms.steps, [&](const abstraction::Step& st) {
      std::uint64_t l = 0;
      for (std::size_t i = 0; i < props.size() && i < 64; ++i) {
        const std::uint32_t at = st.objects[props[i].object];
        if (at != abstraction::kGripper && c.s.has_label(at, props[i].label)) l |= std::uint64_t{1} << i;
      }
      return l;
    });
  const double expected = sch ? sch->makespan : *plan.cost;
  if (plan.stats.makespan && std::abs(*plan.stats.makespan - expected) > 1e-9)
    c.plan(fmt::format("stats.makespan {} but the steps take {} {}", *plan.stats.makespan, expected,
                       sch ? "with the arms acting at once (docs/plan-format.md \"Makespan\")"
                           : "(one arm: the makespan is the cost)"));
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const PlanStep& st = plan.steps[i];
    if (!st.start) continue;
    if (!sch) {
      c.step(i, "start and end are for several arms (the schedule with the arms at once)");
      break;
    }
    if (std::abs(*st.start - sch->start[i]) > 1e-9 || std::abs(*st.end - sch->end[i]) > 1e-9)
      c.step(i, fmt::format("start {} and end {}, but with the arms at once it runs from {} to {}", *st.start, *st.end,
                            sch->start[i], sch->end[i]));
  }
}

void validate_task(const scene::Scenario& s, const PlanFile& plan, ValidationReport& r) {
  Ctx c{s, r};
  r.steps = plan.steps.size();
  // A run stopped (an interrupt) after an anytime search found a guide
  // keeps that guide: it is checked as a plan too.
  const bool stopped_with_guide = plan.status == "stopped" && plan.cost && !plan.steps.empty();
  if (plan.status != "solved" && !stopped_with_guide)
    c.plan(fmt::format("status is '{}', not 'solved'", plan.status));
  const bool ltlf = plan.semantics == "ltlf";
  if (!ltlf && plan.semantics != "cosafe") c.plan(fmt::format("unknown semantics '{}' (cosafe or ltlf)", plan.semantics));
  const bool multi = plan.abstraction == "multi";
  if (plan.abstraction != "manipulation" && plan.abstraction != "naive" && !multi)
    c.plan(fmt::format("unknown abstraction '{}' (manipulation, naive or multi)", plan.abstraction));
  else if (!multi && !s.one_arm_error().empty())
    c.plan(fmt::format("a plan of the {} abstraction on this scene: {}", plan.abstraction, s.one_arm_error()));

  // The formula.
  std::optional<ltl::Formula> formula;
  if (auto p = ltl::parse(plan.formula); !p) {
    c.plan(fmt::format("formula {}: {}", ltl::excerpt(plan.formula), p.error_line()));
  } else if (std::string e = s.check_formula(*p.formula); !e.empty()) {
    c.plan(fmt::format("formula '{}': {}", plan.formula, e));
  } else if (auto bad = ltl::non_cosafe_subformula(*p.formula); bad && !ltlf) {
    c.plan(fmt::format("formula '{}' is not co-safe: sub-formula '{}' (use semantics ltlf)", plan.formula,
                       bad->to_string()));
  } else {
    formula = *p.formula;
  }

  // The steps.
  if (plan.steps.empty()) {
    c.plan("no steps (a plan starts with the scenario's initial node)");
    return;
  }
  std::vector<Node> nodes;
  ArmSteps arms;
  if (multi) {
    // Several arms: their own rule check (validate_arms.cpp); the word and
    // the DFA below read only the objects' positions.
    arms = check_arm_steps(c, plan);
    for (auto& pos : arms.pos) {
      Node n;
      n.ok = arms.ok;
      n.pos = std::move(pos);
      nodes.push_back(std::move(n));
    }
  } else {
    check_one_arm_steps(c, plan, nodes);
  }
  const bool all_ok = std::all_of(nodes.begin(), nodes.end(), [](const Node& n) { return n.ok; });
  if (!formula || !all_ok) return;

  // The word over the formula's propositions: the initial letter, then one
  // letter each time the labelling changes.
  std::vector<std::string> aps;
  for (auto a : formula->aps()) aps.push_back(a.ap_name());
  std::vector<scene::Proposition> props;
  for (const auto& a : aps) props.push_back(*s.proposition(a).proposition);
  auto letter_of = [&](const Node& n, const std::vector<std::string>& names) {
    std::set<std::string> l;
    for (const auto& a : names) {
      const auto p = *s.proposition(a).proposition;
      const std::uint32_t at = n.pos[p.object];
      if (at != kHeld && s.has_label(at, p.label)) l.insert(a);
    }
    return l;
  };
  check_makespan(c, plan, arms, props);
  std::vector<std::set<std::string>> word;
  for (const Node& n : nodes) {
    auto l = letter_of(n, aps);
    if (word.empty() || l != word.back()) word.push_back(std::move(l));
  }
  Evaluator eval(word, ltlf);
  const bool holds = eval.holds(*formula);
  if (!holds) {
    std::string w;
    for (const auto& l : word) w += (w.empty() ? "" : " ") + letter_text(l);
    c.plan(fmt::format("the plan's word does not satisfy '{}' ({}): {}", plan.formula,
                       ltlf ? "LTLf, whole word" : "co-safe, strong finite-trace reading", w));
  }

  // Cross-check with the DFA; dfa_state fields are errors when they differ.
  // A plan made on the fly numbers its DFA states in the order its search
  // built them: they are checked against the on-the-fly automaton up to a
  // renaming (one number per state, one state per number).
  // An explicit plan's formula is translated by the auto tier: a formula
  // whose minimal DFA takes too long to build (F(a & X^28 F b): the
  // construction is exponential in the X-depth although the DFA is small;
  // fuzz finding 12) is checked on the fly instead, its numbers up to a
  // renaming as a lazy plan's.
  auto t = automaton::translate(*formula, ltlf ? automaton::Semantics::Ltlf : automaton::Semantics::CoSafe,
                                plan.stats.automaton == "lazy" ? automaton::Tier::Lazy : automaton::Tier::Auto);
  if (!t) {
    c.plan(fmt::format("formula '{}': {}", plan.formula, t.error));
    return;
  }
  const bool lazy = t.dfa->on_the_fly();
  const automaton::Dfa& dfa = *t.dfa;
  automaton::State q = dfa.initial();
  std::optional<automaton::Letter> last;
  bool dfa_reported = false;
  std::map<automaton::State, automaton::State> lazy_of_named, named_of_lazy;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    automaton::Letter l = 0;
    const auto names = letter_of(nodes[i], dfa.aps());
    for (unsigned k = 0; k < dfa.aps().size(); ++k)
      if (names.count(dfa.aps()[k])) l |= automaton::Letter{1} << k;
    if (!last || *last != l) q = dfa.step(q, l);
    last = l;
    if (dfa_reported) continue;   // later states follow from this one; one report is enough
    const automaton::State named = plan.steps[i].dfa_state;
    if (lazy) {
      auto [a, fresh_a] = lazy_of_named.emplace(named, q);
      auto [b, fresh_b] = named_of_lazy.emplace(q, named);
      if (a->second != q || b->second != named) {
        c.step(i, fmt::format("dfa_state {} is not the on-the-fly automaton's state after this step (the plan "
                              "gives one number to two of its states, or two numbers to one)",
                              named));
        dfa_reported = true;
      }
    } else if (named != q) {
      c.step(i, fmt::format("dfa_state {} but the DFA of the formula is in state {} after this step", named, q));
      dfa_reported = true;
    }
  }
  if (dfa.accepting(q) != holds)
    c.internal(fmt::format("the formula evaluator says the word {} '{}' but its DFA {} it", holds ? "satisfies" : "violates",
                           plan.formula, dfa.accepting(q) ? "accepts" : "rejects"));
}

ValidationReport validate(const scene::Scenario& s, const PlanFile& plan, const motion::World* world,
                          const ValidateOptions& options) {
  ValidationReport r;
  validate_task(s, plan, r);
  r.motions = plan.motions.size();
  if (world && (!plan.motions.empty() || !plan.joints.empty())) validate_motions(s, plan, *world, options, r);
  return r;
}

}  // namespace ltlmp::planner
