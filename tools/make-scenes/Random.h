#pragma once
// Deterministic random numbers for the scene generators. std::mt19937's raw output is
// fixed by the standard, but the distributions (uniform_real_distribution, ...) are not,
// so they would give different scenes with different standard libraries; the floats are
// therefore made from the raw 32-bit values here.
#include <cstdint>
#include <random>

namespace camctl::scenes {

class Random {
 public:
  explicit Random(std::uint32_t seed) : _engine(seed) {}

  // Uniform in [0, 1): the top 24 bits, which a float holds exactly.
  float unit() { return static_cast<float>(_engine() >> 8) * (1.0f / 16777216.0f); }
  float uniform(float lo, float hi) { return lo + (hi - lo) * unit(); }
  // Uniform integer in [0, n).
  int below(int n) { return static_cast<int>(static_cast<std::uint64_t>(_engine()) * n >> 32); }
  bool chance(float probability) { return unit() < probability; }

 private:
  std::mt19937 _engine;
};

}  // namespace camctl::scenes
