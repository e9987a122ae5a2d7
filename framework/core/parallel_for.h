#pragma once
// tbb::parallel_for over [begin, end): body(i) once per index, `grain` indices per task (0: TBB's
// automatic chunking; 1: one task per index, for bodies that take seconds, such as trials).
//
// Under ThreadSanitizer it also states the ordering TBB guarantees (everything before the loop
// happens before every body, every body before the loop returns). Debian's TBB library is not
// built with TSan, which cannot see TBB's own synchronisation and would otherwise report every
// body's read of data written before the loop as a race (docs/sanitizers.md).

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#if defined(__SANITIZE_THREAD__)
#define BBOE_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define BBOE_TSAN 1
#endif
#endif

#ifdef BBOE_TSAN
extern "C" void __tsan_acquire(void* address);
extern "C" void __tsan_release(void* address);
#endif

namespace bboe {

template <class Index, class Body>
void parallelFor(Index begin, Index end, const Body& body, Index grain = 0) {
  [[maybe_unused]] char before = 0, after = 0;  // TSan's synchronisation objects: their addresses
  const auto run = [&](const tbb::blocked_range<Index>& range) {
#ifdef BBOE_TSAN
    __tsan_acquire(&before);
#endif
    for (Index i = range.begin(); i != range.end(); ++i) body(i);
#ifdef BBOE_TSAN
    __tsan_release(&after);
#endif
  };
#ifdef BBOE_TSAN
  __tsan_release(&before);
#endif
  if (grain > 0) {
    tbb::parallel_for(tbb::blocked_range<Index>(begin, end, grain), run, tbb::simple_partitioner());
  } else {
    tbb::parallel_for(tbb::blocked_range<Index>(begin, end), run);
  }
#ifdef BBOE_TSAN
  __tsan_acquire(&after);
#endif
}

}  // namespace bboe
