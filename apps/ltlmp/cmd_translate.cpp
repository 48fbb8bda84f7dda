// ltlmp translate: LTL formula -> minimal DFA (text, JSON statistics, HOA, DOT).
#include <CLI/CLI.hpp>
#include <chrono>
#include <fmt/core.h>
#include <nlohmann/json.hpp>
#include <sstream>

#include <ltlmp/automaton/io.hpp>
#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/ltl/parse.hpp>
#include <ltlmp/ltl/task_file.hpp>

#include "command.hpp"
#include "task_input.hpp"

// Its own namespace: unity batches (LTLMP_UNITY) put commands in one file.
namespace ltlmp::cli::cmd_translate {
namespace {

struct Options {
  std::string formula;
  std::string file;
  std::string semantics = "cosafe";
  std::string format = "text";
  std::string automaton = "explicit";
  std::size_t max_states = automaton::TranslateBudget{}.max_states;
  std::string max_memory;
};

// The on-the-fly tier has no whole automaton to print: what is known of the
// initial state (docs/automata.md, "Two tiers").
void print_lazy_text(const automaton::Dfa& dfa, const std::string& formula) {
  fmt::print("formula: {}\n", formula);
  fmt::print("automaton: on the fly (states are built when a search steps into them)\n");
  fmt::print("states built: {}\n", dfa.num_states());
  std::string aps;
  for (std::size_t i = 0; i < dfa.aps().size(); ++i) aps += fmt::format("{}{}={}", i ? " " : "", i, dfa.aps()[i]);
  fmt::print("propositions: {}\n", aps.empty() ? "(none)" : aps);
  const automaton::State q = dfa.initial();
  std::string must;
  for (unsigned i = 0; i < dfa.aps().size(); ++i)
    if (dfa.mandatory(q) >> i & 1) must += fmt::format("{}{}", must.empty() ? "" : " ", dfa.aps()[i]);
  fmt::print("initial: {}{}{}\n", q, dfa.accepting(q) ? " accepting" : "", dfa.is_sink(q) ? " sink" : "");
  fmt::print("mandatory from the initial state: {}\n", must.empty() ? "(none)" : must);
}

void print_text(const automaton::Dfa& dfa, const std::string& formula) {
  fmt::print("formula: {}\n", formula);
  fmt::print("states: {} (accepting {}, sink {})\n", dfa.num_states(), dfa.num_accepting(),
             dfa.sink() ? "yes" : "no");
  fmt::print("initial: {}\n", dfa.initial());
  std::string aps;
  for (std::size_t i = 0; i < dfa.aps().size(); ++i) aps += fmt::format("{}{}={}", i ? " " : "", i, dfa.aps()[i]);
  fmt::print("propositions: {}\n", aps.empty() ? "(none)" : aps);
  for (automaton::State s = 0; s < dfa.num_states(); ++s) {
    fmt::print("state {}{}{} (distance to acceptance {}):\n", s, dfa.accepting(s) ? " accepting" : "",
               dfa.is_sink(s) ? " sink" : "",
               dfa.distance(s) == automaton::kUnreachable ? std::string("-") : std::to_string(dfa.distance(s)));
    for (const auto& e : dfa.edges(s)) {
      std::string label;
      for (unsigned i = 0; i < dfa.aps().size(); ++i) {
        const automaton::Letter bit = automaton::Letter{1} << i;
        if (!(e.cube.care & bit)) continue;
        label += fmt::format("{}{}{}", label.empty() ? "" : " & ", (e.cube.value & bit) ? "" : "!", dfa.aps()[i]);
      }
      fmt::print("  [{}] -> {}\n", label.empty() ? "true" : label, e.target);
    }
  }
}

Runner setup(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  CLI::Option* formula = app.add_option("formula", opt->formula, "LTL formula (docs/ltl.md)");
  CLI::Option* file = app.add_option("-F,--file", opt->file, "read the formula from a file ('#' starts a comment line)");
  app.add_option("--semantics", opt->semantics, "cosafe (good prefixes, default) or ltlf (finite traces)")
      ->check(CLI::IsMember({"cosafe", "ltlf"}));
  app.add_option("--format", opt->format, "text, json, hoa or dot")
      ->check(CLI::IsMember({"text", "json", "hoa", "dot"}));
  app.add_option("--automaton", opt->automaton,
                 "explicit (default: the whole minimal DFA), lazy (the on-the-fly tier: nothing is explored "
                 "beyond the initial state) or auto (explicit when small)")
      ->check(CLI::IsMember({"explicit", "lazy", "auto"}));
  app.add_option("--max-states", opt->max_states,
                 "budget of the explicit automaton: states before minimisation (default 1048576; past it exit 1)")
      ->check(CLI::PositiveNumber);
  app.add_option("--max-memory", opt->max_memory,
                 "budget of the explicit automaton's tables, e.g. 512M or 2G (default 1G; past it exit 1)");
  return [opt, formula, file]() -> int {
    automaton::TranslateBudget budget;
    budget.max_states = opt->max_states;
    if (!opt->max_memory.empty()) budget.max_memory = parse_memory(opt->max_memory);
    const bool given = formula->count() > 0, from_file = file->count() > 0;
    if (given == from_file)
      throw BadInput(given ? "give either a FORMULA or --file, not both" : "give a FORMULA or --file FILE");
    std::string text = opt->formula;
    if (from_file) {
      ltl::TaskFile task = ltl::read_task_file(opt->file);
      if (!task) throw BadInput(task.error);
      text = *task.formula;
    }
    const auto sem = opt->semantics == "ltlf" ? automaton::Semantics::Ltlf : automaton::Semantics::CoSafe;
    ltl::ParseResult parsed = ltl::parse(text);
    // A formula read from a file: its errors name the file.
    const std::string where = from_file ? opt->file + ": " : "";
    if (!parsed) throw BadInput(where + parsed.error_report());
    const auto t0 = std::chrono::steady_clock::now();
    automaton::Tier tier = *automaton::parse_tier(opt->automaton);
    const bool whole = opt->format == "hoa" || opt->format == "dot";
    if (whole && tier == automaton::Tier::Lazy)
      throw BadInput(fmt::format("--format {} prints the whole automaton: use --automaton explicit or auto "
                                 "(lazy builds states only as a search reaches them)",
                                 opt->format));
    if (whole) tier = automaton::Tier::Explicit;
    automaton::TranslateResult r = automaton::translate(*parsed.formula, sem, tier, budget);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!r && !r.budget.empty()) {
      // A budget, not bad input: exit 1 as a search that runs out of its budget.
      fmt::print(stderr, "ltlmp translate: stopped after {:.1f} s: {}\n", ms / 1000.0,
                 r.budget == "states"
                     ? fmt::format("the explicit automaton needs more than --max-states {} states before "
                                   "minimisation",
                                   budget.max_states)
                     : fmt::format("the explicit automaton needs more than --max-memory {}",
                                   format_bytes(budget.max_memory)));
      fmt::print(stderr, "{}", whole ? fmt::format("(--format {} prints the whole automaton: raise the budget)\n",
                                                   opt->format)
                                     : std::string("(--automaton auto builds an automaton this large on the fly, "
                                                   "or raise the budget)\n"));
      return kExitNoPlan;
    }
    if (!r) throw BadInput(where + r.error);
    const automaton::Dfa& dfa = *r.dfa;
    const std::string printed = parsed.formula->to_string();
    if (opt->format == "json") {
      nlohmann::json j = {{"formula", printed},
                          {"semantics", opt->semantics},
                          {"aps", dfa.aps()},
                          {"states", dfa.num_states()},
                          {"accepting", dfa.num_accepting()},
                          {"sink", dfa.sink().has_value()},
                          {"edges", dfa.num_edges()},
                          {"time_ms", ms}};
      if (dfa.on_the_fly()) {
        j["automaton"] = "lazy";
        // States built: the initial one (and what deciding its acceptance
        // needed); its mandatory propositions.
        nlohmann::json must = nlohmann::json::array();
        for (unsigned i = 0; i < dfa.aps().size(); ++i)
          if (dfa.mandatory(dfa.initial()) >> i & 1) must.push_back(dfa.aps()[i]);
        j["initial_accepting"] = dfa.accepting(dfa.initial());
        j["mandatory"] = must;
        j["states"] = dfa.num_states();
        j["accepting"] = dfa.num_accepting();
        j["edges"] = dfa.num_edges();
      }
      fmt::print("{}\n", j.dump());
    } else if (opt->format == "hoa") {
      fmt::print("{}", automaton::to_hoa(dfa, printed));
    } else if (opt->format == "dot") {
      fmt::print("{}", automaton::to_dot(dfa, printed));
    } else if (dfa.on_the_fly()) {
      print_lazy_text(dfa, printed);
    } else {
      print_text(dfa, printed);
    }
    return kExitOk;
  };
}

const Registration reg{"translate", "Translate an LTL formula into its minimal DFA", setup};

}  // namespace
}  // namespace ltlmp::cli::cmd_translate
