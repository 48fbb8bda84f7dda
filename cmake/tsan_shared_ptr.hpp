// Included first in every translation unit of the tsan preset
// (cmake/LtlmpOptions.cmake). GCC 12's std::shared_ptr releases its last
// reference on a fast path that reads both reference counts with one 8-byte
// atomic load, while other releases decrement the 4-byte counts: ThreadSanitizer
// does not relate the two and reports the object's deletion as a race with the
// decrement of another thread (seen on FCL geometries and OMPL's
// SpaceInformation in tests/concurrency). libstdc++ offers these two hooks
// for race detectors; ThreadSanitizer's runtime provides the annotations.
#pragma once
#ifdef __cplusplus
extern "C" {
#endif
void AnnotateHappensBefore(const char* file, int line, const volatile void* address);
void AnnotateHappensAfter(const char* file, int line, const volatile void* address);
#ifdef __cplusplus
}
#endif
#define _GLIBCXX_SYNCHRONIZATION_HAPPENS_BEFORE(A) AnnotateHappensBefore(__FILE__, __LINE__, (A))
#define _GLIBCXX_SYNCHRONIZATION_HAPPENS_AFTER(A) AnnotateHappensAfter(__FILE__, __LINE__, (A))
