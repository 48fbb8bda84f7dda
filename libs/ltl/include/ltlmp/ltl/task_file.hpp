#pragma once
// Task files (data/tasks/*.ltl): lines starting with '#' are comments, the
// other lines are joined with spaces into one formula.
#include <filesystem>
#include <optional>
#include <string>

namespace ltlmp::ltl {

struct TaskFile {
  std::optional<std::string> formula;  // the formula text, not yet parsed
  std::string error;                   // "cannot read ..." / "... holds no formula"
  explicit operator bool() const noexcept { return formula.has_value(); }
};

TaskFile read_task_file(const std::filesystem::path& path);

}  // namespace ltlmp::ltl
