#include "ColorPeers.h"

#include <algorithm>
#include <cmath>

#include <Eigen/QR>

#include "camctl/Error.h"
#include "camctl/color/ColorSpace.h"

#ifdef CAMCTL_HAVE_OPENCV_CCM
#include <opencv2/core.hpp>
#include <opencv2/mcc/ccm.hpp>
#endif

namespace camctl::bench {

namespace {

// Degree-2 root-polynomial terms of a linear RGB color (negative, out-of-gamut products
// are taken as 0 under the root).
Eigen::Matrix<double, RootPolynomialMap::kTerms, 1> rootTerms(const Eigen::Vector3d& rgb) {
  const auto root = [](double a, double b) { return std::sqrt(std::max(0.0, a * b)); };
  Eigen::Matrix<double, RootPolynomialMap::kTerms, 1> terms;
  terms << rgb.x(), rgb.y(), rgb.z(), root(rgb.x(), rgb.y()), root(rgb.y(), rgb.z()),
      root(rgb.x(), rgb.z());
  return terms;
}

}  // namespace

RootPolynomialMap::RootPolynomialMap(std::span<const ColorCorrespondence> pairs) {
  const Eigen::Index n = static_cast<Eigen::Index>(pairs.size());
  if (n < kTerms) throw Error("root-polynomial fit: needs at least 6 pairs");
  Eigen::MatrixXd design(n, kTerms);
  Eigen::MatrixX3d targets(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    design.row(i) = rootTerms(labToLinearRgb(pairs[i].source)).transpose();
    targets.row(i) = labToLinearRgb(pairs[i].target).transpose();
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
  if (qr.rank() < kTerms) throw Error("root-polynomial fit: rank-deficient design");
  _matrix = qr.solve(targets).transpose();
}

Eigen::Vector3d RootPolynomialMap::apply(const Eigen::Vector3d& lab) const {
  return linearRgbToLab(_matrix * rootTerms(labToLinearRgb(lab)));
}

#ifdef CAMCTL_HAVE_OPENCV_CCM
OpenCvCcm::OpenCvCcm(std::span<const ColorCorrespondence> pairs, Shape shape) {
  const int n = static_cast<int>(pairs.size());
  // src: the reference colors as linear sRGB in [0, 1] (the model's input, already
  // linear: LINEARIZATION_IDENTITY); dst: the camera colors as Lab (D65, 2°).
  cv::Mat src(n, 1, CV_64FC3), dst(n, 1, CV_64FC3);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d linear = labToLinearRgb(pairs[i].source).cwiseMax(0.0).cwiseMin(1.0);
    src.at<cv::Vec3d>(i) = cv::Vec3d(linear.x(), linear.y(), linear.z());
    const Eigen::Vector3d& lab = pairs[i].target;
    dst.at<cv::Vec3d>(i) = cv::Vec3d(lab.x(), lab.y(), lab.z());
  }
  cv::ccm::ColorCorrectionModel model(src, dst, cv::ccm::COLOR_SPACE_Lab_D65_2);
  model.setColorSpace(cv::ccm::COLOR_SPACE_sRGB);
  model.setCCM_TYPE(shape == Linear3x3 ? cv::ccm::CCM_3x3 : cv::ccm::CCM_4x3);
  model.setLinear(cv::ccm::LINEARIZATION_IDENTITY);
  model.setSaturatedThreshold(0.0, 1.0);
  model.setDistance(cv::ccm::DISTANCE_CIE2000);
  model.run();
  const cv::Mat ccm = model.getCCM();  // rows: input terms (r, g, b[, 1]), columns: output
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) _matrix(c, r) = ccm.at<double>(r, c);
  }
  _offset.setZero();
  if (shape == Affine4x3) {
    for (int c = 0; c < 3; ++c) _offset[c] = ccm.at<double>(3, c);
  }
}

Eigen::Vector3d OpenCvCcm::apply(const Eigen::Vector3d& lab) const {
  const Eigen::Vector3d linear = labToLinearRgb(lab).cwiseMax(0.0).cwiseMin(1.0);
  return linearRgbToLab(_matrix * linear + _offset);
}
#endif

}  // namespace camctl::bench
