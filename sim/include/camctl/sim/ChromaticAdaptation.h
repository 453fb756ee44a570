#pragma once
// Von Kries-type chromatic adaptation with the Bradford cone response matrix (Lam 1985, as
// used by ICC profiles and Lindbloom's tables): XYZ seen under one white → the
// corresponding XYZ under another. Used to bring the ColorChecker reference values, which
// are published for D50 (ICC's profile connection space), to camctl's D65 Lab (ch. 5 §2).
#include <Eigen/Core>

namespace camctl {

// The CIE D50 white of ICC (X, Y, Z) = (0.9642, 1, 0.8249).
const Eigen::Vector3d& d50White();

// M = B⁻¹ diag(B w_dst ./ B w_src) B with the Bradford matrix B: XYZ_dst = M XYZ_src. Maps
// the source white exactly onto the destination white. Whites must have Y > 0.
Eigen::Matrix3d bradfordAdaptation(const Eigen::Vector3d& sourceWhite,
                                   const Eigen::Vector3d& destinationWhite);

// CIE Lab relative to D50 ↔ XYZ under D50 (white Y = 1); D50 XYZ or Lab → D65 Lab through
// the Bradford adaptation.
Eigen::Vector3d labD50ToXyz(const Eigen::Vector3d& labD50);
Eigen::Vector3d xyzD50ToLab(const Eigen::Vector3d& xyzD50);
Eigen::Vector3d adaptLabD50ToD65(const Eigen::Vector3d& labD50);
Eigen::Vector3d xyzD50ToLabD65(const Eigen::Vector3d& xyzD50);

}  // namespace camctl
