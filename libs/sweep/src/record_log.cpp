#include <ltlmp/sweep/record_log.hpp>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fmt/core.h>
#include <sys/stat.h>
#include <unistd.h>

namespace ltlmp::sweep {
namespace {

std::string errno_text() { return std::strerror(errno); }

}  // namespace

RecordFile read_records(const std::filesystem::path& path) {
  RecordFile out;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return out;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw RecordError(fmt::format("{}: cannot read: {}", path.string(), errno_text()));
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string why = errno_text();
      ::close(fd);
      throw RecordError(fmt::format("{}: cannot read: {}", path.string(), why));
    }
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  std::size_t begin = 0, line = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) {
      out.torn_bytes = text.size() - begin;
      break;
    }
    ++line;
    const std::string_view body(text.data() + begin, end - begin);
    nlohmann::json j = nlohmann::json::parse(body, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || !j.is_object())
      throw RecordError(fmt::format("{}:{}: not a JSON object (a record file holds one per line): '{}'",
                                    path.string(), line, std::string(body.substr(0, 80))));
    out.records.push_back(std::move(j));
    begin = end + 1;
    out.valid_bytes = begin;
  }
  return out;
}

RecordLog::RecordLog(const std::filesystem::path& path) : path_(path) {
  RecordFile f = read_records(path);
  existing_ = std::move(f.records);
  torn_ = f.torn_bytes;
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0666);
  if (fd_ < 0) throw RecordError(fmt::format("cannot write '{}': {}", path.string(), errno_text()));
  if (torn_ > 0 && (::ftruncate(fd_, static_cast<off_t>(f.valid_bytes)) != 0 || ::fsync(fd_) != 0)) {
    const std::string why = errno_text();
    ::close(fd_);
    fd_ = -1;
    throw RecordError(fmt::format("cannot cut the torn last line of '{}': {}", path.string(), why));
  }
}

RecordLog::~RecordLog() {
  if (fd_ >= 0) ::close(fd_);
}

void RecordLog::append(const nlohmann::json& record) {
  const std::string line = record.dump() + "\n";
  // O_APPEND: each write lands at the end; a short write (a full disk) is
  // continued, and a kill in between leaves a torn line the next open cuts.
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw RecordError(fmt::format("cannot write '{}': {}", path_.string(), errno_text()));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd_) != 0) throw RecordError(fmt::format("cannot sync '{}': {}", path_.string(), errno_text()));
}

}  // namespace ltlmp::sweep
