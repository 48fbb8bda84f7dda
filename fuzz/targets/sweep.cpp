// Sweep files (docs/benchmarking.md) as `ltlmp sweep list|run` read them:
// parsed, every axis checked, every scene loaded and its tasks translated,
// runs expanded, then sharded. The input is read as bench/sweep/fuzz.yaml of
// a scratch tree whose data/ is the source tree's, so that the shipped
// sweep files' `scenario_dir: ../../data/scenarios` resolves as it does for
// them. Oracle: the shards of 1/3, 2/3 and 3/3 partition the runs.
#include <ltlmp/sweep/sweep_file.hpp>

#include <system_error>

#include "common.hpp"

using namespace ltlmp;

namespace {
std::filesystem::path input_file() {
  static const auto file = [] {
    const auto any = fuzz::as_file("", "probe");
    const auto tree = any.parent_path() / "tree";
    std::filesystem::create_directories(tree / "bench/sweep");
    std::error_code ec;
    std::filesystem::create_directory_symlink(fuzz::source_dir() / "data", tree / "data", ec);
    return tree / "bench/sweep/fuzz.yaml";
  }();
  return file;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = input_file();
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const sweep::Sweep s = sweep::load_sweep_file(file);
    std::size_t total = 0;
    for (std::size_t i = 1; i <= 3; ++i) total += sweep::shard_runs(s, sweep::Shard{i, 3}).size();
    if (total != s.runs.size()) fuzz::wrong("the shards of a sweep do not partition its runs");
  } catch (const sweep::SweepError&) {
  }
  return 0;
}
