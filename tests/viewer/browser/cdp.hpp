#pragma once
// A headless chromium driven over the DevTools protocol on a pipe
// (--remote-debugging-pipe: requests on fd 3, replies and events on fd 4,
// each a JSON text ended by NUL). Enough of the protocol for the viewer
// tests: open a page, evaluate script, take screenshots, collect the
// console's errors.
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

#include <nlohmann/json.hpp>

namespace ltlmp::test {

// LTLMP_CHROMIUM, else chromium / chromium-browser / google-chrome on PATH.
std::optional<std::string> find_chromium();

class Chromium {
 public:
  // Starts `exe` headless with WebGL on SwiftShader (no GPU needed), a fresh
  // profile in `profile`, its own output in `log`.
  Chromium(const std::string& exe, const std::filesystem::path& profile, const std::filesystem::path& log,
           int width = 1280, int height = 800);
  ~Chromium();
  Chromium(const Chromium&) = delete;
  Chromium& operator=(const Chromium&) = delete;

  // One request; its "result", or std::runtime_error with the protocol's
  // error or on timeout. Events that arrive meanwhile go to events().
  nlohmann::json call(const std::string& method, const nlohmann::json& params = nlohmann::json::object(),
                      const std::string& session = {}, double timeout_s = 60);
  std::vector<nlohmann::json>& events() { return events_; }

 private:
  pid_t pid_ = -1;
  int to_ = -1, from_ = -1;
  int next_id_ = 0;
  std::string buffer_;
  std::vector<nlohmann::json> events_;
};

// One tab, attached (flattened session) with Runtime, Page and Log enabled.
class Tab {
 public:
  Tab(Chromium& browser, int width, int height);
  void open(const std::string& url, double timeout_s = 60);
  // Evaluates `expression` (awaiting a promise) and returns its value;
  // std::runtime_error with the exception's text if it throws.
  nlohmann::json eval(const std::string& expression, double timeout_s = 60);
  // Waits until `condition` evaluates truthy.
  void wait_for(const std::string& condition, double timeout_s = 60);
  void screenshot(const std::filesystem::path& png);
  // A real mouse event at (x, y) in CSS pixels (Input.dispatchMouseEvent):
  // "mouseMoved", "mousePressed" or "mouseReleased" (the left button).
  void mouse(const std::string& type, double x, double y);
  // Console errors, uncaught exceptions and error log entries of this tab
  // so far, one line each.
  std::vector<std::string> errors() const;

 private:
  Chromium& browser_;
  std::string session_;
};

}  // namespace ltlmp::test
