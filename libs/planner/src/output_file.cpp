// write_file_whole() and check_writable() (output_file.hpp).
#include <ltlmp/planner/output_file.hpp>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <signal.h>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace ltlmp::planner {
namespace {

namespace fs = std::filesystem;

std::string folder_of(const fs::path& path) {
  const fs::path dir = path.parent_path();
  return dir.empty() ? std::string(".") : dir.string();
}

// The temporaries of `path` are ".NAME.tmp-PID-XXXXXX": the writer's pid in
// the name tells a live writer's from a killed one's (remove_stale_temps).
std::string temp_prefix(const fs::path& path) { return "." + path.filename().string() + ".tmp-"; }

// A new temporary file beside `path` (mkstemp); -1 and errno on failure.
int make_temp(const fs::path& path, std::string& name) {
  name = folder_of(path) + "/" + temp_prefix(path) + std::to_string(::getpid()) + "-XXXXXX";
  return mkstemp(name.data());
}

// A writer killed between writing its temporary and renaming it (kill -9,
// a power cut) leaves the temporary behind; the next write of the same
// target removes those whose writer is gone: another process's pid that no
// longer runs, or a name from before pids were in it (".tmp-XXXXXX") older
// than an hour. A live writer's (another process writing the same target
// now, or this one's other threads) is left alone.
void remove_stale_temps(const fs::path& path) {
  std::error_code ec;
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  const std::string prefix = temp_prefix(path);
  const pid_t self = ::getpid();
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const auto dash = rest.find('-');
    bool stale = false;
    if (dash != std::string::npos && dash > 0 && rest.find_first_not_of("0123456789") == dash) {
      const long pid = std::strtol(rest.substr(0, dash).c_str(), nullptr, 10);
      stale = pid > 0 && pid != self && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
    } else {
      const auto age = fs::file_time_type::clock::now() - fs::last_write_time(it->path(), ec);
      stale = !ec && age > std::chrono::hours(1);
    }
    if (stale) fs::remove(it->path(), ec);
  }
}

mode_t new_file_mode() {
  const mode_t mask = umask(0);
  umask(mask);
  return static_cast<mode_t>(0666 & ~mask);
}

std::string reason(int err) { return std::strerror(err); }

}  // namespace

std::string check_writable(const fs::path& path) {
  std::error_code ec;
  if (path.empty()) return "no file name";
  if (fs::is_directory(path, ec)) return "it is a folder";
  std::string tmp;
  const int fd = make_temp(path, tmp);
  if (fd < 0) return reason(errno);
  ::close(fd);
  ::unlink(tmp.c_str());
  return {};
}

void write_file_whole(const fs::path& path, std::string_view text) {
  auto fail = [&](const std::string& why) {
    throw std::runtime_error("cannot write '" + path.string() + "': " + why);
  };
  std::error_code ec;
  if (fs::is_directory(path, ec)) fail("it is a folder");
  std::string tmp;
  const int fd = make_temp(path, tmp);
  if (fd < 0) fail(reason(errno));
  auto abandon = [&](int err) {
    ::close(fd);
    ::unlink(tmp.c_str());
    fail(reason(err));
  };
  struct stat st {};
  const mode_t mode = ::stat(path.c_str(), &st) == 0 ? static_cast<mode_t>(st.st_mode & 07777) : new_file_mode();
  if (::fchmod(fd, mode) != 0) abandon(errno);
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      abandon(errno);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) abandon(errno);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail(reason(err));
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail(reason(err));
  }
  remove_stale_temps(path);
}

}  // namespace ltlmp::planner
