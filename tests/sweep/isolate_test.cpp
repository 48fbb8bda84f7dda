// Runs in processes of their own (isolate.hpp, `sweep run --isolate`): real
// faults, real allocations past the limit, real signals, each told apart;
// and a real run isolated gives the record it gives in-process.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <ltlmp/sweep/isolate.hpp>
#include <ltlmp/sweep/runner.hpp>
#include <ltlmp/sweep/sweep_file.hpp>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ltlmp::sweep::IsolationLimits;
using ltlmp::sweep::run_in_child;

// The address space this process has now, in MiB (a memory limit must lie
// above it: the child starts with all of it).
[[maybe_unused]] std::size_t address_space_mib() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmSize:", 0) == 0) return static_cast<std::size_t>(std::strtoull(line.c_str() + 7, nullptr, 10) >> 10);
  return 0;
}

// Touches every page, so that the memory is resident, not only reserved.
std::unique_ptr<char[]> touched(std::size_t bytes) {
  auto p = std::make_unique<char[]>(bytes);
  std::memset(p.get(), 1, bytes);
  return p;
}

}  // namespace

TEST_CASE("a run in its own process gives back its record and its peak memory", "[sweep][isolate]") {
  const auto c = run_in_child(
      [] {
        const auto big = touched(std::size_t{64} << 20);
        return json{{"status", "solved"}, {"first", static_cast<int>(big[12345])}};
      },
      {});
  REQUIRE(c.record);
  CHECK((*c.record)["status"] == "solved");
  CHECK((*c.record)["first"] == 1);
  CHECK(c.status.empty());
  CHECK(c.signal == 0);
  CHECK(c.peak_rss_mib >= 64);
}

TEST_CASE("a segfault, an abort and an exception are crashes, each with its cause", "[sweep][isolate]") {
  const auto segv = run_in_child(
      [] {
        volatile std::uintptr_t address = 16;  // in the unmapped first page; opaque, so the store is made
        *reinterpret_cast<volatile int*>(address) = 1;
        return json{{"status", "solved"}};
      },
      {});
  CHECK_FALSE(segv.record);
  CHECK(segv.status == "crashed");
#ifndef LTLMP_SANITIZED  // ASan reports the fault itself and exits 1
  CHECK(segv.signal == SIGSEGV);
  CHECK(ltlmp::sweep::signal_name(segv.signal) == "SIGSEGV");
#endif

  const auto abrt = run_in_child([]() -> json { std::abort(); }, {});
  CHECK(abrt.status == "crashed");
  CHECK(abrt.signal == SIGABRT);

  const auto thrown = run_in_child([]() -> json { throw std::logic_error("the product lost a node"); }, {});
  CHECK(thrown.status == "crashed");
  CHECK(thrown.signal == 0);
  CHECK(thrown.error == "the product lost a node");

  const auto rejected = run_in_child([]() -> json { throw ltlmp::sweep::Rejected("unknown object 'cup'"); }, {});
  CHECK(rejected.rejected);
  CHECK(rejected.error == "unknown object 'cup'");

  const auto exited = run_in_child([]() -> json { std::_Exit(3); }, {});
  CHECK(exited.status == "crashed");
  CHECK(exited.exit_code == 3);
}

#ifndef LTLMP_SANITIZED  // the sanitizers' shadow memory does not fit under RLIMIT_AS
TEST_CASE("a run that allocates past its memory limit is out of memory", "[sweep][isolate]") {
  IsolationLimits limits;
  limits.memory_mib = address_space_mib() + 128;
  const auto c = run_in_child(
      [] {
        std::vector<std::unique_ptr<char[]>> hold;
        for (int i = 0; i < 1024; ++i) hold.push_back(touched(std::size_t{16} << 20));  // 16 GiB, never reached
        return json{{"status", "solved"}};
      },
      limits);
  CHECK_FALSE(c.record);
  CHECK(c.status == "out_of_memory");
  CHECK(c.signal == 0);
  CHECK(c.peak_rss_mib >= 64);
  CHECK(c.peak_rss_mib <= static_cast<double>(limits.memory_mib));

  // The same body without a limit would have run: the parent's own limit is untouched.
  const auto after = run_in_child([] { return json{{"big", touched(std::size_t{256} << 20)[7] == 1}}; }, {});
  REQUIRE(after.record);
  CHECK((*after.record)["big"] == true);
}
#endif

TEST_CASE("a run past its CPU limit, or interrupted, is killed with the signal", "[sweep][isolate]") {
  IsolationLimits limits;
  limits.cpu_s = 1;
  const auto spin = run_in_child(
      [] {
        volatile std::uint64_t x = 0;
        for (;;) x = x + 1;
        return json{};
      },
      limits);
  CHECK(spin.status == "killed");
  CHECK(spin.signal == SIGXCPU);
  CHECK(spin.cpu_s >= 0.9);

  std::atomic<bool> cancel{false};
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    cancel = true;
  });
  const auto slept = run_in_child(
      [] {
        std::this_thread::sleep_for(std::chrono::seconds(60));
        return json{{"status", "solved"}};
      },
      {}, &cancel);
  stopper.join();
  CHECK(slept.status == "killed");
  CHECK(slept.signal == SIGTERM);
  CHECK(slept.wall_s < 30);
}

TEST_CASE("an isolated run gives the record an in-process run gives", "[sweep][isolate]") {
  const auto sw = ltlmp::sweep::load_sweep_file(fs::path(LTLMP_SOURCE_DIR) / "tests/sweep/data/kill.yaml");
  // The cabinet's HOLD segment has no path: it always spends its whole query
  // time. The others must never do, or the two runs' guides part ways: at
  // kill.yaml's 0.3 s a loaded sanitizer build timed one out in one run only.
  auto run = sw.runs.front();
  run.budget.query_time_s = 2.0;
  ltlmp::sweep::Runner runner;
  const json in = runner.run(sw, run);
  IsolationLimits limits;
  limits.cpu_s = 300;
  const json iso = runner.run_isolated(sw, run, limits);
  for (const char* k : {"id", "status", "valid", "formula", "steps", "cost", "provenance"}) CHECK(in[k] == iso[k]);
  CHECK(iso["isolated"] == json{{"cpu_s", 300.0}});
  CHECK(iso["cpu"].get<double>() > 0);
  CHECK(in["peak_rss_mib"].get<double>() > 0);
  CHECK(iso["peak_rss_mib"].get<double>() > 0);
  CHECK_FALSE(in.contains("isolated"));
}
