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
}  // namespace ltlmp::test
