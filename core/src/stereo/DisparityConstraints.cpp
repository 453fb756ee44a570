#include "camctl/stereo/DisparityConstraints.h"

namespace camctl {

double interaxialForMaximumDisparity(double focalLength, double d2, double c2, double convergence) {
  return d2 * c2 * convergence / (focalLength * (c2 - convergence));  // ch. 4 eq. 20
}

double convergenceForMinimumDisparity(double c1, double c2, double d1, double d2) {
  return c1 * c2 * (d1 - d2) / (c1 * d1 - c2 * d2);  // ch. 4 eq. 22
}

double interaxialForDisparityRange(double focalLength, double c1, double c2, double d1, double d2) {
  return c1 * c2 * (d1 - d2) / (focalLength * (c1 - c2));  // ch. 4 eq. 29
}

}  // namespace camctl
