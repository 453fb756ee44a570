#pragma once
// A seeded random source whose floating-point draws are the same on every compiler and
// standard library: std::mt19937's raw 32-bit output is specified exactly by the standard,
// but std::uniform_real_distribution and std::normal_distribution are not. So uniform
// doubles are built from the raw bits here, and normals by the Box–Muller transform
// (identical wherever std::log, std::sqrt and std::cos are correctly rounded, as in glibc).
// The one random source of the tree: RANSAC (core), the simulated camera and data sets
// (sim), the sample scenes (tools/make-scenes) and the benchmarks' inputs.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

namespace camctl {

class DeterministicRandom {
 public:
  explicit DeterministicRandom(std::uint32_t seed) : _engine(seed) {}

  std::uint32_t bits() { return static_cast<std::uint32_t>(_engine()); }

  // Uniform in [0, 1) with 53 random bits (two raw draws).
  double uniform() {
    const std::uint64_t high = bits() >> 5;  // 27 bits
    const std::uint64_t low = bits() >> 6;   // 26 bits
    return static_cast<double>((high << 26) | low) * (1.0 / 9007199254740992.0);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  // Standard normal (mean 0, σ 1), Box–Muller; the second value of each pair is kept.
  double normal() {
    if (_hasSpare) {
      _hasSpare = false;
      return _spare;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
    const double u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * std::numbers::pi * u2;
    _spare = radius * std::sin(angle);
    _hasSpare = true;
    return radius * std::cos(angle);
  }

  // Single precision from one raw draw: uniform in [0, 1) from the top 24 bits, which a
  // float holds exactly (the sample scenes of media/scenes are made from these draws).
  float uniformFloat() { return static_cast<float>(bits() >> 8) * (1.0f / 16777216.0f); }
  float uniformFloat(float lo, float hi) { return lo + (hi - lo) * uniformFloat(); }
  bool chance(float probability) { return uniformFloat() < probability; }

  // Integer in [0, n) from one raw draw by multiply-shift (n > 0): bias below n / 2^32.
  int below(int n) { return static_cast<int>(static_cast<std::uint64_t>(bits()) * n >> 32); }

  // Uniform integer in [0, n) without modulo bias (n > 0).
  std::size_t index(std::size_t n) {
    const std::uint64_t range = n;
    const std::uint64_t limit = (std::uint64_t{1} << 32) - ((std::uint64_t{1} << 32) % range);
    std::uint64_t value = bits();
    while (value >= limit) value = bits();
    return static_cast<std::size_t>(value % range);
  }

  // Fisher–Yates shuffle driven by index().
  template <typename T>
  void shuffle(std::vector<T>& values) {
    for (std::size_t i = values.size(); i > 1; --i) std::swap(values[i - 1], values[index(i)]);
  }

 private:
  std::mt19937 _engine;
  double _spare = 0.0;
  bool _hasSpare = false;
};

}  // namespace camctl
