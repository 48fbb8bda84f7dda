#pragma once
// Helpers shared by the automaton tests: random formulas, explicit-letter
// DFA runs and an independent equivalence check.
#include <random>
#include <string>
#include <vector>

#include <ltlmp/automaton/dfa.hpp>
#include <ltlmp/ltl/formula.hpp>
#include <ltlmp/ltl/parse.hpp>
#include <ltlmp/ltl/task_file.hpp>

namespace ltlmp::test {

inline ltl::Formula random_formula(std::mt19937& rng, unsigned props, int depth, bool cosafe_ops) {
  std::uniform_int_distribution<int> pick(0, 99);
  auto atom = [&] {
    std::uniform_int_distribution<unsigned> p(0, props - 1);
    return ltl::ap("p" + std::to_string(p(rng)));
  };
  if (depth <= 0 || pick(rng) < 15) {
    const int r = pick(rng);
    if (r < 4) return ltl::tt();
    if (r < 7) return ltl::ff();
    return r < 75 ? atom() : ltl::not_(atom());
  }
  auto sub = [&] { return random_formula(rng, props, depth - 1, cosafe_ops); };
  const int r = pick(rng) % (cosafe_ops ? 7 : 12);
  switch (r) {
    case 0: return ltl::and_(sub(), sub());
    case 1: return ltl::or_(sub(), sub());
    case 2: return ltl::X(sub());
    case 3: return ltl::F(sub());
    case 4: return ltl::U(sub(), sub());
    case 5: return ltl::M(sub(), sub());
    case 6: return ltl::strong_X(sub());
    case 7: return ltl::G(sub());
    case 8: return ltl::R(sub(), sub());
    case 9: return ltl::W(sub(), sub());
    case 10: return ltl::not_(sub());
    default: return ltl::implies(sub(), sub());
  }
}

// The DFA's letter for a word letter over the test's proposition numbering
// (bit i = "p<i>").
inline automaton::Letter to_dfa_letter(const automaton::Dfa& d, std::uint64_t l) {
  automaton::Letter out = 0;
  for (unsigned i = 0; i < d.aps().size(); ++i) {
    const unsigned p = static_cast<unsigned>(std::stoul(d.aps()[i].substr(1)));
    if ((l >> p) & 1u) out |= automaton::Letter{1} << i;
  }
  return out;
}

inline bool dfa_accepts(const automaton::Dfa& d, const std::vector<std::uint64_t>& w) {
  automaton::State s = d.initial();
  for (std::uint64_t l : w) s = d.step(s, to_dfa_letter(d, l));
  return d.accepting(s);
}

// Language equivalence of two DFAs over the same proposition names, by a
// breadth-first walk of the pair graph with explicit letters.
inline bool equivalent(const automaton::Dfa& a, const automaton::Dfa& b) {
  if (a.aps() != b.aps()) return false;
  const std::uint64_t letters = std::uint64_t{1} << a.aps().size();
  std::vector<std::pair<automaton::State, automaton::State>> todo{{a.initial(), b.initial()}};
  std::vector<char> seen(a.num_states() * b.num_states(), 0);
  seen[a.initial() * b.num_states() + b.initial()] = 1;
  while (!todo.empty()) {
    auto [p, q] = todo.back();
    todo.pop_back();
    if (a.accepting(p) != b.accepting(q)) return false;
    for (std::uint64_t l = 0; l < letters; ++l) {
      const auto p2 = a.step(p, l), q2 = b.step(q, l);
      char& s = seen[p2 * b.num_states() + q2];
      if (!s) s = 1, todo.push_back({p2, q2});
    }
  }
  return true;
}

// Table filling with explicit letters: no two distinct reachable states of
// `d` accept the same language. Independent of the library's minimiser.
inline bool no_equivalent_states(const automaton::Dfa& d) {
  const std::size_t n = d.num_states();
  const std::uint64_t letters = std::uint64_t{1} << d.aps().size();
  std::vector<char> diff(n * n, 0);
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t q = 0; q < n; ++q) diff[p * n + q] = d.accepting(static_cast<automaton::State>(p)) != d.accepting(static_cast<automaton::State>(q));
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t p = 0; p < n; ++p)
      for (std::size_t q = p + 1; q < n; ++q) {
        if (diff[p * n + q]) continue;
        for (std::uint64_t l = 0; l < letters; ++l) {
          const auto p2 = d.step(static_cast<automaton::State>(p), l);
          const auto q2 = d.step(static_cast<automaton::State>(q), l);
          if (diff[p2 * n + q2]) {
            diff[p * n + q] = diff[q * n + p] = 1;
            changed = true;
            break;
          }
        }
      }
  }
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t q = p + 1; q < n; ++q)
      if (!diff[p * n + q]) return false;
  return true;
}

inline std::string task_formula(const std::string& name) {
  ltl::TaskFile task = ltl::read_task_file(std::string(LTLMP_SOURCE_DIR) + "/data/tasks/" + name + ".ltl");
  return task.formula.value_or("");
}

}  // namespace ltlmp::test
