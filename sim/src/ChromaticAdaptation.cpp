#include "camctl/sim/ChromaticAdaptation.h"

#include <Eigen/LU>

#include "camctl/color/ColorSpace.h"

namespace camctl {

namespace {

const Eigen::Matrix3d& bradfordMatrix() {
  static const Eigen::Matrix3d matrix = [] {
    Eigen::Matrix3d m;
    m << 0.8951, 0.2664, -0.1614,  //
        -0.7502, 1.7135, 0.0367,   //
        0.0389, -0.0685, 1.0296;
    return m;
  }();
  return matrix;
}

}  // namespace

const Eigen::Vector3d& d50White() {
  static const Eigen::Vector3d white(0.9642, 1.0, 0.8249);
  return white;
}

Eigen::Matrix3d bradfordAdaptation(const Eigen::Vector3d& sourceWhite,
                                   const Eigen::Vector3d& destinationWhite) {
  const Eigen::Matrix3d& b = bradfordMatrix();
  const Eigen::Vector3d source = b * sourceWhite;
  const Eigen::Vector3d destination = b * destinationWhite;
  return b.inverse() * destination.cwiseQuotient(source).asDiagonal() * b;
}

// camctl's xyzToLab/labToXyz are relative to D65; Lab depends on XYZ only through the
// ratios X/Xn, Y/Yn, Z/Zn, so rescaling by the whites' ratio gives the D50-relative forms.
Eigen::Vector3d labD50ToXyz(const Eigen::Vector3d& labD50) {
  return labToXyz(labD50).cwiseProduct(d50White()).cwiseQuotient(d65White());
}

Eigen::Vector3d xyzD50ToLab(const Eigen::Vector3d& xyzD50) {
  return xyzToLab(xyzD50.cwiseQuotient(d50White()).cwiseProduct(d65White()));
}

Eigen::Vector3d xyzD50ToLabD65(const Eigen::Vector3d& xyzD50) {
  static const Eigen::Matrix3d adaptation = bradfordAdaptation(d50White(), d65White());
  return xyzToLab(adaptation * xyzD50);
}

Eigen::Vector3d adaptLabD50ToD65(const Eigen::Vector3d& labD50) {
  return xyzD50ToLabD65(labD50ToXyz(labD50));
}

}  // namespace camctl
