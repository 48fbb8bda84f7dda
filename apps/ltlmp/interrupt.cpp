#include "interrupt.hpp"

#include <csignal>

namespace ltlmp::cli {
namespace {

std::atomic<bool> g_cancel{false};
std::atomic<int> g_signal{0};
struct sigaction g_old_int {}, g_old_term {};

extern "C" void on_signal(int sig) {
  if (g_signal.exchange(sig) != 0) {
    // The second one: the default action, now.
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  g_cancel.store(true);
}

}  // namespace

InterruptScope::InterruptScope() {
  g_cancel.store(false);
  g_signal.store(0);
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
}

InterruptScope::~InterruptScope() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

const std::atomic<bool>* InterruptScope::flag() const { return &g_cancel; }
int InterruptScope::signal() const { return g_signal.load(); }
int InterruptScope::exit_code(int rc) const {
  const int sig = g_signal.load();
  return sig != 0 ? 128 + sig : rc;
}

}  // namespace ltlmp::cli
