#include <ltlmp/sweep/isolate.hpp>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <new>
#include <poll.h>
#include <string>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <system_error>
#include <unistd.h>

namespace ltlmp::sweep {
namespace {

// The child's report, through the pipe: any number of 'M' (an allocation
// failed: the new handler says so before the failure unwinds, so that an
// abort afterwards is still told as out of memory), then one of
//   R<the record as JSON>   the body returned
//   E<message>              the body threw Rejected
//   X<message>              the body threw anything else
//   M                       the body let std::bad_alloc out
int g_report_fd = -1;
std::atomic<bool> g_reported_oom{false};

void on_no_memory() {
  if (!g_reported_oom.exchange(true)) {
    const char m = 'M';
    [[maybe_unused]] const auto n = ::write(g_report_fd, &m, 1);
  }
  throw std::bad_alloc();
}

void write_all(int fd, const std::string& s) {
  std::size_t off = 0;
  while (off < s.size()) {
    const ssize_t n = ::write(fd, s.data() + off, s.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the parent is gone: nobody to tell
    off += static_cast<std::size_t>(n);
  }
}

[[noreturn]] void child(const std::function<nlohmann::json()>& body, const IsolationLimits& limits, int fd,
                        pid_t parent) {
  // Die with the parent (a shard driver killed with SIGKILL must not leave
  // its run going on); it may already have died before the prctl.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(120);
  if (limits.memory_mib > 0) {
    const rlim_t bytes = static_cast<rlim_t>(limits.memory_mib) << 20;
    const rlimit r{bytes, bytes};
    ::setrlimit(RLIMIT_AS, &r);
  }
  if (limits.cpu_s > 0) {
    const auto soft = static_cast<rlim_t>(std::ceil(limits.cpu_s));
    const rlimit r{soft, soft + 5};
    ::setrlimit(RLIMIT_CPU, &r);
  }
  // SIGTERM and SIGINT end the child: the parent, told the same, keeps no
  // record of an interrupted run, and one sent to the child alone is a kill
  // to record as such (not a cooperative stop that looks like a finished run).
  // Faults end it with their signal too, whatever handler the parent has
  // (a test framework's, a crash reporter's): that signal is the cause.
  for (int sig : {SIGTERM, SIGINT, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGTRAP, SIGSYS, SIGXCPU})
    std::signal(sig, SIG_DFL);
  g_report_fd = fd;
  std::set_new_handler(on_no_memory);
  std::string out;
  try {
    out = "R" + body().dump();
  } catch (const Rejected& e) {
    out = std::string("E") + e.what();
  } catch (const std::bad_alloc&) {
    out = "M";
  } catch (const std::exception& e) {
    out = std::string("X") + e.what();
  } catch (...) {
    out = "X(an exception that is not a std::exception)";
  }
  write_all(fd, out);
  // No exit handlers, no flushing of stdio buffers the parent also holds.
  ::_exit(0);
}

double seconds(const timeval& t) { return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6; }

}  // namespace

std::string signal_name(int sig) {
  if (const char* a = ::sigabbrev_np(sig)) return std::string("SIG") + a;
  return "SIG" + std::to_string(sig);
}

ChildResult run_in_child(const std::function<nlohmann::json()>& body, const IsolationLimits& limits,
                         const std::atomic<bool>* cancel) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::system_error(errno, std::generic_category(), "pipe");
  // Output buffered now would be written by both processes.
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int e = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::system_error(e, std::generic_category(), "fork");
  }
  if (pid == 0) {
    ::close(fds[0]);
    child(body, limits, fds[1], parent);
  }
  ::close(fds[1]);
  std::string report;
  bool forwarded = false;
  char buf[65536];
  for (;;) {
    if (cancel != nullptr && cancel->load() && !forwarded) {
      ::kill(pid, SIGTERM);  // the interrupted run is not recorded: no need to let it finish
      forwarded = true;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int r = ::poll(&p, 1, 100);
    if (r < 0 && errno != EINTR) break;
    if (r <= 0) continue;
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n > 0) {
      report.append(buf, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;  // end of file: the child exited or died
    }
  }
  ::close(fds[0]);
  int status = 0;
  rusage ru{};
  while (::wait4(pid, &status, 0, &ru) < 0)
    if (errno != EINTR) throw std::system_error(errno, std::generic_category(), "wait4");

  ChildResult out;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.peak_rss_mib = static_cast<double>(ru.ru_maxrss) / 1024.0;  // KiB on Linux
  out.cpu_s = seconds(ru.ru_utime) + seconds(ru.ru_stime);
  if (WIFSIGNALED(status)) out.signal = WTERMSIG(status);
  if (WIFEXITED(status)) out.exit_code = WEXITSTATUS(status);
  std::size_t i = 0;
  bool oom = false;
  while (i < report.size() && report[i] == 'M') {
    oom = true;
    ++i;
  }
  const char kind = i < report.size() ? report[i] : '\0';
  const std::string text = i < report.size() ? report.substr(i + 1) : std::string();
  if (kind == 'R' && out.signal == 0) {
    try {
      out.record = nlohmann::json::parse(text);
      return out;
    } catch (const nlohmann::json::exception&) {
      out.error = "the run's record came back unreadable";
    }
  }
  if (kind == 'E') {
    out.rejected = true;
    out.error = text;
    return out;
  }
  if (kind == 'X') out.error = text;
  if (oom) {
    out.status = "out_of_memory";
  } else if (out.signal == SIGSEGV || out.signal == SIGBUS || out.signal == SIGFPE || out.signal == SIGILL ||
             out.signal == SIGABRT || out.signal == SIGTRAP || out.signal == SIGSYS) {
    out.status = "crashed";
  } else if (out.signal != 0) {
    out.status = "killed";
  } else {
    out.status = "crashed";  // an exception, or an exit without a record
    if (out.error.empty()) out.error = "exited with status " + std::to_string(out.exit_code) + " and no record";
  }
  return out;
}

bool reset_peak_rss() {
  std::ofstream f("/proc/self/clear_refs");
  if (!f) return false;
  f << "5";
  f.flush();
  return static_cast<bool>(f);
}

double peak_rss_mib() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::strtod(line.c_str() + 6, nullptr) / 1024.0;
  rusage ru{};
  ::getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_maxrss) / 1024.0;
}

}  // namespace ltlmp::sweep
