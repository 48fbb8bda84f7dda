#include <ltlmp/planner/guide_dot.hpp>

#include <fmt/core.h>

namespace ltlmp::planner {
namespace {

// A DOT string literal's body: quotes and backslashes escaped, "\n" kept
// for Graphviz's line breaks (callers write them as "\\n").
std::string dot_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

std::string where(const PlanStep& st, const std::string& object) {
  for (const auto& [o, at] : st.objects)
    if (o == object) return at;
  return "?";
}

// What the transition from `a` to `b` does, in the words of readable_guide.
std::string transition(const PlanStep& a, const PlanStep& b) {
  if (b.action == "GRASP") {
    for (const auto& [o, at] : b.objects)
      if (at == b.ee) return "grasp " + o + " at " + b.ee;
    return "grasp at " + b.ee;
  }
  if (b.action == "PLACE" && a.holding) return "place " + *a.holding + " at " + b.ee;
  if (b.action == "HOLD" && b.holding) return b.ee == a.ee ? "lift " + *b.holding : "carry " + *b.holding + " to " + b.ee;
  if (b.action == "MOVE") return b.ee == a.ee ? "release" : "move to " + b.ee;
  return b.action;
}

}  // namespace

std::string guide_dot(const std::vector<PlanStep>& steps, const std::string& formula, bool solved) {
  std::string out = "digraph guide {\n";
  out += fmt::format("  label=\"{}\";\n  labelloc=t;\n", dot_escape("guide for " + formula));
  out += "  node [shape=box, style=rounded, fontname=\"Helvetica\", fontsize=10];\n";
  out += "  edge [fontname=\"Helvetica\", fontsize=9];\n";
  if (steps.empty()) {
    out += "  none [label=\"no guide\", shape=plaintext];\n}\n";
    return out;
  }
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const PlanStep& st = steps[i];
    std::string objects;
    for (const auto& [o, at] : st.objects) objects += (objects.empty() ? "" : "  ") + o + "@" + at;
    const std::string label = fmt::format("{}  {}\\nee {}, holding {}\\n{}\\nq = {}", i, st.action, dot_escape(st.ee),
                                          dot_escape(st.holding ? *st.holding : "-"), dot_escape(objects), st.dfa_state);
    const bool last = i + 1 == steps.size();
    out += fmt::format("  n{} [label=\"{}\"{}{}];\n", i, label, i == 0 ? ", penwidth=2" : "",
                       last && solved ? ", peripheries=2" : "");
  }
  for (std::size_t i = 1; i < steps.size(); ++i) {
    const PlanStep &a = steps[i - 1], &b = steps[i];
    std::string label = dot_escape(transition(a, b));
    // Objects that changed place without being the held one (cannot happen
    // in a guide; kept visible if a hand-written plan has it).
    for (const auto& [o, at] : b.objects)
      if (where(a, o) != at && at != "gripper" && !(a.holding && *a.holding == o)) label += "\\n" + dot_escape(o) + " moved";
    if (a.dfa_state != b.dfa_state)
      out += fmt::format("  n{} -> n{} [label=\"{}\\nq {} -> {}\", color=red, fontcolor=red, penwidth=2];\n", i - 1, i,
                         label, a.dfa_state, b.dfa_state);
    else
      out += fmt::format("  n{} -> n{} [label=\"{}\"];\n", i - 1, i, label);
  }
  out += "}\n";
  return out;
}

}  // namespace ltlmp::planner
