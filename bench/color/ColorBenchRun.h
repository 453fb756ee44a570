#pragma once
// What every section of bench_color shares: the run's size (--quick, --frames), the
// thread count of the "all threads" columns, and the must-checks the sections collect
// for the closing table.
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace camctl::bench {

struct Check {
  std::string what;
  bool pass;
  std::string measured;
};

struct ColorBenchRun {
  bool quick = false;             // tiny inputs: the CI smoke run
  std::size_t effectFrames = 50;  // frames per effect sweep
  int runs = 5;                   // timed runs per median
  int applyRuns = 11;             // timed runs per median of a frame apply
  unsigned allCores = 1;          // threads of the "all threads" columns
  std::vector<Check> checks;
};

// printf-style text of one or two numbers, for Check::measured.
inline std::string format(const char* pattern, double a, double b = 0.0) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

}  // namespace camctl::bench
