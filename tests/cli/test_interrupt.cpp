// Interrupts and output files (contracts §3): SIGINT/SIGTERM during a long
// search stop it promptly, write the best plan so far and exit 130/143; a
// second signal ends the process at once; an output file is the old one or
// the whole new one, whenever the writer is killed; unwritable outputs are
// refused before any search.
#include <catch2/catch.hpp>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "run_cli.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string data(const std::string& f) { return std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/" + f; }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `ltlmp ARGS...` as a child whose stdout and stderr go to `log`.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> argv_s{LTLMP_EXE};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  // The child starts with SIGINT and SIGTERM at their defaults, whatever
  // the test runner has.
  posix_spawnattr_t at;
  posix_spawnattr_init(&at);
  sigset_t def;
  sigemptyset(&def);
  sigaddset(&def, SIGINT);
  sigaddset(&def, SIGTERM);
  posix_spawnattr_setsigdefault(&at, &def);
  posix_spawnattr_setflags(&at, POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  REQUIRE(posix_spawn(&pid, LTLMP_EXE, &fa, &at, argv.data(), environ) == 0);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&at);
  return pid;
}

int wait_status(pid_t pid) {
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  return status;
}

// "Promptly": the search stops when asked, not at its 120 s limit. The
// bound leaves room for a machine running tests side by side (a quiet one
// takes a few milliseconds: docs/cli.md).
#ifdef LTLMP_SANITIZED
constexpr double kPrompt = 3.0;  // s: searches run several times slower under ASan
#else
constexpr double kPrompt = 1.0;
#endif

// An anytime search on a scene where proving the optimum takes many seconds
// (docs/results.md, "Scale"): it has a guide within the first second.
void interrupted_anytime(int sig, int expected_rc) {
  const fs::path dir = fs::path(LTLMP_BINARY_DIR) / "test-interrupt" / std::to_string(sig);
  fs::create_directories(dir);
  const fs::path json = dir / "plan.json", log = dir / "log.txt";
  fs::remove(json);
  const std::string scene = data("generated/aisle_n24_m48.yaml");
  const pid_t pid = spawn({"task-plan", scene, "--task", "deliver", "--search", "anytime", "--time-limit", "120",
                           "--json", json.string()},
                          log);
  // Wait for the first guide: the progress line says "cost so far".
  const auto start = Clock::now();
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const auto t0 = Clock::now();
  REQUIRE(kill(pid, sig) == 0);
  const int status = wait_status(pid);
  const double took = std::chrono::duration<double>(Clock::now() - t0).count();
  INFO(slurp(log));
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == expected_rc);
  CHECK(took < kPrompt);
  CHECK(std::chrono::duration<double>(t0 - start).count() < 100);  // it was still improving
  const auto j = nlohmann::json::parse(slurp(json));
  CHECK(j["status"] == "stopped");
  CHECK(j["stats"]["stopped_at"] == "an interrupt");
  REQUIRE(j["cost"].is_number());
  CHECK(j["stats"]["optimal"] == false);
  CHECK(slurp(log).find("interrupted") != std::string::npos);
  const auto v = ltlmp::test::run_ltlmp("validate " + scene + " " + json.string());
  INFO(v.out);
  CHECK(v.rc == 0);
}

}  // namespace

TEST_CASE("SIGINT during an anytime search: exit 130 promptly, the best guide written and valid", "[cli][interrupt]") {
  interrupted_anytime(SIGINT, 130);
}

TEST_CASE("SIGTERM during an anytime search: exit 143, the best guide written", "[cli][interrupt]") {
  interrupted_anytime(SIGTERM, 143);
}

TEST_CASE("a second SIGINT ends the run at once", "[cli][interrupt]") {
  const fs::path dir = fs::path(LTLMP_BINARY_DIR) / "test-interrupt" / "twice";
  fs::create_directories(dir);
  // Dijkstra on the large scene: minutes of search, no guide to write.
  const pid_t pid = spawn({"task-plan", data("generated/aisle_n24_m48.yaml"), "--task", "deliver", "--search",
                           "dijkstra", "--json", (dir / "plan.json").string()},
                          dir / "log.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  REQUIRE(kill(pid, SIGINT) == 0);
  REQUIRE(kill(pid, SIGINT) == 0);
  const int status = wait_status(pid);
  INFO(slurp(dir / "log.txt"));
  // Either the second signal arrived before the first was acted on (killed
  // by SIGINT), or the run had already stopped (exit 130); never a hang.
  CHECK((WIFSIGNALED(status) ? WTERMSIG(status) == SIGINT : WEXITSTATUS(status) == 130));
}

TEST_CASE("unwritable outputs are refused before any search", "[cli]") {
  for (const char* opt : {"--json", "--html", "--dot"}) {
    const auto r = ltlmp::test::run_ltlmp("task-plan " + data("generated/aisle_n24_m48.yaml") +
                                          " --task deliver --search dijkstra " + opt + " /nonexistent/dir/out");
    INFO(r.out);
    CHECK(r.rc == 2);
    CHECK(r.out.find(std::string(opt) + " /nonexistent/dir/out: cannot write") != std::string::npos);
    CHECK(r.out.find("expanded") == std::string::npos);  // no search ran
  }
  const auto r = ltlmp::test::run_ltlmp("plan " + data("pr2_1.yaml") + " --task phi1 --json " + LTLMP_BINARY_DIR);
  CHECK(r.rc == 2);
  CHECK(r.out.find("it is a folder") != std::string::npos);
}

TEST_CASE("an output file killed mid-write is the old file or the whole new one", "[cli]") {
  const fs::path dir = fs::path(LTLMP_BINARY_DIR) / "test-interrupt" / "midwrite";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string scene = data("baxter.yaml");
  const fs::path plan = dir / "plan.json", page = dir / "page.html", reference = dir / "reference.html";
  REQUIRE(ltlmp::test::run_ltlmp("plan " + scene + " --task phi4 --seed 1 -q --json " + plan.string()).rc == 0);
  // The whole page once, and how long `view` takes to write it.
  const auto t0 = Clock::now();
  REQUIRE(ltlmp::test::run_ltlmp("view " + scene + " " + plan.string() + " -q -o " + reference.string()).rc == 0);
  const double full = std::chrono::duration<double>(Clock::now() - t0).count();
  const std::string whole = slurp(reference);
  REQUIRE(whole.size() > 100000);
  const std::string old = "the old page\n";
  int old_seen = 0, new_seen = 0;
  // One kill: after `delay` seconds; the page must be the old one or the
  // whole new one, never a part.
  const auto kill_after = [&](double delay) {
    std::ofstream(page, std::ios::binary) << old;
    const pid_t pid = spawn({"view", scene, plan.string(), "-q", "-o", page.string()}, dir / "log.txt");
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    kill(pid, SIGKILL);
    wait_status(pid);
    const std::string now = slurp(page);
    INFO("killed after " << delay << " s");
    CHECK((now == old || now == whole));
    (now == old ? old_seen : new_seen)++;
  };
  // Kills from the start to past the end of the reference run (fewer under
  // the sanitizers, where one view run takes about a second).
#ifdef LTLMP_SANITIZED
  constexpr int kKills = 8;
#else
  constexpr int kKills = 16;
#endif
  for (int k = 0; k < kKills; ++k) kill_after(full * 1.2 * k / (kKills - 1));
  // A loaded machine (CI runs tests side by side) can make the killed runs
  // slower than the reference: later kills until one has finished.
  for (double delay = full * 2; new_seen == 0 && delay < full * 40; delay *= 2) kill_after(delay);
  // Both outcomes happen.
  CHECK(old_seen > 0);
  CHECK(new_seen > 0);
}
