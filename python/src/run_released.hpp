#pragma once
// run_released() (common.hpp): the work on this thread with the GIL
// released, and SIGINT heard while it runs.
//
// Why not a worker thread that the main thread watches: spawning and joining
// one costs tens of microseconds per call, more than a small guide search
// takes (the overhead bench, docs/python.md). A C-level SIGINT handler costs
// two sigaction calls: it sets `cancel`, which the searches and motion
// queries poll, and calls Python's own handler, so that Python sees the
// signal as usual once the work returns.
#include <csignal>
#include <exception>
#include <functional>
#include <optional>

namespace ltlmp::python {

namespace detail {
// The flag of the run in progress on the main thread (at most one: nested
// runs keep the outer one's handler and flag).
std::atomic<std::atomic<bool>*>& active_cancel();
void set_main_thread(unsigned long ident);  // only that thread's runs hear SIGINT
// Installs the handler when called on the main thread while Python handles
// SIGINT; the destructor restores what was there.
class SigintGuard {
 public:
  explicit SigintGuard(std::atomic<bool>& cancel);
  ~SigintGuard();
  SigintGuard(const SigintGuard&) = delete;
  SigintGuard& operator=(const SigintGuard&) = delete;

 private:
  bool installed_ = false;
  struct sigaction previous_ {};
};
}  // namespace detail

template <class R>
R run_released(const std::function<R()>& work, std::atomic<bool>& cancel,
               const std::function<py::object(R&)>& on_interrupt) {
  std::optional<R> result;
  std::exception_ptr failure;
  {
    detail::SigintGuard guard(cancel);
    py::gil_scoped_release release;
    try {
      result.emplace(work());
    } catch (...) {
      failure = std::current_exception();
    }
  }
  // A Python exception of the work (a backend's, a heuristic's) first; then
  // the signal handlers (KeyboardInterrupt), with the plan so far attached.
  if (failure) std::rethrow_exception(failure);
  if (PyErr_CheckSignals() != 0) {
    py::error_already_set interrupt;
    if (result && on_interrupt) {
      try {
        py::object partial = on_interrupt(*result);
        if (!partial.is_none()) py::setattr(interrupt.value(), "plan", partial);
      } catch (const py::error_already_set&) {
      }
    }
    throw interrupt;
  }
  return std::move(*result);
}

}  // namespace ltlmp::python
