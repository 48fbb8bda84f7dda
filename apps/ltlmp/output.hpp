#pragma once
// The output files of a subcommand (--json, --html, --dot, view -o):
// checked before the run, so that an unwritable path is exit 2 before any
// search, and written whole or not at all (planner/output_file.hpp).
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ltlmp::cli {

// (option, path) pairs; empty paths are skipped. Throws BadInput
// "--json out/plan.json: cannot write: No such file or directory".
void check_outputs(const std::vector<std::pair<std::string, std::string>>& outputs);

// Throws BadInput "cannot write 'PATH': REASON".
void write_output(const std::string& path, std::string_view text);

}  // namespace ltlmp::cli
