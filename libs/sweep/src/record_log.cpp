#include <ltlmp/sweep/record_log.hpp>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fmt/core.h>
#include <fstream>
#include <sstream>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

namespace ltlmp::sweep {
namespace {

std::string errno_text() { return std::strerror(errno); }

// The process holding a flock(2) on the open file `fd`, from /proc/locks
// ("1: FLOCK  ADVISORY  WRITE 4242 08:01:1234 0 EOF"); 0 when not found.
long flock_holder(int fd) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) return 0;
  const std::string want = fmt::format("{:02x}:{:02x}:{}", major(st.st_dev), minor(st.st_dev), st.st_ino);
  std::ifstream locks("/proc/locks");
  std::string line;
  while (std::getline(locks, line)) {
    std::istringstream in(line);
    std::string id, kind, mode, access, dev;
    long pid = 0;
    if (in >> id >> kind >> mode >> access >> pid >> dev && kind == "FLOCK" && dev == want) return pid;
  }
  return 0;
}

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
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0666);
  if (fd_ < 0) throw RecordError(fmt::format("cannot write '{}': {}", path.string(), errno_text()));
  // One writer per record file: two shards appending to one file would run
  // and record the same runs twice. The lock goes with the open file (a
  // killed writer's goes with it, kill -9 included).
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const bool busy = errno == EWOULDBLOCK;
    const std::string why = errno_text();
    const long pid = busy ? flock_holder(fd_) : 0;
    ::close(fd_);
    fd_ = -1;
    if (!busy) throw RecordError(fmt::format("cannot lock '{}': {}", path.string(), why));
    throw RecordError(fmt::format("'{}' is being written by another ltlmp ({}): one record file has one writer, "
                                  "or runs would be recorded twice; wait for it to finish or stop it",
                                  path.string(), pid > 0 ? fmt::format("pid {}", pid) : std::string("pid unknown")));
  }
  RecordFile f;
  try {
    f = read_records(path);
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    throw;
  }
  existing_ = std::move(f.records);
  torn_ = f.torn_bytes;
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
