#include "cdp.hpp"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <poll.h>
#include <stdexcept>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace ltlmp::test {

namespace {

std::string base64_decode(const std::string& in) {
  static const std::string chars = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  unsigned value = 0;
  int bits = -8;
  for (char c : in) {
    const auto p = chars.find(c);
    if (p == std::string::npos) continue;  // '=' and line breaks
    value = (value << 6) | static_cast<unsigned>(p);
    bits += 6;
    if (bits >= 0) {
      out.push_back(static_cast<char>((value >> bits) & 0xffu));
      bits -= 8;
    }
  }
  return out;
}

}  // namespace

std::optional<std::string> find_chromium() {
  if (const char* env = std::getenv("LTLMP_CHROMIUM"); env && *env) return std::string(env);
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::string p = path;
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    std::size_t from = 0;
    while (from <= p.size()) {
      const auto to = p.find(':', from);
      const std::string dir = p.substr(from, to == std::string::npos ? std::string::npos : to - from);
      const auto exe = std::filesystem::path(dir.empty() ? "." : dir) / name;
      if (::access(exe.c_str(), X_OK) == 0) return exe.string();
      if (to == std::string::npos) break;
      from = to + 1;
    }
  }
  return std::nullopt;
}

Chromium::Chromium(const std::string& exe, const std::filesystem::path& profile, const std::filesystem::path& log,
                   int width, int height) {
  int in[2], out[2];  // in: we write, chromium reads (its fd 3); out: the reverse (its fd 4)
  if (::pipe(in) != 0 || ::pipe(out) != 0) throw std::runtime_error("pipe: " + std::string(std::strerror(errno)));
  std::vector<std::string> args{exe,
                                "--headless",
                                "--no-sandbox",
                                "--use-angle=swiftshader",
                                "--enable-unsafe-swiftshader",
                                "--remote-debugging-pipe",
                                "--disable-dev-shm-usage",  // containers often have a tiny /dev/shm
                                "--no-first-run",
                                "--no-default-browser-check",
                                "--disable-extensions",
                                "--disable-background-networking",
                                "--mute-audio",
                                "--hide-scrollbars",
                                "--user-data-dir=" + profile.string(),
                                "--window-size=" + std::to_string(width) + "," + std::to_string(height),
                                "about:blank"};
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork: " + std::string(std::strerror(errno)));
  if (pid_ == 0) {
    // Out of the way of 3 and 4 first, then into place.
    const int r = ::fcntl(in[0], F_DUPFD, 10), w = ::fcntl(out[1], F_DUPFD, 10);
    ::dup2(r, 3);
    ::dup2(w, 4);
    const int logfd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (logfd >= 0) {
      ::dup2(logfd, 1);
      ::dup2(logfd, 2);
    }
    for (int fd = 5; fd < 1024; ++fd) ::close(fd);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(in[0]);
  ::close(out[1]);
  to_ = in[1];
  from_ = out[0];
}

Chromium::~Chromium() {
  if (pid_ > 0) {
    try {
      call("Browser.close", nlohmann::json::object(), {}, 5);
    } catch (...) {  // closing is best effort; the kill below ends it anyway
    }
    for (int i = 0; i < 50; ++i) {
      if (::waitpid(pid_, nullptr, WNOHANG) == pid_) {
        pid_ = -1;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  if (to_ >= 0) ::close(to_);
  if (from_ >= 0) ::close(from_);
}

nlohmann::json Chromium::call(const std::string& method, const nlohmann::json& params, const std::string& session,
                              double timeout_s) {
  const int id = ++next_id_;
  nlohmann::json msg{{"id", id}, {"method", method}, {"params", params}};
  if (!session.empty()) msg["sessionId"] = session;
  std::string text = msg.dump();
  text.push_back('\0');
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(to_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("chromium: cannot send " + method + " (did it start? see its log)");
    done += static_cast<std::size_t>(n);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    for (auto end = buffer_.find('\0'); end != std::string::npos; end = buffer_.find('\0')) {
      auto reply = nlohmann::json::parse(buffer_.substr(0, end));
      buffer_.erase(0, end + 1);
      if (reply.contains("id") && reply["id"] == id) {
        if (reply.contains("error")) throw std::runtime_error("chromium: " + method + ": " + reply["error"].dump());
        return reply.value("result", nlohmann::json::object());
      }
      events_.push_back(std::move(reply));
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) throw std::runtime_error("chromium: no answer to " + method + " in time");
    pollfd p{from_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    char buf[1 << 16];
    const ssize_t n = ::read(from_, buf, sizeof buf);
    if (n <= 0) throw std::runtime_error("chromium: the browser went away during " + method);
    buffer_.append(buf, static_cast<std::size_t>(n));
  }
}

Tab::Tab(Chromium& browser, int width, int height) : browser_(browser) {
  const auto target = browser_.call("Target.createTarget", {{"url", "about:blank"}})["targetId"];
  session_ = browser_.call("Target.attachToTarget", {{"targetId", target}, {"flatten", true}})["sessionId"];
  for (const char* domain : {"Runtime.enable", "Page.enable", "Log.enable"}) browser_.call(domain, {}, session_);
  browser_.call("Emulation.setDeviceMetricsOverride",
                {{"width", width}, {"height", height}, {"deviceScaleFactor", 1}, {"mobile", false}}, session_);
}

void Tab::open(const std::string& url, double timeout_s) {
  browser_.call("Page.navigate", {{"url", url}}, session_, timeout_s);
}

nlohmann::json Tab::eval(const std::string& expression, double timeout_s) {
  const auto r = browser_.call("Runtime.evaluate",
                               {{"expression", expression}, {"returnByValue", true}, {"awaitPromise", true}}, session_,
                               timeout_s);
  if (r.contains("exceptionDetails")) {
    const auto& d = r["exceptionDetails"];
    std::string what = d.value("text", "exception");
    if (d.contains("exception") && d["exception"].contains("description"))
      what += ": " + d["exception"]["description"].get<std::string>();
    throw std::runtime_error("page: " + expression + ": " + what);
  }
  return r["result"].value("value", nlohmann::json());
}

void Tab::wait_for(const std::string& condition, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    try {
      if (eval("!!(" + condition + ")", timeout_s).get<bool>()) return;
    } catch (const std::runtime_error&) {  // the page may not exist yet
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  throw std::runtime_error("page: timed out waiting for " + condition);
}

void Tab::mouse(const std::string& type, double x, double y) {
  nlohmann::json params{{"type", type}, {"x", x}, {"y", y}};
  if (type != "mouseMoved") {
    params["button"] = "left";
    params["clickCount"] = 1;
  }
  browser_.call("Input.dispatchMouseEvent", params, session_);
}

void Tab::screenshot(const std::filesystem::path& png) {
  const auto r = browser_.call("Page.captureScreenshot", {{"format", "png"}}, session_);
  std::ofstream out(png, std::ios::binary);
  out << base64_decode(r["data"].get<std::string>());
  if (!out) throw std::runtime_error("cannot write " + png.string());
}

std::vector<std::string> Tab::errors() const {
  std::vector<std::string> out;
  for (const auto& e : browser_.events()) {
    if (e.value("sessionId", "") != session_ || !e.contains("method")) continue;
    const std::string m = e["method"];
    const auto& p = e["params"];
    if (m == "Runtime.exceptionThrown") {
      out.push_back("exception: " + p["exceptionDetails"].dump());
    } else if (m == "Runtime.consoleAPICalled") {
      const std::string type = p.value("type", "");
      if (type == "error" || type == "assert") out.push_back("console." + type + ": " + p["args"].dump());
    } else if (m == "Log.entryAdded") {
      if (p["entry"].value("level", "") == "error") out.push_back("log: " + p["entry"].value("text", ""));
    }
  }
  return out;
}

}  // namespace ltlmp::test
