#include "camctl/stereo/StereoParameters.h"

#include "StereoChecks.h"

namespace camctl {

StereoParameters StereoParameters::forCamera(const VirtualCamera& camera, double interaxial,
                                             double convergence) {
  StereoParameters stereo{.interaxial = interaxial, .convergence = convergence};
  stereo.imageShift = camera.focalLength * interaxial / (2.0 * convergence);  // ch. 4 eq. 9
  stereo.sensorShift = stereo.imageShift / camera.imageWidth();
  return stereo;
}

bool StereoParameters::valid() const {
  return stereo_checks::positiveFinite(interaxial) && stereo_checks::positiveFinite(convergence);
}

}  // namespace camctl
