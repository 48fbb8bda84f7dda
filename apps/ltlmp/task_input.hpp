#pragma once
// What `task-plan` and `plan` both read from their arguments: the task (a
// scenario's --task or a --formula), checked against the scenario and
// translated, and the --search strategy. Bad input throws cli::BadInput.
#include <cstdint>
#include <string>

#include <ltlmp/automaton/dfa.hpp>
#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/planner/task_plan.hpp>
#include <ltlmp/product/guide.hpp>
#include <ltlmp/scene/scenario.hpp>

namespace ltlmp::cli {

// The formula's text as the user or the scenario wrote it, and its DFA:
// what the planner's front door takes (planner/request.hpp).
using TaskInput = planner::TaskDfa;

// Exactly one of `task` and `formula` must be non-empty. `scenario_path`
// only names the file in messages.
TaskInput read_task(const scene::Scenario& s, const std::string& scenario_path, const std::string& task,
                    const std::string& formula, automaton::Semantics semantics,
                    automaton::Tier tier = automaton::Tier::Auto);

// "DFA 16 states" or "DFA on the fly, 24 states built".
std::string describe_dfa(const automaton::Dfa& dfa);

// auto, dijkstra, astar, wastar, greedy, anytime, bgl-dijkstra, bgl-astar (the CLI
// checks membership).
product::Strategy parse_strategy(const std::string& name);
// The names --search takes (product::strategy_names()), for CLI::IsMember.
std::vector<std::string> strategy_choices();

// --max-memory: "SIZE" with a unit K, M, G or T (binary; "KiB", "MB" and the
// like are read the same), or a plain number of MiB. Throws BadInput.
std::uint64_t parse_memory(const std::string& text);
// The default memory budget of a search: half of this machine's physical
// memory (4 GiB when it cannot be read), so that the machine stays usable.
std::uint64_t default_memory_budget();
using search::format_bytes;

// Progress lines on stderr ("NAME: N nodes expanded, cost so far G, T s"),
// at most one a second, from the first second on; nothing when quiet.
search::ProgressFn progress_printer(const std::string& name, bool quiet);

}  // namespace ltlmp::cli
