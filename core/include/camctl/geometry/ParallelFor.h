#pragma once
// Runs body(i) for i in [0, count) on `threads` workers (0: all hardware threads), in
// chunks handed out through an atomic counter so uneven work balances itself.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace camctl {

inline unsigned resolveThreadCount(unsigned threads) {
  return threads != 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
}

template <typename Body>
void parallelFor(std::size_t count, unsigned threads, Body&& body, std::size_t chunk = 256) {
  const unsigned workers =
      std::min<std::size_t>(resolveThreadCount(threads), (count + chunk - 1) / chunk);
  if (workers <= 1) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t begin; (begin = next.fetch_add(chunk)) < count;) {
      const std::size_t end = std::min(count, begin + chunk);
      for (std::size_t i = begin; i < end; ++i) body(i);
    }
  };
  std::vector<std::jthread> pool;
  for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
}

}  // namespace camctl
