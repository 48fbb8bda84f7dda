// planner::write_file_whole (output files whole or not at all) and
// check_writable.
#include <catch2/catch.hpp>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <ltlmp/planner/output_file.hpp>

#include "scratch.hpp"

namespace {

namespace fs = std::filesystem;

fs::path output_scratch(const std::string& name) { return ltlmp::test::scratch_dir("test-output-file", name); }

}  // namespace

TEST_CASE("write_file_whole writes, replaces, and keeps or sets permissions", "[planner][output]") {
  const fs::path d = output_scratch("basic");
  const fs::path f = d / "out.json";
  ltlmp::planner::write_file_whole(f, "first\n");
  CHECK(ltlmp::test::slurp(f) == "first\n");
  const mode_t mask = umask(022);
  ltlmp::planner::write_file_whole(d / "new.txt", "x");
  CHECK((fs::status(d / "new.txt").permissions() & fs::perms::all) ==
        (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read));
  umask(mask);
  fs::permissions(f, fs::perms::owner_read | fs::perms::owner_write);
  ltlmp::planner::write_file_whole(f, "second\n");
  CHECK(ltlmp::test::slurp(f) == "second\n");
  CHECK((fs::status(f).permissions() & fs::perms::all) == (fs::perms::owner_read | fs::perms::owner_write));
  ltlmp::planner::write_file_whole(f, "");
  CHECK(ltlmp::test::slurp(f).empty());
  // Nothing but the two files is left in the folder.
  CHECK(std::distance(fs::directory_iterator(d), fs::directory_iterator()) == 2);
}

TEST_CASE("write_file_whole and check_writable name what is wrong", "[planner][output]") {
  const fs::path d = output_scratch("errors");
  CHECK(ltlmp::planner::check_writable(d / "ok.json").empty());
  CHECK_FALSE(fs::exists(d / "ok.json"));
  CHECK(ltlmp::planner::check_writable(d / "missing" / "x.json") == "No such file or directory");
  CHECK(ltlmp::planner::check_writable(d) == "it is a folder");
  CHECK_THROWS_WITH(ltlmp::planner::write_file_whole(d / "missing" / "x.json", "x"),
                    Catch::Contains("cannot write '") && Catch::Contains("No such file or directory"));
  CHECK_THROWS_WITH(ltlmp::planner::write_file_whole(d, "x"), Catch::Contains("it is a folder"));
}

TEST_CASE("a writer killed at any moment leaves the old file or the whole new one", "[planner][output]") {
  const fs::path d = output_scratch("killed");
  const fs::path f = d / "big.bin";
  const std::string old = "old contents\n";
  // Large enough that writing it takes a while (tens of milliseconds).
  std::string whole(48u << 20, 'x');
  for (std::size_t i = 0; i < whole.size(); i += 4096) whole[i] = static_cast<char>('a' + (i / 4096) % 26);
  // How long one whole write takes here (fsync included); kills spread from
  // the start to past the end.
  const auto t0 = std::chrono::steady_clock::now();
  ltlmp::planner::write_file_whole(d / "timing.bin", whole);
  const double full = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fs::remove(d / "timing.bin");
  int old_seen = 0, new_seen = 0;
  const auto kill_after = [&](double seconds) {
    const auto delay = std::chrono::duration<double>(seconds);
    { std::ofstream(f, std::ios::binary) << old; }
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      try {
        ltlmp::planner::write_file_whole(f, whole);
      } catch (...) {
        _exit(1);
      }
      _exit(0);
    }
    std::this_thread::sleep_for(delay);
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    const std::string now = ltlmp::test::slurp(f);
    INFO("killed after " << delay.count() << " s of a " << full << " s write");
    CHECK((now == old || now == whole));
    (now == old ? old_seen : new_seen)++;
    for (const auto& e : fs::directory_iterator(d))
      if (e.path() != f) fs::remove(e.path());  // a killed writer's temporary file
  };
  for (int k = 0; k < 12; ++k) kill_after(full * 1.5 * k / 11.0 + (k == 11 ? 0.2 : 0.0));
  // On a loaded machine a killed writer can be slower than the timing run:
  // later kills until one has finished.
  for (double s = full * 3 + 0.2; new_seen == 0 && s < full * 60 + 10; s *= 2) kill_after(s);
  CHECK(old_seen > 0);
  CHECK(new_seen > 0);
}

TEST_CASE("a killed writer's temporary is removed by the next write of the same target", "[planner][output]") {
  const fs::path d = output_scratch("stale");
  const fs::path f = d / "plan.json";
  // A pid that ran and is gone: a child that has exited and been reaped.
  const pid_t dead = fork();
  REQUIRE(dead >= 0);
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  const fs::path stale = d / (".plan.json.tmp-" + std::to_string(dead) + "-AbC123");
  const fs::path live = d / (".plan.json.tmp-" + std::to_string(getppid()) + "-XyZ789");  // a running process's
  const fs::path other = d / (".other.json.tmp-" + std::to_string(dead) + "-QwE456");    // another target's
  for (const auto& p : {stale, live, other}) std::ofstream(p) << "a whole temporary\n";
  ltlmp::planner::write_file_whole(f, "new\n");
  CHECK(ltlmp::test::slurp(f) == "new\n");
  CHECK_FALSE(fs::exists(stale));
  CHECK(fs::exists(live));
  CHECK(fs::exists(other));
  // The write leaves no temporary of its own.
  std::size_t temps = 0;
  for (const auto& e : fs::directory_iterator(d))
    temps += e.path().filename().string().rfind(".plan.json.tmp-", 0) == 0;
  CHECK(temps == 1);  // the live writer's
}
