// write_file_whole() and check_writable() (output_file.hpp).
#include <ltlmp/planner/output_file.hpp>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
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

// A new temporary file beside `path` (mkstemp); -1 and errno on failure.
int make_temp(const fs::path& path, std::string& name) {
  name = folder_of(path) + "/." + path.filename().string() + ".tmp-XXXXXX";
  return mkstemp(name.data());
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
}

}  // namespace ltlmp::planner
