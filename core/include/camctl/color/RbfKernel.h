#pragma once
// The radial basis functions φ(r) of the color transfer field (ch. 5 §2.2), r being the
// DE76 distance between a reference source color c_i and the color e. Each has the shape
// parameter ε of the thesis and takes the value 1 at r = 0, so the normalization of
// eqs. 2–8 never divides by zero.
#include <cmath>
#include <string>
#include <string_view>

namespace camctl {

class RbfKernel {
 public:
  enum class Shape { Shepard, Gaussian, InverseQuadric };

  // Optimal ε found by the thesis' parameter tests (ch. 5 Table 1), as printed (the
  // Gaussian's is not reproduced by camctl's evaluation; see gaussian()).
  static constexpr double kShepardEpsilon = 3.7975;
  static constexpr double kGaussianEpsilon = 0.0846;
  static constexpr double kInverseQuadricEpsilon = 0.0690;
  // Floor of the inverse quadric (ch. 5 §2.2: "In all our experiments we use α = 0.01").
  static constexpr double kInverseQuadricAlpha = 0.01;

  // Adapted Shepard with Table 1's ε: the thesis' recommended kernel (ch. 5 §2.3).
  RbfKernel() = default;
  // Throws camctl::Error for ε ≤ 0 or not finite, and for α outside [0, 1).
  RbfKernel(Shape shape, double epsilon, double alpha = kInverseQuadricAlpha);

  // ch. 5 eq. 9: s(r) = (1 + r)^-ε, the Shepard function shifted to peak at 1.
  static RbfKernel shepard(double epsilon = kShepardEpsilon);
  // ch. 5 eq. 10, in the decaying form g(r) = exp(-(ε r)²). The printed formula
  // g = e^{ε‖c−e‖} grows without bound and has neither the Gaussian's square nor its
  // sign. The form chosen here (i) decays, (ii) "starts with a smooth falloff before
  // declining" (zero slope at r = 0, which rules out the exponential exp(-ε r)), and
  // (iii) scales the distance by ε exactly as eq. 11 does, so its ε lives on the same
  // scale as the inverse quadric's, and Fig. 4 b)'s order of spreads comes out right
  // (Shepard narrowest, Gaussian in between, inverse quadric widest: half maximum at
  // r ≈ 0.20, 9.8 and 14.6 for the Table 1 values). These are reasons of shape only:
  // Table 1's ε is not reproduced. On camctl's color-checker evaluation
  // (bench_color_epsilon, README "Color, ch. 5 Table 1") this form's optimum is
  // ε ≈ 0.89 ± 0.27, often at the grid's edge, ten times the printed 0.0846 ± 0.019, and
  // neither of the other readings (exp(-ε r²), exp(-ε r)) lands at the printed value
  // either. The default ε is nevertheless the printed one, the thesis' recommendation.
  static RbfKernel gaussian(double epsilon = kGaussianEpsilon);
  // ch. 5 eq. 11: q(r) = (1 − α) / (1 + (ε r)²) + α.
  static RbfKernel inverseQuadric(double epsilon = kInverseQuadricEpsilon,
                                  double alpha = kInverseQuadricAlpha);
  // The kernel of `shape` at its Table 1 optimum.
  static RbfKernel withDefaultEpsilon(Shape shape);

  // "shepard", "gaussian", "invquadric" (the names of the camctl-balance CLI).
  static Shape parseShape(std::string_view name);
  static std::string_view shapeName(Shape shape);

  Shape shape() const { return _shape; }
  double epsilon() const { return _epsilon; }
  double alpha() const { return _alpha; }
  std::string describe() const;

  // φ(r) for a distance r ≥ 0.
  double operator()(double distance) const {
    switch (_shape) {
      case Shape::Shepard:
        // (1 + r)^-ε as exp(−ε ln(1 + r)): the same value, faster than std::pow.
        return std::exp(-_epsilon * std::log(1.0 + distance));
      case Shape::Gaussian:
      case Shape::InverseQuadric:
        return atSquaredDistance(distance * distance);
    }
    return 0.0;
  }
  // φ(√d2): spares the square root where the kernel needs only r² (eqs. 10–11).
  double atSquaredDistance(double squaredDistance) const {
    switch (_shape) {
      case Shape::Shepard:
        return (*this)(std::sqrt(squaredDistance));
      case Shape::Gaussian:
        return std::exp(-_epsilon * _epsilon * squaredDistance);
      case Shape::InverseQuadric:
        return (1.0 - _alpha) / (1.0 + _epsilon * _epsilon * squaredDistance) + _alpha;
    }
    return 0.0;
  }

  bool operator==(const RbfKernel&) const = default;

 private:
  Shape _shape = Shape::Shepard;
  double _epsilon = kShepardEpsilon;
  double _alpha = kInverseQuadricAlpha;
};

}  // namespace camctl
