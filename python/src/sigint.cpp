// The SIGINT handler of run_released() (run_released.hpp).
#include "common.hpp"

#include <pythread.h>

namespace ltlmp::python::detail {
namespace {

unsigned long main_thread = 0;  // threading.main_thread().ident, set when the module is imported
struct sigaction chained {};

extern "C" void on_sigint(int sig) {
  if (std::atomic<bool>* c = active_cancel().load()) c->store(true);
  // Python's handler: trips its flag, so PyErr_CheckSignals raises
  // KeyboardInterrupt after the work.
  if ((chained.sa_flags & SA_SIGINFO) == 0 && chained.sa_handler != SIG_DFL && chained.sa_handler != SIG_IGN)
    chained.sa_handler(sig);
}

}  // namespace

void set_main_thread(unsigned long ident) { main_thread = ident; }

std::atomic<std::atomic<bool>*>& active_cancel() {
  static std::atomic<std::atomic<bool>*> flag{nullptr};
  return flag;
}

SigintGuard::SigintGuard(std::atomic<bool>& cancel) {
  if (PyThread_get_thread_ident() != main_thread || active_cancel().load() != nullptr) return;
  struct sigaction current {};
  if (sigaction(SIGINT, nullptr, &current) != 0) return;
  // Leave SIGINT alone when Python does not handle it (SIG_DFL, SIG_IGN: the
  // embedding program's choice) or it is not a plain handler.
  if ((current.sa_flags & SA_SIGINFO) != 0 || current.sa_handler == SIG_DFL || current.sa_handler == SIG_IGN) return;
  chained = current;
  active_cancel().store(&cancel);
  struct sigaction mine {};
  mine.sa_handler = on_sigint;
  sigemptyset(&mine.sa_mask);
  mine.sa_flags = 0;
  if (sigaction(SIGINT, &mine, &previous_) != 0) {
    active_cancel().store(nullptr);
    return;
  }
  installed_ = true;
}

SigintGuard::~SigintGuard() {
  if (!installed_) return;
  sigaction(SIGINT, &previous_, nullptr);
  active_cancel().store(nullptr);
}

}  // namespace ltlmp::python::detail
