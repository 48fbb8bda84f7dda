#pragma once
// What every fuzz target shares: the input as text, a file holding it for
// the readers that take a path (as the CLI's do), the source tree's data, and
// the oracle's way to fail. A target catches exactly the errors the CLI turns
// into exit 2 (a message naming the problem); anything else that escapes — an
// out_of_range, a YAML or JSON exception, a crash, a leak — is what the
// fuzzer reports, as the CLI would report it as "internal error".
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace ltlmp::fuzz {

inline std::string_view text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// The source tree (data/ and tests/ hold the robots, meshes and scenarios
// the inputs refer to); LTLMP_SOURCE_DIR overrides the one compiled in.
inline std::filesystem::path source_dir() {
  if (const char* env = std::getenv("LTLMP_SOURCE_DIR")) return env;
  return LTLMP_FUZZ_SOURCE_DIR;
}

// A scratch file per process and name, rewritten for each input: in /dev/shm
// when there is one, so that an hour of fuzzing does not wear a disk. The
// folder goes when the process exits normally (libFuzzer's time limit, a
// replay); a crashed process leaves it for the crash's reproduction.
inline std::filesystem::path as_file(std::string_view bytes, const std::string& name) {
  struct Scratch {
    std::filesystem::path dir;
    Scratch() {
      dir = std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
      dir /= "ltlmp-fuzz-" + std::to_string(::getpid());
      std::filesystem::create_directories(dir);
    }
    ~Scratch() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;
  };
  static const Scratch scratch;
  const auto path = scratch.dir / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

// An oracle found a wrong answer (not merely a refused input): abort, so
// that libFuzzer keeps the input as a crash.
[[noreturn]] inline void wrong(const std::string& what) {
  std::fprintf(stderr, "ltlmp fuzz oracle: %s\n", what.c_str());
  std::abort();
}

}  // namespace ltlmp::fuzz
