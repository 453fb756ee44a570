#include "camctl/sim/EpsilonSearch.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "camctl/Error.h"

namespace camctl {

std::vector<double> logGrid(double lo, double hi, int count) {
  if (!(lo > 0.0 && hi > lo && std::isfinite(hi)) || count < 2) {
    std::ostringstream message;
    message << "epsilon grid: need 0 < lo < hi and count >= 2, got [" << lo << ", " << hi
            << "] with " << count << " values";
    throw Error(message.str());
  }
  std::vector<double> grid(static_cast<std::size_t>(count));
  const double a = std::log(lo), b = std::log(hi);
  for (int i = 0; i < count; ++i) {
    grid[static_cast<std::size_t>(i)] = std::exp(a + (b - a) * i / (count - 1));
  }
  grid.back() = hi;
  return grid;
}

EpsilonOptimum refineEpsilon(std::span<const double> grid, std::span<const double> scores,
                             const std::function<double(double)>& score, int iterations) {
  if (grid.size() < 2 || grid.size() != scores.size()) {
    throw Error("epsilon search: the grid and its scores must have the same size (>= 2)");
  }
  const std::size_t n = grid.size();
  // Best interior local minimum; else the best sample overall.
  std::size_t best = n;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (scores[i] <= scores[i - 1] && scores[i] <= scores[i + 1] &&
        (best == n || scores[i] < scores[best])) {
      best = i;
    }
  }
  EpsilonOptimum optimum;
  if (best == n) {
    best = 0;
    for (std::size_t i = 1; i < n; ++i) {
      if (scores[i] < scores[best]) best = i;
    }
    optimum.epsilon = grid[best];
    optimum.score = scores[best];
    optimum.interior = false;
    return optimum;
  }
  // Golden section in log ε on [grid[best − 1], grid[best + 1]].
  constexpr double kInvPhi = 0.6180339887498949;
  double a = std::log(grid[best - 1]), b = std::log(grid[best + 1]);
  double c = b - kInvPhi * (b - a), d = a + kInvPhi * (b - a);
  double fc = score(std::exp(c)), fd = score(std::exp(d));
  for (int k = 0; k < iterations; ++k) {
    if (fc <= fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - kInvPhi * (b - a);
      fc = score(std::exp(c));
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + kInvPhi * (b - a);
      fd = score(std::exp(d));
    }
  }
  optimum.interior = true;
  if (fc <= fd && fc <= scores[best]) {
    optimum.epsilon = std::exp(c);
    optimum.score = fc;
  } else if (fd < fc && fd <= scores[best]) {
    optimum.epsilon = std::exp(d);
    optimum.score = fd;
  } else {
    optimum.epsilon = grid[best];
    optimum.score = scores[best];
  }
  return optimum;
}

EpsilonOptimum refineNonZeroEpsilon(std::span<const double> grid, std::span<const double> scores,
                                    const std::function<double(double)>& score, int iterations) {
  std::size_t peak = 0;
  for (std::size_t i = 1; i < scores.size(); ++i) {
    if (scores[i] > scores[peak]) peak = i;
  }
  if (peak + 3 > grid.size()) peak = 0;
  return refineEpsilon(grid.subspan(peak), scores.subspan(peak), score, iterations);
}

EpsilonOptimum minimizeEpsilon(std::span<const double> grid,
                               const std::function<double(double)>& score, int iterations) {
  std::vector<double> scores;
  scores.reserve(grid.size());
  for (double epsilon : grid) scores.push_back(score(epsilon));
  return refineEpsilon(grid, scores, score, iterations);
}

}  // namespace camctl
