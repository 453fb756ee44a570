#pragma once
// The affine color transformation d ≈ A c + t fitted by least squares to color pairs
// (c_i, d_i) (thesis Appendix A, eqs. 1–15; ch. 5 eqs. 12–13). It is the linear
// regression baseline the RBF field is compared with (ch. 5 §2, Fig. 1 and 5), and the
// model that the color tracker's RANSAC fits to four pairs at a time (ch. 5 §5.2).
//
// The fit runs in CIE Lab, as the tracker does, or in linear RGB (the classic 3×3-plus-
// offset camera calibration); apply() takes and returns Lab either way.
#include <optional>
#include <span>

#include <Eigen/Core>

#include "camctl/color/ColorCorrespondence.h"

namespace camctl {

class AffineColorMap {
 public:
  enum class Space { Lab, LinearRgb };

  // Affine fits need at least this many pairs (four non-coplanar sources).
  static constexpr std::size_t kMinimumPairs = 4;

  // The identity map.
  AffineColorMap() = default;
  AffineColorMap(const Eigen::Matrix3d& matrix, const Eigen::Vector3d& translation,
                 Space space = Space::Lab);

  // Appendix A eq. 15, A = Σ d̃_i c̃_iᵀ (Σ c̃_i c̃_iᵀ)⁻¹ with colors centered on their means
  // (eqs. 12–13), and eq. 7, t = d̂ − A ĉ. Throws camctl::Error for fewer than 4 pairs, a
  // non-finite color, or sources that are coplanar (Σ c̃ c̃ᵀ singular: A is not
  // determined).
  static AffineColorMap fit(std::span<const ColorCorrespondence> pairs, Space space = Space::Lab);
  // The same on two index-aligned lists of colors in `space` (no conversion); also throws
  // for mismatched sizes.
  static AffineColorMap fit(std::span<const Eigen::Vector3d> sources,
                            std::span<const Eigen::Vector3d> targets, Space space = Space::Lab);
  // As fit(), but returns nullopt instead of throwing for too few, non-finite or coplanar
  // colors: the cheap path of a RANSAC loop.
  static std::optional<AffineColorMap> tryFit(std::span<const Eigen::Vector3d> sources,
                                              std::span<const Eigen::Vector3d> targets,
                                              Space space = Space::Lab);

  // A c + t, c given in the map's own space.
  Eigen::Vector3d applyInSpace(const Eigen::Vector3d& color) const {
    return _matrix * color + _translation;
  }
  // Lab in, Lab out (converted through linear RGB when the map was fitted there).
  Eigen::Vector3d apply(const Eigen::Vector3d& lab) const;
  // Whole sRGB buffers (camctl/color/SrgbPixels.h), in parallel.
  void applyToSrgb(std::span<const float> in, std::span<float> out, int channels,
                   unsigned threads = 0) const;

  const Eigen::Matrix3d& matrix() const { return _matrix; }
  const Eigen::Vector3d& translation() const { return _translation; }
  // [A | t], the 3×4 matrix acting on homogeneous colors.
  Eigen::Matrix<double, 3, 4> augmented() const;
  Space space() const { return _space; }

  // Appendix A eq. 1: E = ½ Σ ‖A c_i + t − d_i‖², colors in the map's space.
  double energy(std::span<const Eigen::Vector3d> sources,
                std::span<const Eigen::Vector3d> targets) const;

 private:
  Eigen::Matrix3d _matrix = Eigen::Matrix3d::Identity();
  Eigen::Vector3d _translation = Eigen::Vector3d::Zero();
  Space _space = Space::Lab;
};

}  // namespace camctl
