#pragma once
// sRGB <-> linear RGB <-> CIE XYZ <-> CIE L*a*b*, all relative to the D65 white of sRGB.
// The thesis works in CIE Lab with the D65 standard illuminant so that Euclidean
// distances measure perceived color differences (ch. 5 §2). sRGB values are the encoded
// (gamma) values in [0, 1]; XYZ is scaled so that the white's Y is 1; L* is in [0, 100].
// The functions do not clamp: out-of-gamut colors pass through (negative linear RGB, L*
// beyond 100), so a round trip is exact for every finite color.
#include <Eigen/Core>

namespace camctl {

// sRGB transfer function (IEC 61966-2-1), one channel.
double srgbToLinear(double encoded);
double linearToSrgb(double linear);
Eigen::Vector3d srgbToLinear(const Eigen::Vector3d& srgb);
Eigen::Vector3d linearToSrgb(const Eigen::Vector3d& linear);

// Linear sRGB <-> XYZ. The matrix is derived from the sRGB primaries' chromaticities
// (0.64, 0.33), (0.30, 0.60), (0.15, 0.06) and the D65 white (0.3127, 0.3290), so that
// RGB (1, 1, 1) maps exactly to the white point below.
const Eigen::Matrix3d& linearRgbToXyzMatrix();
const Eigen::Matrix3d& xyzToLinearRgbMatrix();
// XYZ of the D65 white (Y = 1): (0.950456, 1, 1.089058).
const Eigen::Vector3d& d65White();
Eigen::Vector3d linearRgbToXyz(const Eigen::Vector3d& linear);
Eigen::Vector3d xyzToLinearRgb(const Eigen::Vector3d& xyz);

// XYZ <-> CIE 1976 L*a*b* with the exact CIE constants (216/24389, 24389/27).
Eigen::Vector3d xyzToLab(const Eigen::Vector3d& xyz);
Eigen::Vector3d labToXyz(const Eigen::Vector3d& lab);

// The compositions used everywhere else.
Eigen::Vector3d srgbToLab(const Eigen::Vector3d& srgb);
Eigen::Vector3d labToSrgb(const Eigen::Vector3d& lab);
Eigen::Vector3d linearRgbToLab(const Eigen::Vector3d& linear);
Eigen::Vector3d labToLinearRgb(const Eigen::Vector3d& lab);

}  // namespace camctl
