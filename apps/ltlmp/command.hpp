#pragma once
// Subcommand registry of the ltlmp executable. A cmd_*.cpp file defines
//
//   static ltlmp::cli::Registration reg{"name", "one-line help", setup};
//
// where setup(CLI::App&) adds the subcommand's options and returns the
// function that runs it. Exit codes (contracts §3): 0 success, 1 infeasible /
// no plan within the limits, 2 bad input.

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace CLI { class App; }

namespace ltlmp::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitNoPlan = 1;
inline constexpr int kExitBadInput = 2;

// Thrown by a subcommand for bad user input; main prints "ltlmp NAME: what"
// on one line and exits 2. Never escapes as a stack trace.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Prints what was read leniently (motion::World::warnings: the robot
// description's names its URDF lacks, ...) on stderr, one line each:
// "ltlmp COMMAND: warning: ...". The command then goes on.
void print_warnings(std::string_view command, const std::vector<std::string>& warnings);

using Runner = std::function<int()>;
using Setup = std::function<Runner(CLI::App&)>;

struct Registration {
  Registration(std::string name, std::string description, Setup setup);
};

}  // namespace ltlmp::cli
