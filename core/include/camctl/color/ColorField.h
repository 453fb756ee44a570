#pragma once
// The color transfer vector field of ch. 5 §2.1: normalized radial basis function (RBF)
// interpolation of the constraint vectors v_i = d_i − c_i of sparse color references
// through CIE Lab (eqs. 1–8). A color e moves to e + v(e), and by e + b·v(e) for a blend
// factor b ∈ [0, 1] along the field (ch. 5 §4.2).
//
//   camctl::ColorField field(pairs);                 // pairs: source Lab -> target Lab
//   Eigen::Vector3d balanced = field.apply(lab);     // or field.applyToSrgb(image, ...)
//
// A ColorField is an immutable value: build it once per reference set (the O(n³) solve),
// then evaluate it from any number of threads (O(n) per color).
#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "camctl/color/ColorCorrespondence.h"
#include "camctl/color/RbfKernel.h"

namespace camctl {

struct ColorFieldSettings {
  // The basis function φ and its ε (ch. 5 eqs. 9–11); the adapted Shepard at Table 1's
  // optimum by default, the thesis' recommendation (ch. 5 §2.3).
  RbfKernel kernel;
  // References whose sources lie within this DE76 radius are merged before solving
  // (ch. 5 §2.1 "Discussion"); 1 is a just noticeable difference. 0 disables the
  // clustering: every correspondence becomes a reference, and exact duplicates are left
  // to the rank-revealing solve below (which gives them their mean target).
  double clusterRadius = 1.0;
  // The most references Φ is built from: Φ is n×n doubles and its LU costs n³, so a large
  // correspondence set (a dense image sampling, a 10⁶-line CSV) is merged further: while
  // more clusters remain, the radius doubles (from 0.5 DE when clustering was off). 2048
  // references are 32 MiB and about a second of solving; the thesis' sets have tens to
  // hundreds. clusterRadius() reports the radius used.
  std::size_t maxReferences = 2048;
  // Φ is solved by LU when its estimated condition number is below 1e6 (exact, and the
  // usual case). Otherwise a rank-revealing complete orthogonal decomposition takes over,
  // and this is its relative pivot threshold: directions of Φ whose pivot is below
  // rankTolerance × the largest are treated as exactly singular and get the minimum-norm
  // least-squares weights, so duplicated or nearly identical references cannot produce
  // huge weights. Regular sets stay far above it (pivot ratios of 1e-5 … 1 for up to 1000
  // references 1 DE apart with the Table 1 kernels) and are still reproduced exactly. Its
  // reach is limited: the Gaussian and the inverse quadric are flat at 0, so two sources
  // δ apart make a pivot of only ~(εδ)², and conflicting references between ~1e-3 and ~1
  // DE apart still give large weights (an oscillating field) unless the clustering merges
  // them; the adapted Shepard's cusp keeps its field bounded by the conflict's size at any
  // distance (cf. ch. 5 §2.3, Fig. 7).
  double rankTolerance = 1e-7;
  // Opt-in Tikhonov (ridge) regularization of an ill-conditioned Φ; 0 (the default) keeps
  // the exact interpolation of the thesis. When > 0, a Φ whose estimated condition number
  // exceeds it is solved as (K + λI) w = D v (K the kernel matrix, D its row sums, so
  // that Φ = D⁻¹K) with λ = max(D) / conditionLimit, which caps the condition number at
  // ≈ conditionLimit. That removes the error peak of the ε curves between the flat limit
  // and the optimum (ch. 5 Fig. 5; ~0.2× the Table 1 ε, where noisy targets are
  // interpolated through oscillating weights) and leaves the optimum itself untouched (a
  // well-conditioned Φ is still solved exactly), but there the references are no longer
  // reproduced (residuals of several ΔE: a smoothing fit, not an interpolation). 1e4
  // is the value measured in README "Color, ch. 5 Table 1". (A discrepancy-principle λ
  // that keeps every residual below 0.25 ΔE was tried and does not remove the peak.)
  double conditionLimit = 0.0;
};

class ColorField {
 public:
  // The identity field: no references, v ≡ 0.
  ColorField() = default;
  // Clusters the correspondences, builds the normalized matrix Φ (eq. 6) and solves
  // Φ w^D = v^D for D = L, a, b with one factorization (eq. 7). Throws camctl::Error for
  // an empty set, a non-finite color or bad settings (negative cluster radius, tolerance
  // outside (0, 1)).
  explicit ColorField(std::span<const ColorCorrespondence> correspondences,
                      const ColorFieldSettings& settings = {});

  // v(e) of eq. 8: the transfer vector at the Lab color e. Where every φ_i(e) underflows
  // to 0 (a narrow Gaussian far from all references) this is the limit of eq. 8, the
  // weight of the nearest reference.
  Eigen::Vector3d vectorAt(const Eigen::Vector3d& lab) const;
  // e + blend · v(e) (ch. 5 §4.2); blend ∈ [0, 1], else camctl::Error.
  Eigen::Vector3d apply(const Eigen::Vector3d& lab, double blend = 1.0) const;

  // Whole buffers on `threads` workers (0: all hardware threads); in place (in == out)
  // is allowed. Lab buffers are interleaved L, a, b floats; sRGB buffers are described in
  // camctl/color/SrgbPixels.h (3 or 4 channels, results clamped to [0, 1]).
  void applyToLab(std::span<const float> in, std::span<float> out, double blend = 1.0,
                  unsigned threads = 0) const;
  void applyToSrgb(std::span<const float> in, std::span<float> out, int channels,
                   double blend = 1.0, unsigned threads = 0) const;

  bool isIdentity() const { return _centers.empty(); }
  const RbfKernel& kernel() const { return _kernel; }
  // The references after clustering: c_i (the RBF centers) and d_i.
  std::span<const ColorCorrespondence> references() const { return _references; }
  // For each input correspondence, the index of the reference it was merged into.
  std::span<const std::size_t> clusterOf() const { return _clusterOf; }
  // The cluster radius used: the settings', or the larger one maxReferences forced.
  double clusterRadius() const { return _clusterRadius; }
  // RBF centers c_i and weight vectors w_i of eq. 7, index-aligned (what a shader needs,
  // Algorithm 2).
  std::span<const Eigen::Vector3d> centers() const { return _centers; }
  std::span<const Eigen::Vector3d> weights() const { return _weights; }
  // Numerical rank of Φ found by the solve (== referenceCount() unless Φ was singular).
  std::size_t rank() const { return _rank; }
  std::size_t referenceCount() const { return _centers.size(); }
  // Largest DE76 distance between a (clustered) reference's target and where the field
  // maps its source: ~1e-12 for a regular Φ, the conflict's size for a singular one.
  double maxReferenceError() const { return _maxReferenceError; }
  // The ridge λ of the solve (0: Φ was solved exactly); see ColorFieldSettings.
  double regularization() const { return _regularization; }

 private:
  RbfKernel _kernel;
  std::vector<ColorCorrespondence> _references;
  std::vector<std::size_t> _clusterOf;
  double _clusterRadius = 0.0;
  std::vector<Eigen::Vector3d> _centers;
  std::vector<Eigen::Vector3d> _weights;
  std::size_t _rank = 0;
  double _maxReferenceError = 0.0;
  double _regularization = 0.0;
};

}  // namespace camctl
