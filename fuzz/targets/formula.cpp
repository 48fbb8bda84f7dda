// Formulas and task files (docs/ltl.md, data/tasks/*.ltl): the input is a
// task file's text. What `translate` and `task-plan --formula` do: join the
// lines, parse, translate under both semantics with the automatic tier.
// Oracles, each a wrong answer rather than a refusal:
// - the printed formula parses back to the same (hash-consed) formula;
// - the minimal DFA and the on-the-fly progression (two constructions that
//   share nothing past the parser) agree on every prefix of a few words;
// - a co-safe DFA exported as HOA reads back with as many states.
#include <ltlmp/automaton/io.hpp>
#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/ltl/parse.hpp>
#include <ltlmp/ltl/task_file.hpp>

#include <vector>

#include "common.hpp"

using namespace ltlmp;

namespace {
constexpr std::size_t kMaxTranslated = 8;


// A letter of `from` (over from.aps()) as a letter of `to`, by name.
automaton::Letter rename(automaton::Letter l, const automaton::Dfa& from, const automaton::Dfa& to) {
  automaton::Letter out = 0;
  for (unsigned i = 0; i < from.aps().size(); ++i)
    if ((l >> i) & 1U)
      if (auto j = to.ap_index(from.aps()[i])) out |= automaton::Letter{1} << *j;
  return out;
}

void agree(const automaton::Dfa& whole, const automaton::Dfa& lazy, const std::uint8_t* data, std::size_t size,
           const std::string& formula) {
  // Words from the input's bytes, so that each input tries the same ones.
  std::uint64_t x = 0x9e3779b97f4a7c15ULL ^ size;
  for (std::size_t i = 0; i < size; ++i) x = (x ^ data[i]) * 0x100000001b3ULL;
  const unsigned n = static_cast<unsigned>(whole.aps().size());
  const automaton::Letter mask = n >= 64 ? ~automaton::Letter{0} : (automaton::Letter{1} << n) - 1;
  for (int word = 0; word < 8; ++word) {
    automaton::State a = whole.initial(), b = lazy.initial();
    for (int k = 0; k < 12; ++k) {
      x ^= x << 13, x ^= x >> 7, x ^= x << 17;
      const automaton::Letter l = x & mask;
      a = whole.step(a, l);
      b = lazy.step(b, rename(l, whole, lazy));
      if (whole.accepting(a) != lazy.accepting(b))
        fuzz::wrong("the minimal DFA and the on-the-fly one disagree on a word of " + formula);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto task = ltl::task_text(fuzz::text(data, size), "<fuzz>");
  if (!task) return 0;
  const auto parsed = ltl::parse(*task.formula);
  if (!parsed) {
    (void)parsed.error_report();
    return 0;
  }
  const ltl::Formula f = *parsed.formula;
  const std::string printed = f.to_string();
  const auto again = ltl::parse(printed);
  if (!again) fuzz::wrong("printed formula does not parse: " + printed + " (" + again.error_line() + ")");
  if (!(*again.formula == f)) fuzz::wrong("printed formula parses to another formula: " + printed);
  // Translation is exponential in the propositions by nature: beyond eight,
  // one input under ASan takes a second on its own (the hang limit), and a
  // hang there is the benchmarks' business, not a reader's.
  if (f.aps().size() > kMaxTranslated) return 0;
  for (auto semantics : {automaton::Semantics::CoSafe, automaton::Semantics::Ltlf}) {
    const auto t = automaton::translate(f, semantics, automaton::Tier::Auto);
    if (!t || t.dfa->on_the_fly()) continue;
    const auto lazy = automaton::translate(f, semantics, automaton::Tier::Lazy);
    if (!lazy) fuzz::wrong("the explicit tier translates but the lazy one refuses: " + printed);
    agree(*t.dfa, *lazy.dfa, data, size, printed);
    if (semantics == automaton::Semantics::CoSafe) {
      const auto back = automaton::from_hoa(automaton::to_hoa(*t.dfa, printed));
      if (!back) fuzz::wrong("our own HOA does not read back: " + back.error);
      if (back.dfa->num_states() != t.dfa->num_states())
        fuzz::wrong("HOA round trip changes the state count of " + printed);
    }
  }
  return 0;
}
