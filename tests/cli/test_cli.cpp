// End-to-end checks of the `ltlmp` executable (contracts §3): exit codes,
// error messages on stderr, and the json / hoa output of `translate`.
#include <catch2/catch.hpp>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace {

struct Run {
  int status = -1;  // exit code, or -1 when the process did not exit normally
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs LTLMP_EXE with `args` (no shell), capturing stdout and stderr.
Run ltlmp(const std::vector<std::string>& args) {
  char dir_template[] = "/tmp/ltlmp_test_cli.XXXXXX";
  const char* dir = mkdtemp(dir_template);
  REQUIRE(dir != nullptr);
  const std::string out_path = std::string(dir) + "/out", err_path = std::string(dir) + "/err";

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);

  std::vector<std::string> argv_s{LTLMP_EXE};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);

  pid_t pid = 0;
  const int rc = posix_spawn(&pid, LTLMP_EXE, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  REQUIRE(rc == 0);
  int wstatus = 0;
  while (waitpid(pid, &wstatus, 0) < 0) REQUIRE(errno == EINTR);

  Run r;
  r.status = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1;
  r.out = slurp(out_path);
  r.err = slurp(err_path);
  std::remove(out_path.c_str());
  std::remove(err_path.c_str());
  rmdir(dir);
  return r;
}

Run translate(const std::string& formula, std::vector<std::string> extra = {}) {
  std::vector<std::string> args{"translate", formula};
  args.insert(args.end(), extra.begin(), extra.end());
  return ltlmp(args);
}

nlohmann::json json_of(const std::string& formula, std::vector<std::string> extra = {}) {
  extra.insert(extra.end(), {"--format", "json"});
  const Run r = translate(formula, extra);
  INFO("formula: " << formula << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  REQUIRE(r.err.empty());
  nlohmann::json j;
  REQUIRE_NOTHROW(j = nlohmann::json::parse(r.out));
  return j;
}

bool contains(const std::string& s, const std::string& piece) { return s.find(piece) != std::string::npos; }

}  // namespace

TEST_CASE("malformed formulas exit 2 with a message pointing at the problem", "[cli]") {
  struct Bad {
    const char* formula;
    const char* where;  // "column N" in the message
  };
  const std::vector<Bad> cases{
      {"a &", "column 4"},          {"& a", "column 1"},       {"(a", "column 1"},
      {"a)", "column 2"},           {"a U", "column 4"},       {"F", "column 2"},
      {"X[", "column 2"},           {"a b", "column 3"},       {"\"unterminated", "column 1"},
      {"a $ b", "column 3"},        {"2", "column 1"},         {"()", "column 2"},
      {"a -> ", "column 6"},        {"!", "column 2"},         {"a <-> <-> b", "column 7"},
      {"a || | b", "column 6"},     {"F(a U)", "column 6"},    {"(a b)", "column 4"},
      {"a && && b", "column 6"},    {"\"\"", "column 1"},      {"a = b", "column 3"},
      {"F(snack@cus1) & & F(snack@cus2)", "column 17"},        {"X[!]", "column 5"},
      {"a U U b", "column 5"},      {"   ", "column 4"},
  };
  // Hostile nesting is refused with a diagnostic, not a crash.
  const std::string deep(30000, '(');
  const Run deep_run = translate(deep + "a" + std::string(30000, ')'));
  CHECK(deep_run.status == 2);
  CHECK(contains(deep_run.err, "nested too deeply"));
  REQUIRE(cases.size() >= 20);
  for (const Bad& c : cases) {
    const Run r = translate(c.formula);
    INFO("formula: [" << c.formula << "]\nstdout: " << r.out << "\nstderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(contains(r.err, c.where));
    CHECK(contains(r.err, "syntax error"));
    CHECK(contains(r.err, std::string("  ") + c.formula + "\n"));  // the formula, shown
    CHECK(contains(r.err, "^"));                                   // and the caret
    CHECK(!contains(r.err, "internal error"));
  }
}

TEST_CASE("non-co-safe formulas exit 2 naming the offending sub-formula", "[cli]") {
  struct Case {
    const char* formula;
    const char* offending;
  };
  const std::vector<Case> cases{
      {"G a", "'G a'"},         {"a R b", "'a R b'"},       {"a W b", "'a W b'"},
      {"!F a", "'G !a'"},       {"F G a", "'G a'"},         {"!(a U b)", "'!a R !b'"},
      {"a -> G b", "'G b'"},    {"G F a", "'G F a'"},       {"!(a M b)", "'!a W !b'"},
      {"F(a & X G b)", "'G b'"}, {"F a & (b R c)", "'b R c'"}, {"[] a", "'G a'"},
      {"F a -> b", "'G !a'"},   {"a W false", "'G a'"},
  };
  for (const Case& c : cases) {
    const Run r = translate(c.formula);
    INFO("formula: [" << c.formula << "]\nstderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(contains(r.err, "not syntactically co-safe"));
    CHECK(contains(r.err, c.offending));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);  // one line
  }
}

TEST_CASE("translate with --semantics ltlf accepts G", "[cli]") {
  for (const char* f : {"G a", "a R b", "a W b", "F G a", "G(a -> F b)"}) {
    const Run r = translate(f, {"--semantics", "ltlf"});
    INFO(f << "\nstderr: " << r.err);
    CHECK(r.status == 0);
    CHECK(r.err.empty());
  }
  const nlohmann::json j = json_of("G a", {"--semantics", "ltlf"});
  CHECK(j["semantics"] == "ltlf");
  CHECK(j["states"].get<int>() >= 2);
}

TEST_CASE("translate --format json has the keys of contracts §3", "[cli]") {
  const std::set<std::string> keys{"formula", "semantics", "aps", "states",
                                   "accepting", "sink", "edges", "time_ms"};
  struct Known {
    const char* formula;
    int states;
    bool sink;
  };
  for (const Known& k : {Known{"F a", 2, false}, Known{"a U b", 3, true},
                         Known{"F a & F b & F c", 8, false}}) {
    INFO(k.formula);
    const nlohmann::json j = json_of(k.formula);
    REQUIRE(j.is_object());
    std::set<std::string> got;
    for (const auto& item : j.items()) got.insert(item.key());
    CHECK(got == keys);
    CHECK(j["formula"].is_string());
    CHECK(j["formula"] == k.formula);
    CHECK(j["semantics"] == "cosafe");
    CHECK(j["aps"].is_array());
    CHECK(j["states"].is_number_integer());
    CHECK(j["states"].get<int>() == k.states);
    CHECK(j["accepting"].is_number_integer());
    CHECK(j["accepting"].get<int>() == 1);
    CHECK(j["sink"].is_boolean());
    CHECK(j["sink"].get<bool>() == k.sink);
    CHECK(j["edges"].is_number_integer());
    CHECK(j["edges"].get<int>() >= k.states);
    CHECK(j["time_ms"].is_number());
    CHECK(j["time_ms"].get<double>() >= 0.0);
  }
  CHECK(json_of("F a")["aps"] == nlohmann::json::array({"a"}));
  CHECK(json_of("a U b")["aps"] == nlohmann::json::array({"a", "b"}));
  CHECK(json_of("F a & F b & F c")["aps"] == nlohmann::json::array({"a", "b", "c"}));
}

TEST_CASE("translate --automaton lazy reports the states built, HOA needs the explicit tier", "[cli]") {
  std::string f;
  for (int i = 1; i <= 20; ++i) f += (i > 1 ? " & " : "") + std::string("F(p") + std::to_string(i) + ")";
  const nlohmann::json j = json_of(f, {"--automaton", "lazy"});
  REQUIRE(j.is_object());
  CHECK(j["automaton"] == "lazy");
  CHECK(j["states"].get<int>() <= 3);   // the initial state, and what deciding its acceptance built
  CHECK(j["mandatory"].size() == 20);
  CHECK(j["initial_accepting"] == false);
  const nlohmann::json a = json_of(f, {"--automaton", "auto"});
  CHECK(a["automaton"] == "lazy");
  CHECK(!json_of("F a & F b", {"--automaton", "auto"}).contains("automaton"));   // explicit: contracts §3
  const Run text = translate("F a & F b", {"--automaton", "lazy"});
  CHECK(text.status == 0);
  CHECK(contains(text.out, "on the fly"));
  CHECK(contains(text.out, "mandatory from the initial state: a b"));
  const Run hoa = translate("F a", {"--automaton", "lazy", "--format", "hoa"});
  CHECK(hoa.status == 2);
  CHECK(contains(hoa.err, "--automaton explicit"));
  CHECK(translate("F a", {"--automaton", "auto", "--format", "hoa"}).status == 0);
}

TEST_CASE("translate: the explicit automaton's budget is exit 1 naming it, auto answers on the fly", "[cli]") {
  std::string f;
  for (int i = 0; i < 40; ++i) f += (i ? " & " : "") + std::string("F(p") + std::to_string(i) + ")";
  // 2^40 states: once this ran on past 30 s and 1.8 GB with no message.
  const Run mem = translate(f, {"--max-memory", "64M"});
  CHECK(mem.status == 1);
  CHECK(contains(mem.err, "stopped after"));
  CHECK(contains(mem.err, "needs more than --max-memory 64.0 MiB"));
  CHECK(contains(mem.err, "--automaton auto builds an automaton this large on the fly"));
  CHECK(mem.out.empty());
  // 9 progression states (the formula, then one per subset seen).
  const Run states = translate("F a & F b & F c", {"--max-states", "8", "--format", "hoa"});
  CHECK(states.status == 1);
  CHECK(contains(states.err, "needs more than --max-states 8 states before minimisation"));
  CHECK(contains(states.err, "--format hoa prints the whole automaton: raise the budget"));
  CHECK(translate("F a & F b & F c", {"--max-states", "9", "--format", "hoa"}).status == 0);
  CHECK(json_of(f, {"--automaton", "auto", "--max-memory", "64M"})["automaton"] == "lazy");
  // Bad budgets are bad input.
  CHECK(translate("F a", {"--max-states", "0"}).status == 2);
  const Run bad = translate("F a", {"--max-memory", "lots"});
  CHECK(bad.status == 2);
  CHECK(contains(bad.err, "--max-memory lots"));
}

TEST_CASE("translate --format hoa", "[cli]") {
  const Run r = translate("a U b", {"--format", "hoa"});
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.rfind("HOA: v1", 0) == 0);
  CHECK(contains(r.out, "\nacc-name: Buchi\n"));
  CHECK(contains(r.out, "\nAcceptance: 1 Inf(0)\n"));
  CHECK(contains(r.out, "\nStates: 3\n"));
  CHECK(contains(r.out, "deterministic"));
  CHECK(contains(r.out, "[t]"));
  CHECK(contains(r.out, "--BODY--"));
  CHECK(contains(r.out, "--END--"));
}

TEST_CASE("other formats", "[cli]") {
  const Run dot = translate("F a", {"--format", "dot"});
  CHECK(dot.status == 0);
  CHECK(contains(dot.out, "digraph"));
  const Run text = translate("F a");
  CHECK(text.status == 0);
  CHECK(contains(text.out, "states: 2"));
}

TEST_CASE("help exits 0", "[cli]") {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--help"}, {"translate", "--help"}, {"-h"}}) {
    const Run r = ltlmp(args);
    INFO(args.front() << "\n" << r.err);
    CHECK(r.status == 0);
    CHECK(contains(r.out + r.err, "translate"));
  }
  CHECK(contains(ltlmp({"translate", "--help"}).out, "--semantics"));
}

TEST_CASE("usage errors exit 2", "[cli]") {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"translate", "F a", "--frobnicate"},
        {"--frobnicate"},
        {"translate", "F a", "--format", "xml"},
        {"translate", "F a", "--semantics", "ltl"},
        {"no-such-command"},
        {},
        {"translate"},
        {"translate", ""},
        {"translate", "F a", "-F", LTLMP_SOURCE_DIR "/data/tasks/phi4.ltl"},
        {"translate", "-F", LTLMP_SOURCE_DIR "/data/tasks/no_such_file.ltl"}}) {
    const Run r = ltlmp(args);
    INFO((args.empty() ? std::string("(no arguments)") : args.back()) << "\nstderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(!r.err.empty());
    CHECK(!contains(r.err, "internal error"));
  }
}

TEST_CASE("translate -F reads a task file", "[cli]") {
  const Run r = ltlmp({"translate", "-F", LTLMP_SOURCE_DIR "/data/tasks/phi4.ltl", "--format", "json"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["aps"].size() == 5);
  CHECK(contains(j["formula"].get<std::string>(), "can@trash"));
  CHECK(j["states"].get<int>() >= 2);
  // The same formula given on the command line gives the same automaton.
  std::ifstream in(LTLMP_SOURCE_DIR "/data/tasks/phi4.ltl");
  std::string line, text;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') text += line;
  const nlohmann::json k = json_of(text);
  CHECK(k["states"] == j["states"]);
  CHECK(k["edges"] == j["edges"]);
  CHECK(k["formula"] == j["formula"]);
  const Run file = ltlmp({"translate", "--file", LTLMP_SOURCE_DIR "/data/tasks/phi1.ltl"});
  CHECK(file.status == 0);
}

TEST_CASE("a formula's syntax error names its file and shows the caret, in translate -F and task-plan", "[cli]") {
  const std::string bad = LTLMP_BINARY_DIR "/bad_task.ltl";
  std::ofstream(bad) << "# a task with a stray operator\nF(can@trash) & & F(snack@cus1)\n";
  const Run t = ltlmp({"translate", "-F", bad});
  INFO(t.err);
  CHECK(t.status == 2);
  CHECK(contains(t.err, bad + ": syntax error at column 16"));
  CHECK(contains(t.err, "\n                 ^"));
  const Run p = ltlmp({"task-plan", LTLMP_SOURCE_DIR "/data/scenarios/baxter.yaml", "--formula", "F(can@trash) & & F(snack@cus1)"});
  INFO(p.err);
  CHECK(p.status == 2);
  CHECK(contains(p.err, "syntax error at column 16"));
  CHECK(contains(p.err, "  F(can@trash) & & F(snack@cus1)\n                 ^"));
}
