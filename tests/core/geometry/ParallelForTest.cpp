#include "camctl/geometry/ParallelFor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "camctl/Error.h"

namespace {

TEST(ParallelFor, VisitsEveryIndexOnce) {
  for (unsigned threads : {0u, 1u, 3u}) {
    std::vector<std::atomic<int>> visits(10007);
    camctl::parallelFor(
        visits.size(), threads, [&](std::size_t i) { ++visits[i]; }, 16);
    EXPECT_TRUE(std::all_of(visits.begin(), visits.end(), [](const auto& v) { return v == 1; }))
        << threads << " threads";
  }
}

TEST(ParallelFor, NestedLoopsShareThePool) {
  constexpr std::size_t kOuter = 16, kInner = 1000;
  std::vector<std::atomic<int>> visits(kOuter * kInner);
  camctl::parallelFor(
      kOuter, 0,
      [&](std::size_t i) {
        camctl::parallelFor(
            kInner, 0, [&](std::size_t j) { ++visits[i * kInner + j]; }, 10);
      },
      1);
  EXPECT_TRUE(std::all_of(visits.begin(), visits.end(), [](const auto& v) { return v == 1; }));
}

TEST(ParallelFor, BodyExceptionReachesTheCaller) {
  for (unsigned threads : {0u, 1u, 2u}) {
    try {
      camctl::parallelFor(
          10000, threads,
          [](std::size_t i) {
            if (i == 4321) throw camctl::Error("index 4321 failed");
          },
          8);
      ADD_FAILURE() << "no exception with " << threads << " threads";
    } catch (const camctl::Error& error) {
      EXPECT_STREQ(error.what(), "index 4321 failed");
    }
  }
}

TEST(ParallelFor, KeepsToAnExplicitThreadCount) {
  EXPECT_EQ(camctl::resolveThreadCount(3), 3u);
  EXPECT_GE(camctl::resolveThreadCount(0), 1u);
  for (unsigned threads : {1u, 2u}) {
    std::atomic<int> running{0}, peak{0};
    camctl::parallelFor(
        64, threads,
        [&](std::size_t) {
          const int now = ++running;
          for (int seen = peak; now > seen && !peak.compare_exchange_weak(seen, now);) {
          }
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
          --running;
        },
        1);
    EXPECT_LE(peak.load(), static_cast<int>(threads));
  }
}

}  // namespace
