#include "task_input.hpp"

#include <cctype>
#include <chrono>
#include <fmt/core.h>
#include <memory>
#include <unistd.h>

#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/ltl/parse.hpp>

#include "command.hpp"

namespace ltlmp::cli {

TaskInput read_task(const scene::Scenario& s, const std::string& scenario_path, const std::string& task,
                    const std::string& formula, automaton::Semantics semantics, automaton::Tier tier) {
  if (task.empty() == formula.empty())
    throw BadInput(task.empty() ? "give --task NAME or --formula F" : "give --task or --formula, not both");
  std::string text = formula;
  if (!task.empty()) {
    auto t = s.task(task);
    if (!t) {
      std::string names;
      for (const auto& [n, f] : s.tasks()) names += (names.empty() ? "" : ", ") + n;
      throw BadInput(fmt::format("--task {}: no such task in {} (tasks: {})", task, scenario_path,
                                 names.empty() ? "none" : names));
    }
    text = *t;
  }
  auto parsed = ltl::parse(text);
  if (!parsed) throw BadInput(fmt::format("formula '{}': {}", text, parsed.error_line()));
  if (std::string err = s.check_formula(*parsed.formula); !err.empty())
    throw BadInput(fmt::format("formula '{}': {}", text, err));
  auto t = automaton::translate(*parsed.formula, semantics, tier);
  if (!t) throw BadInput(fmt::format("formula '{}': {}", text, t.error));
  return {std::move(text), *std::move(t.dfa)};
}

std::string describe_dfa(const automaton::Dfa& dfa) {
  if (dfa.on_the_fly()) return fmt::format("DFA on the fly, {} states built", dfa.num_states());
  return fmt::format("DFA {} states", dfa.num_states());
}

product::Strategy parse_strategy(const std::string& name) {
  if (name == "astar") return product::Strategy::AStar;
  if (name == "wastar") return product::Strategy::WeightedAStar;
  if (name == "greedy") return product::Strategy::Greedy;
  if (name == "anytime") return product::Strategy::Anytime;
  if (name == "bgl-dijkstra") return product::Strategy::BglDijkstra;
  if (name == "bgl-astar") return product::Strategy::BglAStar;
  return product::Strategy::Dijkstra;
}

}  // namespace ltlmp::cli

namespace ltlmp::cli {

std::uint64_t parse_memory(const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  std::string unit = text.substr(used);
  for (auto& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (unit.size() >= 2 && unit.back() == 'B') unit.pop_back();
  if (unit.size() == 2 && unit.back() == 'I') unit.pop_back();
  double scale = 0;
  if (unit.empty()) scale = 1024.0 * 1024;
  else if (unit == "K") scale = 1024.0;
  else if (unit == "M") scale = 1024.0 * 1024;
  else if (unit == "G") scale = 1024.0 * 1024 * 1024;
  else if (unit == "T") scale = 1024.0 * 1024 * 1024 * 1024;
  if (used == 0 || scale == 0 || !(v > 0) || v * scale > 1.8e19)
    throw BadInput(fmt::format("--max-memory {}: expected a positive size such as 512M, 4G or 1.5G "
                               "(a plain number is MiB)",
                               text));
  return static_cast<std::uint64_t>(v * scale);
}

std::uint64_t default_memory_budget() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return std::uint64_t{4} << 30;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) / 2;
}

search::ProgressFn progress_printer(const std::string& name, bool quiet) {
  if (quiet) return {};
  using Clock = std::chrono::steady_clock;
  auto start = std::make_shared<Clock::time_point>(Clock::now());
  auto last = std::make_shared<Clock::time_point>(*start);
  return [name, start, last](const search::ProgressReport& r) {
    const auto now = Clock::now();
    if (now - *last < std::chrono::seconds(1)) return;
    *last = now;
    fmt::print(stderr, "{}: {} nodes expanded, cost so far {}, {:.1f} s\n", name, r.expanded, r.g,
               std::chrono::duration<double>(now - *start).count());
  };
}

}  // namespace ltlmp::cli
