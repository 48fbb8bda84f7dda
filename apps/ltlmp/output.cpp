#include "output.hpp"

#include <fmt/core.h>
#include <stdexcept>

#include <ltlmp/planner/output_file.hpp>

#include "command.hpp"

namespace ltlmp::cli {

void check_outputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  for (const auto& [option, path] : outputs) {
    if (path.empty()) continue;
    if (std::string why = planner::check_writable(path); !why.empty())
      throw BadInput(fmt::format("{} {}: cannot write: {}", option, path, why));
  }
}

void write_output(const std::string& path, std::string_view text) {
  try {
    planner::write_file_whole(path, text);
  } catch (const std::runtime_error& e) {
    throw BadInput(e.what());
  }
}

}  // namespace ltlmp::cli
