// The task's tables the heuristics share (task_tables.hpp).
#include <ltlmp/product/task_tables.hpp>

#include <algorithm>

namespace ltlmp::product {

TaskTables::TaskTables(const automaton::Dfa& dfa, const std::vector<Letter>& masks, std::uint32_t objects,
                       std::uint32_t locations, std::uint32_t nodes)
    : dfa_(&dfa), masks_(&masks), objects_(objects), locations_(locations), nodes_(nodes), bits_(objects, 0) {
  for (std::uint32_t o = 0; o < objects; ++o)
    for (std::uint32_t l = 0; l < locations; ++l) bits_[o] |= mask(o, l);
}

const TaskTables::Into& TaskTables::into() const {
  if (!into_built_) {
    const automaton::Dfa& dfa = *dfa_;
    into_.assign(dfa.num_states(), {});
    for (automaton::State q = 0; q < dfa.num_states(); ++q)
      if (!dfa.is_sink(q))
        for (const auto& e : dfa.edges(q))
          if (e.target != q && !dfa.is_sink(e.target)) into_[e.target].emplace_back(q, &e.cube);
    into_built_ = true;
  }
  return into_;
}

void TaskTables::reach_acceptance(const std::function<bool(const automaton::Cube&)>& keep,
                                  std::vector<bool>& ok) const {
  const automaton::Dfa& dfa = *dfa_;
  const Into& in = into();
  ok.assign(dfa.num_states(), false);
  std::vector<automaton::State> stack;
  for (automaton::State q = 0; q < dfa.num_states(); ++q)
    if (dfa.accepting(q)) {
      ok[q] = true;
      stack.push_back(q);
    }
  while (!stack.empty()) {
    const automaton::State t = stack.back();
    stack.pop_back();
    for (const auto& [q, cube] : in[t])
      if (!ok[q] && keep(*cube)) {
        ok[q] = true;
        stack.push_back(q);
      }
  }
}

void floyd_warshall(double* m, std::uint32_t n) {
  for (std::uint32_t k = 0; k < n; ++k)
    for (std::uint32_t i = 0; i < n; ++i) {
      const double ik = m[std::size_t{i} * n + k];
      double* row = m + std::size_t{i} * n;
      const double* krow = m + std::size_t{k} * n;
      for (std::uint32_t j = 0; j < n; ++j) row[j] = std::min(row[j], ik + krow[j]);
    }
}

}  // namespace ltlmp::product
