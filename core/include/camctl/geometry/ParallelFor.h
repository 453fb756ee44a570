#pragma once
// Runs body(i) for i in [0, count) on TBB's work-stealing pool: `threads` workers at most
// (0: TBB's default, all the cores this process may use), `chunk` indices at least per
// task so that tiny bodies amortize the scheduling. Nested calls share the one pool
// instead of starting threads of their own, and an exception thrown by the body cancels
// the loop and reaches the caller. Which thread runs an index is left to the scheduler:
// bodies write per-index results only, so the results do not depend on it.
#include <algorithm>
#include <cstddef>

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace camctl {

// ThreadSanitizer sees only instrumented code, and Debian's libtbb is not: its scheduler's
// synchronization is invisible and its own benign races (the partitioner's steal flag) are
// reported. A TSan build (scripts/tsan.sh) therefore runs every parallelFor on the calling
// thread and checks the project's own threads (the dynamic planner's) instead.
#if defined(__SANITIZE_THREAD__)
inline constexpr bool kSerialParallelFor = true;
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
inline constexpr bool kSerialParallelFor = true;
#else
inline constexpr bool kSerialParallelFor = false;
#endif
#else
inline constexpr bool kSerialParallelFor = false;
#endif

// The number of workers a parallelFor with `threads` uses (0: TBB's default).
inline unsigned resolveThreadCount(unsigned threads) {
  return threads != 0 ? threads
                      : static_cast<unsigned>(std::max(1, tbb::info::default_concurrency()));
}

template <typename Body>
void parallelFor(std::size_t count, unsigned threads, Body&& body, std::size_t chunk = 256) {
  if (kSerialParallelFor || threads == 1 || count <= chunk) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  auto loop = [&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, std::max<std::size_t>(chunk, 1)),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        for (std::size_t i = range.begin(); i != range.end(); ++i) body(i);
                      });
  };
  if (threads == 0) {
    loop();  // in the caller's arena: nested loops share its workers
  } else {
    tbb::task_arena arena(static_cast<int>(threads));
    arena.execute(loop);
  }
}

}  // namespace camctl
