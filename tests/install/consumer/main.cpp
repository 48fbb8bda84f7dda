// Embeds one ltlmp module: translate a task and step its DFA.
#include <cstdio>

#include <ltlmp/automaton/translate.hpp>

int main() {
  auto r = ltlmp::automaton::translate("F(snack@cus1) & F(snack@cus2)");
  if (!r) {
    std::fprintf(stderr, "%s\n", r.error.c_str());
    return 1;
  }
  const auto& dfa = *r.dfa;
  auto s = dfa.step(dfa.initial(), 0b11);  // both customers served at once
  std::printf("states %zu accepting-after-both %d\n", dfa.num_states(), dfa.accepting(s) ? 1 : 0);
  return dfa.accepting(s) ? 0 : 1;
}
