// Embedding ltlmp::automaton alone: translate a co-safe formula into its
// minimal DFA, step a word through it, ask whether it is accepted.
//
//   automaton_alone                  -> "F(a & F(b)): 3 states; {a} {b} accepted"
#include <cstdio>
#include <ltlmp/automaton/translate.hpp>

int main() {
  using namespace ltlmp::automaton;
  const char* formula = "F(a & F(b))";
  auto t = translate(formula);   // parses, checks co-safety, minimises
  if (!t) {
    std::fprintf(stderr, "%s\n", t.error.c_str());
    return 2;
  }
  const Dfa& dfa = *t.dfa;
  // A letter is a bitset over dfa.aps(): bit i set when aps()[i] holds.
  const auto a = *dfa.ap_index("a"), b = *dfa.ap_index("b");
  const Letter word[] = {Letter{1} << a, Letter{1} << b};
  State q = dfa.initial();
  for (Letter l : word) q = dfa.step(q, l);   // allocation-free
  std::printf("%s: %zu states; {a} {b} %s\n", formula, dfa.num_states(), dfa.accepting(q) ? "accepted" : "rejected");
  return dfa.accepting(q) ? 0 : 1;
}
