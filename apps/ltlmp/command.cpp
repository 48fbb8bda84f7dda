#include "command.hpp"

#include <fmt/core.h>

#include "registry.hpp"

namespace ltlmp::cli {

std::vector<CommandInfo>& registry() {
  static std::vector<CommandInfo> commands;
  return commands;
}

Registration::Registration(std::string name, std::string description, Setup setup) {
  registry().push_back({std::move(name), std::move(description), std::move(setup)});
}

void print_warnings(std::string_view command, const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) fmt::print(stderr, "ltlmp {}: warning: {}\n", command, w);
}

}  // namespace ltlmp::cli
