#pragma once
// The peers of bench_color's held-out comparison (issue 7 "Figures"), each fitted to the
// references of one frame (reference Lab → camera Lab) and predicting the camera Lab of
// any reference color:
//   - RootPolynomialMap: Finlayson, Mackiewicz & Hurlbert, "Color Correction Using
//     Root-Polynomial Regression", IEEE TIP 24(5), 2015, degree 2: linear RGB →
//     (r, g, b, √(rg), √(gb), √(rb)) → 3×6 least-squares matrix → linear RGB. The terms
//     are of degree 1 in the exposure, so the map is exposure invariant, the paper's
//     point.
//   - OpenCvCcm (only with OpenCV's mcc module, Debian libopencv-contrib-dev):
//     cv::ccm::ColorCorrectionModel, 3×3 (linear) or 4×3 (affine) in linear sRGB,
//     least-squares initialisation refined on CIEDE2000 (its defaults).
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "camctl/color/ColorCorrespondence.h"

namespace camctl::bench {

class RootPolynomialMap {
 public:
  static constexpr int kTerms = 6;
  // Throws camctl::Error for fewer than 6 pairs or a rank-deficient design.
  explicit RootPolynomialMap(std::span<const ColorCorrespondence> pairs);
  Eigen::Vector3d apply(const Eigen::Vector3d& lab) const;

 private:
  Eigen::Matrix<double, 3, kTerms> _matrix;
};

#ifdef CAMCTL_HAVE_OPENCV_CCM
class OpenCvCcm {
 public:
  enum Shape { Linear3x3, Affine4x3 };
  OpenCvCcm(std::span<const ColorCorrespondence> pairs, Shape shape);
  Eigen::Vector3d apply(const Eigen::Vector3d& lab) const;

 private:
  Eigen::Matrix3d _matrix;  // linear RGB, row vector convention turned into columns
  Eigen::Vector3d _offset;  // 0 for 3×3
};
#endif

}  // namespace camctl::bench
