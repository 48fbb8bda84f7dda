#pragma once
// A shard's record file: JSON lines, one object per finished run, each
// appended with one write(2) and made durable with fsync(2) before the next
// run starts, so that a shard killed at any moment loses at most the run in
// progress. The only damage a kill can do is a torn last line (a write cut
// short: no newline at the end); opening the file for appending cuts it off
// and says so. A complete line that is not a JSON object is not a kill's
// doing and is refused (RecordError), as is a file that cannot be read.
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ltlmp::sweep {

struct RecordError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RecordFile {
  std::vector<nlohmann::json> records;  // in file order
  std::size_t valid_bytes = 0;          // up to the end of the last complete line
  std::size_t torn_bytes = 0;           // after it: a torn last line (0: none)
};

// Reads every complete line of `path` (an absent file reads as empty).
RecordFile read_records(const std::filesystem::path& path);

class RecordLog {
 public:
  // Creates `path` (and nothing above it) or opens it for appending, locked
  // (flock) while this log lives: a second writer of the same file is a
  // RecordError naming the first one's pid. A torn last line is truncated
  // away (torn_bytes() says how much).
  explicit RecordLog(const std::filesystem::path& path);
  ~RecordLog();
  RecordLog(const RecordLog&) = delete;
  RecordLog& operator=(const RecordLog&) = delete;

  // The records already there when the log was opened.
  [[nodiscard]] const std::vector<nlohmann::json>& existing() const { return existing_; }
  [[nodiscard]] std::size_t torn_bytes() const { return torn_; }

  // One line, written whole and fsync'd before this returns.
  void append(const nlohmann::json& record);

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::vector<nlohmann::json> existing_;
  std::size_t torn_ = 0;
};

}  // namespace ltlmp::sweep
