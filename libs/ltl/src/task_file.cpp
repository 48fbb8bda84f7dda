#include <ltlmp/ltl/task_file.hpp>

#include <fstream>

namespace ltlmp::ltl {

TaskFile read_task_file(const std::filesystem::path& path) {
  TaskFile r;
  std::ifstream in(path);
  if (!in) {
    r.error = "cannot read formula file '" + path.string() + "'";
    return r;
  }
  std::string line, text;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    if (!text.empty()) text += ' ';
    text += line;
  }
  if (text.empty()) {
    r.error = "formula file '" + path.string() + "' holds no formula";
    return r;
  }
  r.formula = std::move(text);
  return r;
}

}  // namespace ltlmp::ltl
