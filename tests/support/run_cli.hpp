#pragma once
// Runs the built `ltlmp` executable (LTLMP_EXE, defined by the test's
// CMakeLists) through the shell and returns its exit code and its stdout and
// stderr together. For tests of the command line.
#include <array>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <sys/wait.h>

namespace ltlmp::test {

struct CliRun {
  int rc = -1;        // exit status, -1 when killed by a signal
  std::string out;    // stdout and stderr (run_ltlmp_split: stdout only)
  std::string err;    // run_ltlmp_split: stderr
};

// `args` is appended to the executable's path as shell words.
inline CliRun run_ltlmp(const std::string& args) {
  if (!std::filesystem::exists(LTLMP_EXE))
    throw std::runtime_error(std::string("the ltlmp executable is not built: ") + LTLMP_EXE);
  const std::string cmd = std::string(LTLMP_EXE) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run " + cmd);
  CliRun r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), p)) r.out += buf.data();
  const int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// The same with stdout and stderr apart (stderr goes through the file
// `err_file`, removed afterwards).
inline CliRun run_ltlmp_split(const std::string& args, const std::filesystem::path& err_file) {
  if (!std::filesystem::exists(LTLMP_EXE))
    throw std::runtime_error(std::string("the ltlmp executable is not built: ") + LTLMP_EXE);
  const std::string cmd = std::string(LTLMP_EXE) + " " + args + " 2>" + err_file.string();
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run " + cmd);
  CliRun r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), p)) r.out += buf.data();
  const int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (FILE* e = std::fopen(err_file.c_str(), "r")) {
    while (std::fgets(buf.data(), static_cast<int>(buf.size()), e)) r.err += buf.data();
    std::fclose(e);
  }
  std::filesystem::remove(err_file);
  return r;
}

}  // namespace ltlmp::test
