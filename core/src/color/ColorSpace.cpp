#include "camctl/color/ColorSpace.h"

#include <cmath>

#include <Eigen/LU>

namespace camctl {

namespace {

// CIE constants in their exact rational form (CIE 15:2004 §8.2.1.1 note).
constexpr double kLabEpsilon = 216.0 / 24389.0;  // (6/29)^3
constexpr double kLabKappa = 24389.0 / 27.0;     // (29/3)^3

Eigen::Vector3d xyzFromChromaticity(double x, double y) {
  return {x / y, 1.0, (1.0 - x - y) / y};
}

Eigen::Matrix3d deriveRgbToXyz() {
  Eigen::Matrix3d primaries;
  primaries.col(0) = xyzFromChromaticity(0.64, 0.33);
  primaries.col(1) = xyzFromChromaticity(0.30, 0.60);
  primaries.col(2) = xyzFromChromaticity(0.15, 0.06);
  // Scale the primaries so that they sum to the white point.
  const Eigen::Vector3d scale = primaries.lu().solve(d65White());
  return primaries * scale.asDiagonal();
}

double labF(double t) {
  return t > kLabEpsilon ? std::cbrt(t) : (kLabKappa * t + 16.0) / 116.0;
}

double labFInverse(double f) {
  const double cube = f * f * f;
  return cube > kLabEpsilon ? cube : (116.0 * f - 16.0) / kLabKappa;
}

}  // namespace

double srgbToLinear(double encoded) {
  const double magnitude = std::abs(encoded);
  // x^2.4 as exp(2.4 ln x): the same to ~1e-16 relative, about twice as fast as std::pow.
  const double linear = magnitude <= 0.04045
                            ? magnitude / 12.92
                            : std::exp(2.4 * std::log((magnitude + 0.055) / 1.055));
  return std::copysign(linear, encoded);
}

double linearToSrgb(double linear) {
  const double magnitude = std::abs(linear);
  const double encoded = magnitude <= 0.0031308
                             ? 12.92 * magnitude
                             : 1.055 * std::exp(std::log(magnitude) / 2.4) - 0.055;
  return std::copysign(encoded, linear);
}

Eigen::Vector3d srgbToLinear(const Eigen::Vector3d& srgb) {
  return {srgbToLinear(srgb.x()), srgbToLinear(srgb.y()), srgbToLinear(srgb.z())};
}

Eigen::Vector3d linearToSrgb(const Eigen::Vector3d& linear) {
  return {linearToSrgb(linear.x()), linearToSrgb(linear.y()), linearToSrgb(linear.z())};
}

const Eigen::Vector3d& d65White() {
  static const Eigen::Vector3d white = xyzFromChromaticity(0.3127, 0.3290);
  return white;
}

const Eigen::Matrix3d& linearRgbToXyzMatrix() {
  static const Eigen::Matrix3d matrix = deriveRgbToXyz();
  return matrix;
}

const Eigen::Matrix3d& xyzToLinearRgbMatrix() {
  static const Eigen::Matrix3d matrix = linearRgbToXyzMatrix().inverse();
  return matrix;
}

Eigen::Vector3d linearRgbToXyz(const Eigen::Vector3d& linear) {
  return linearRgbToXyzMatrix() * linear;
}

Eigen::Vector3d xyzToLinearRgb(const Eigen::Vector3d& xyz) {
  return xyzToLinearRgbMatrix() * xyz;
}

Eigen::Vector3d xyzToLab(const Eigen::Vector3d& xyz) {
  const Eigen::Vector3d& white = d65White();
  const double fx = labF(xyz.x() / white.x());
  const double fy = labF(xyz.y() / white.y());
  const double fz = labF(xyz.z() / white.z());
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

Eigen::Vector3d labToXyz(const Eigen::Vector3d& lab) {
  const double fy = (lab.x() + 16.0) / 116.0;
  const double fx = fy + lab.y() / 500.0;
  const double fz = fy - lab.z() / 200.0;
  // L* itself decides the branch for Y (CIE 15:2004), which keeps the inverse exact.
  const double y = lab.x() > kLabKappa * kLabEpsilon ? fy * fy * fy : lab.x() / kLabKappa;
  return d65White().cwiseProduct(Eigen::Vector3d(labFInverse(fx), y, labFInverse(fz)));
}

Eigen::Vector3d linearRgbToLab(const Eigen::Vector3d& linear) {
  return xyzToLab(linearRgbToXyz(linear));
}

Eigen::Vector3d labToLinearRgb(const Eigen::Vector3d& lab) {
  return xyzToLinearRgb(labToXyz(lab));
}

Eigen::Vector3d srgbToLab(const Eigen::Vector3d& srgb) {
  return linearRgbToLab(srgbToLinear(srgb));
}

Eigen::Vector3d labToSrgb(const Eigen::Vector3d& lab) {
  return linearToSrgb(labToLinearRgb(lab));
}

}  // namespace camctl
