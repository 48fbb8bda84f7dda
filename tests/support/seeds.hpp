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

// The same for a library call that must solve (SynergisticOptions'
// query_time_s and time_limit_s): the release build's values, or 10 s a
// query and 900 s in all under the sanitizers.
struct SolvingBudget {
  double query_time_s, time_limit_s;
};
inline SolvingBudget solving_budget(double query_time_s, double time_limit_s) {
#ifdef LTLMP_SANITIZED
  (void)query_time_s;
  (void)time_limit_s;
  return {10, 900};
#else
  return {query_time_s, time_limit_s};
#endif
}
}  // namespace ltlmp::test
