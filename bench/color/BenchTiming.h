#pragma once
// Wall and process CPU time of repeated runs, as medians (bench_color's times).
#include <functional>

namespace camctl::bench {

struct Timing {
  double wall = 0.0, cpu = 0.0;  // seconds; cpu: the whole process (all threads)
};

// Medians of the wall and of the CPU time of `runs` runs, each taken separately.
Timing medianTiming(int runs, const std::function<void()>& body);
// The median wall time of `runs` runs, in seconds.
double medianSeconds(int runs, const std::function<void()>& body);

}  // namespace camctl::bench
