// ltlmp: plans robot manipulation for tasks written in LTL. This file only
// dispatches to the registered subcommands and maps failures to exit codes.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <fmt/core.h>
#include <map>

#include "command.hpp"
#include "registry.hpp"

int main(int argc, char** argv) {
  using namespace ltlmp::cli;
  CLI::App app{"ltlmp: robot manipulation planning under linear temporal logic"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "ltlmp 0.1.0");

  auto& commands = registry();
  std::sort(commands.begin(), commands.end(),
            [](const CommandInfo& a, const CommandInfo& b) { return a.name < b.name; });
  std::map<const CLI::App*, std::pair<std::string, Runner>> runners;
  for (auto& c : commands) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    runners[sub] = {c.name, c.setup(*sub)};
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; usage errors are bad input (exit 2).
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitBadInput;
  }

  for (CLI::App* sub : app.get_subcommands()) {
    auto it = runners.find(sub);
    if (it == runners.end()) continue;
    const std::string& name = it->second.first;
    try {
      return it->second.second();
    } catch (const BadInput& e) {
      fmt::print(stderr, "ltlmp {}: {}\n", name, e.what());
      return kExitBadInput;
    } catch (const std::exception& e) {
      fmt::print(stderr, "ltlmp {}: internal error: {}\n", name, e.what());
      return 3;
    }
  }
  return kExitBadInput;
}
