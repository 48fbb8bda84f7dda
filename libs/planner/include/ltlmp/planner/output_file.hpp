#pragma once
// Output files written whole or not at all (contracts §3): the text goes to
// a temporary file in the target's folder, which is then renamed over the
// target (rename(2) is atomic within a file system), so that a run that is
// interrupted or fails leaves the old file or none, never a truncated one.
#include <filesystem>
#include <string>
#include <string_view>

namespace ltlmp::planner {

// Throws std::runtime_error "cannot write 'PATH': REASON". A new file gets
// the permissions an ordinary create would (0666 less the umask), an
// existing one keeps its own.
void write_file_whole(const std::filesystem::path& path, std::string_view text);

// Empty when `path` can be written (its folder exists and takes a new file,
// and it is not a folder itself); else the reason, for checking every output
// before a long run. Creates nothing that outlives the call.
std::string check_writable(const std::filesystem::path& path);

}  // namespace ltlmp::planner
