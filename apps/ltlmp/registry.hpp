#pragma once
#include <string>
#include <vector>

#include "command.hpp"

namespace ltlmp::cli {

struct CommandInfo {
  std::string name;
  std::string description;
  Setup setup;
};

std::vector<CommandInfo>& registry();

}  // namespace ltlmp::cli
