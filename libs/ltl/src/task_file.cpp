#include <ltlmp/ltl/task_file.hpp>

#include <ltlmp/detail/read_file.hpp>

#include <fstream>
#include <sstream>

namespace ltlmp::ltl {

TaskFile task_text(std::string_view text, std::string_view source) {
  TaskFile r;
  std::string joined;
  while (!text.empty()) {
    const auto end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos || line[first] == '#') continue;
    if (!joined.empty()) joined += ' ';
    joined += line;
  }
  if (joined.empty()) {
    r.error = "formula file '" + std::string(source) + "' holds no formula";
    return r;
  }
  r.formula = std::move(joined);
  return r;
}

TaskFile read_task_file(const std::filesystem::path& path) {
  return ltlmp::detail::parse_file<TaskFile>(
      path, "formula file", [](const std::string& text, const std::string& source) { return task_text(text, source); });
}

}  // namespace ltlmp::ltl
