// HOA v1 automata (docs/automata.md, "HOA import"): what a user hands over
// from Spot's `ltl2tgba -D`. Oracle: a DFA read in, written out as HOA and
// read again has the same states, accepting states and language (it is
// minimal, so a walk of a few words from the input's bytes must agree).
#include <ltlmp/automaton/io.hpp>

#include "common.hpp"

using namespace ltlmp;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto in = automaton::from_hoa(fuzz::text(data, size));
  if (!in) return 0;
  const automaton::Dfa& a = *in.dfa;
  const auto back = automaton::from_hoa(automaton::to_hoa(a, "fuzz"));
  if (!back) fuzz::wrong("a read automaton written as HOA does not read back: " + back.error);
  const automaton::Dfa& b = *back.dfa;
  if (a.num_states() != b.num_states() || a.num_accepting() != b.num_accepting() || a.aps() != b.aps())
    fuzz::wrong("HOA round trip changes the automaton");
  std::uint64_t x = 0x243f6a8885a308d3ULL ^ size;
  for (std::size_t i = 0; i < size; ++i) x = (x ^ data[i]) * 0x100000001b3ULL;
  const std::size_t n = a.aps().size();
  const automaton::Letter mask = n >= 64 ? ~automaton::Letter{0} : (automaton::Letter{1} << n) - 1;
  for (int word = 0; word < 8; ++word) {
    automaton::State s = a.initial(), t = b.initial();
    for (int k = 0; k < 12; ++k) {
      x ^= x << 13, x ^= x >> 7, x ^= x << 17;
      s = a.step(s, x & mask);
      t = b.step(t, x & mask);
      if (a.accepting(s) != b.accepting(t)) fuzz::wrong("HOA round trip changes the language");
    }
  }
  return 0;
}
