#pragma once
// A visitor (best_first.hpp's hooks) that reports progress through a
// callback every 65,536 expansions: cheap enough for the hot loop (one
// increment and a test), and type-erased so that searches compiled into a
// library can report to any caller.

#include <cstdint>
#include <functional>

namespace ltlmp::search {

struct ProgressReport {
  std::uint64_t expanded = 0;   // so far, in this search
  double g = 0;                 // of the state being expanded
};
using ProgressFn = std::function<void(const ProgressReport&)>;

struct ProgressVisitor {
  const ProgressFn* fn = nullptr;
  std::uint64_t expanded = 0;
  template <class S>
  void examine(const S&, double g) {
    if ((++expanded & 0xffff) == 0 && fn && *fn) (*fn)(ProgressReport{expanded, g});
  }
  template <class S>
  void generate(const S&, const S&, double) noexcept {}
};

}  // namespace ltlmp::search
