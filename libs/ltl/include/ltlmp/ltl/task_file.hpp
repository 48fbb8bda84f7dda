#pragma once
// Task files (data/tasks/*.ltl): lines starting with '#' are comments, the
// other lines are joined with spaces into one formula.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace ltlmp::ltl {

struct TaskFile {
  std::optional<std::string> formula;  // the formula text, not yet parsed
  std::string error;                   // "cannot read ..." / "... holds no formula"
  explicit operator bool() const noexcept { return formula.has_value(); }
};

TaskFile read_task_file(const std::filesystem::path& path);
// The same for a task file's text; `source` names it in the error.
TaskFile task_text(std::string_view text, std::string_view source);

}  // namespace ltlmp::ltl
