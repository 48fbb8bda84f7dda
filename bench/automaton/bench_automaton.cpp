// Parsing and translation of the thesis task formulas (data/tasks/) and of
// phi3,k for k = 2..12, and Dfa::step on random letters.
//
// Hash-consed formula nodes are interned for the life of the process, so only
// the first translation of a formula allocates its nodes; later iterations
// measure the translation proper.
#include <benchmark/benchmark.h>

#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <ltlmp/automaton/translate.hpp>
#include <ltlmp/ltl/parse.hpp>
#include <ltlmp/ltl/task_file.hpp>

namespace {

using namespace ltlmp;

std::string read_task(const std::string& name) {
  const std::string path = std::string(LTLMP_SOURCE_DIR) + "/data/tasks/" + name + ".ltl";
  ltl::TaskFile task = ltl::read_task_file(path);
  if (!task) throw std::runtime_error(task.error);
  return *task.formula;
}

ltl::Formula parse_task(const std::string& name) {
  ltl::ParseResult r = ltl::parse(read_task(name));
  if (!r) throw std::runtime_error(name + ": " + r.error_report());
  return *r.formula;
}

automaton::Dfa translate_task(const std::string& name) {
  automaton::TranslateResult r = automaton::translate(parse_task(name));
  if (!r) throw std::runtime_error(name + ": " + r.error);
  return *std::move(r.dfa);
}

void BM_Parse(benchmark::State& state, const std::string& name) {
  const std::string text = read_task(name);
  for (auto _ : state) {
    ltl::ParseResult r = ltl::parse(text);
    benchmark::DoNotOptimize(r.formula);
  }
  state.counters["chars"] = static_cast<double>(text.size());
}

void BM_Translate(benchmark::State& state, const std::string& name) {
  const ltl::Formula f = parse_task(name);
  std::size_t states = 0, edges = 0;
  for (auto _ : state) {
    automaton::TranslateResult r = automaton::translate(f);
    if (!r) {
      state.SkipWithError(r.error.c_str());
      return;
    }
    states = r.dfa->num_states();
    edges = r.dfa->num_edges();
    benchmark::DoNotOptimize(r.dfa);
  }
  state.counters["states"] = static_cast<double>(states);
  state.counters["edges"] = static_cast<double>(edges);
  state.counters["aps"] = static_cast<double>(f.aps().size());
}

// Parse + translate from text, as `ltlmp translate` does.
void BM_ParseTranslate(benchmark::State& state, const std::string& name) {
  const std::string text = read_task(name);
  std::size_t states = 0;
  for (auto _ : state) {
    automaton::TranslateResult r = automaton::translate(std::string_view(text));
    if (!r) {
      state.SkipWithError(r.error.c_str());
      return;
    }
    states = r.dfa->num_states();
    benchmark::DoNotOptimize(r.dfa);
  }
  state.counters["states"] = static_cast<double>(states);
}

// One step per iteration, each depending on the previous state, over a
// precomputed ring of random letters; the state restarts from the initial
// state after an accepting state or the sink is reached so that the walk
// keeps visiting interesting states.
void BM_Step(benchmark::State& state, const std::string& name) {
  const automaton::Dfa dfa = translate_task(name);
  const unsigned n = static_cast<unsigned>(dfa.aps().size());
  std::mt19937_64 rng(42);
  std::vector<automaton::Letter> letters(1u << 16);
  const automaton::Letter mask = n >= 64 ? ~automaton::Letter{0} : (automaton::Letter{1} << n) - 1;
  for (auto& l : letters) l = rng() & mask;
  std::vector<std::uint8_t> restart(dfa.num_states());
  for (automaton::State s = 0; s < dfa.num_states(); ++s)
    restart[s] = dfa.accepting(s) || dfa.is_sink(s);
  automaton::State s = dfa.initial();
  const automaton::State init = dfa.initial();
  std::size_t i = 0;
  for (auto _ : state) {
    s = dfa.step(s, letters[i]);
    benchmark::DoNotOptimize(s);
    s = restart[s] ? init : s;
    i = (i + 1) & (letters.size() - 1);
  }
  state.counters["states"] = static_cast<double>(dfa.num_states());
  state.counters["ns_per_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Raw chained steps without restarts: 1024 dependent steps per iteration.
void BM_StepChain(benchmark::State& state, const std::string& name) {
  const automaton::Dfa dfa = translate_task(name);
  const unsigned n = static_cast<unsigned>(dfa.aps().size());
  std::mt19937_64 rng(7);
  std::vector<automaton::Letter> letters(1024);
  const automaton::Letter mask = n >= 64 ? ~automaton::Letter{0} : (automaton::Letter{1} << n) - 1;
  // Letters that mostly make no progress, so the chain stays away from the
  // absorbing accepting state: each proposition holds with probability 1/8.
  for (auto& l : letters) l = rng() & rng() & rng() & mask;
  automaton::State s = dfa.initial();
  for (auto _ : state) {
    for (automaton::Letter l : letters) {
      s = dfa.step(s, l);
      benchmark::DoNotOptimize(s);
    }
    if (dfa.accepting(s)) s = dfa.initial();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(letters.size()));
  state.counters["states"] = static_cast<double>(dfa.num_states());
  state.counters["ns_per_step"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(letters.size()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

const bool registered = [] {
  for (const char* name : {"phi1", "phi2_k3", "phi4"}) {
    benchmark::RegisterBenchmark(("parse/" + std::string(name)).c_str(), BM_Parse, name);
    benchmark::RegisterBenchmark(("translate/" + std::string(name)).c_str(), BM_Translate, name)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("parse_translate/" + std::string(name)).c_str(), BM_ParseTranslate,
                                 name)
        ->Unit(benchmark::kMicrosecond);
  }
  for (int k = 2; k <= 12; ++k) {
    const std::string name = "phi3_k" + std::to_string(k);
    benchmark::RegisterBenchmark(("parse/" + name).c_str(), BM_Parse, name);
    auto* b = benchmark::RegisterBenchmark(("translate/" + name).c_str(), BM_Translate, name);
    b->Unit(k >= 8 ? benchmark::kMillisecond : benchmark::kMicrosecond);
    if (k >= 10) b->Iterations(k >= 12 ? 3 : 5);
  }
  for (const char* name : {"phi2_k3", "phi3_k12"}) {
    benchmark::RegisterBenchmark(("step/" + std::string(name)).c_str(), BM_Step, name);
    benchmark::RegisterBenchmark(("step_chain/" + std::string(name)).c_str(), BM_StepChain, name);
  }
  return true;
}();

}  // namespace
