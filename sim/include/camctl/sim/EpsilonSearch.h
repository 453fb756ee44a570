#pragma once
// One-dimensional search for the shape parameter ε of an RBF kernel (ch. 5 §2.2): the
// score is sampled on a logarithmic grid, the best interior local minimum of the samples
// is taken (a minimum at the grid's edge is used only when there is no interior one —
// the thesis ignores the adapted Shepard's second minimum at ε → 0 for the same reason),
// and it is refined by golden-section search in log ε between its two grid neighbours.
#include <functional>
#include <span>
#include <vector>

namespace camctl {

struct EpsilonOptimum {
  double epsilon = 0.0;
  double score = 0.0;
  // False when the minimum lies on the edge of the grid (the true optimum may lie beyond).
  bool interior = false;
};

// `count` ≥ 2 values from lo to hi (0 < lo < hi), equally spaced in log ε.
std::vector<double> logGrid(double lo, double hi, int count);

// `scores[i]` is the score at `grid[i]`; `score` evaluates new points for the refinement.
// Throws camctl::Error for mismatched or too short inputs.
EpsilonOptimum refineEpsilon(std::span<const double> grid, std::span<const double> scores,
                             const std::function<double(double)>& score, int iterations = 24);

// The thesis' "optimum that is non-zero" (ch. 5 §2.2 Test Results): the Gaussian and the
// inverse quadric become flat for ε → 0, where Φ tends to the singular all-ones matrix and
// the field to a smooth global (near-affine) interpolant; the adapted Shepard has a "second
// (local) minimum when ε converges towards zero" too. Between that flat-limit basin and the
// non-zero optimum every curve has an instability peak (near-singular Φ, oscillating
// weights). Like the thesis, this ignores the flat limit: refineEpsilon() right of the
// highest score (on the whole grid when fewer than three samples lie there).
EpsilonOptimum refineNonZeroEpsilon(std::span<const double> grid, std::span<const double> scores,
                                    const std::function<double(double)>& score,
                                    int iterations = 24);

// Samples `score` on `grid`, then refineEpsilon().
EpsilonOptimum minimizeEpsilon(std::span<const double> grid,
                               const std::function<double(double)>& score, int iterations = 24);

}  // namespace camctl
