#include "task_input.hpp"

#include <chrono>
#include <fmt/core.h>
#include <fmt/format.h>
#include <memory>
#include <string>

#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/planner/task_plan.hpp>
#include <ltlmp/search/memory.hpp>

#include "command.hpp"

namespace ltlmp::cli {

TaskInput read_task(const scene::Scenario& s, const std::string& scenario_path, const std::string& task,
                    const std::string& formula, automaton::Semantics semantics, automaton::Tier tier) {
  try {
    return planner::task_dfa(s, scenario_path, task, formula, semantics, tier);
  } catch (const std::invalid_argument& e) {
    throw BadInput(e.what());
  }
}

std::string describe_dfa(const automaton::Dfa& dfa) {
  if (dfa.on_the_fly()) return fmt::format("DFA on the fly, {} states built", dfa.num_states());
  return fmt::format("DFA {} states", dfa.num_states());
}

product::Strategy parse_strategy(const std::string& name) {
  if (auto s = product::parse_strategy(name)) return *s;
  throw BadInput(fmt::format("--search {}: expected one of {}", name, fmt::join(product::strategy_names(), ", ")));
}

std::vector<std::string> strategy_choices() {
  return {product::strategy_names().begin(), product::strategy_names().end()};
}

}  // namespace ltlmp::cli

namespace ltlmp::cli {

std::uint64_t parse_memory(const std::string& text) {
  if (auto bytes = search::parse_memory_size(text)) return *bytes;
  throw BadInput(fmt::format("--max-memory {}: expected a positive size such as 512M, 4G or 1.5G "
                             "(a plain number is MiB)",
                             text));
}

std::uint64_t default_memory_budget() { return search::default_memory_budget(); }

search::ProgressFn progress_printer(const std::string& name, bool quiet) {
  if (quiet) return {};
  using Clock = std::chrono::steady_clock;
  auto start = std::make_shared<Clock::time_point>(Clock::now());
  auto last = std::make_shared<Clock::time_point>(*start);
  return [name, start, last](const search::ProgressReport& r) {
    const auto now = Clock::now();
    if (now - *last < std::chrono::seconds(1)) return;
    *last = now;
    // Three decimals, trailing zeros dropped: the makespan search's
    // tie-breaks (2^-16 per action, makespan.hpp) are no part of the cost.
    std::string g = fmt::format("{:.3f}", r.g);
    while (g.back() == '0') g.pop_back();
    if (g.back() == '.') g.pop_back();
    fmt::print(stderr, "{}: {} nodes expanded, cost so far {}, {:.1f} s\n", name, r.expanded, g,
               std::chrono::duration<double>(now - *start).count());
  };
}

}  // namespace ltlmp::cli
