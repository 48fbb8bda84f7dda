#pragma once
// Seeds of a sweep: all of them in the release build (where the statistical
// claims are measured), at most `sanitized` under the sanitizers, whose
// ltlmp is 5-15x slower and where memory errors show in any seed.
namespace ltlmp::test {
inline int seeds(int n, [[maybe_unused]] int sanitized) {
#ifdef LTLMP_SANITIZED
  return n < sanitized ? n : sanitized;
#else
  return n;
#endif
}

// Budgets for a `plan` that must solve: under the sanitizers a motion query
// takes 20-30x as long, so the defaults (1 s a query, 60 s in all) would fail
// segments that the release build solves, and on a loaded machine run out of
// time; the release build keeps the defaults its numbers are measured with.
inline const char* solving_budgets() {
#ifdef LTLMP_SANITIZED
  return " --query-time 10 --time-limit 900";
#else
  return "";
#endif
}
}  // namespace ltlmp::test
