#include "camctl/stereo/VirtualCamera.h"

#include <cmath>
#include <numbers>

#include "StereoChecks.h"

namespace camctl {

using stereo_checks::positiveFinite;

VirtualCamera VirtualCamera::horizontal(double fieldOfView, double focalLength) {
  VirtualCamera camera{.focalLength = focalLength, .fieldOfView = fieldOfView};
  camera.validate();
  return camera;
}

VirtualCamera VirtualCamera::vertical(double fieldOfView, double aspect, double focalLength) {
  VirtualCamera camera{.focalLength = focalLength,
                       .fieldOfView = fieldOfView,
                       .fovAxis = FovAxis::Vertical,
                       .aspect = aspect};
  camera.validate();
  return camera;
}

bool VirtualCamera::valid() const {
  return positiveFinite(focalLength) && positiveFinite(fieldOfView) &&
         fieldOfView < std::numbers::pi && positiveFinite(aspect);
}

void VirtualCamera::validate() const {
  stereo_checks::requirePositive("VirtualCamera", "focal length f", focalLength);
  if (!(positiveFinite(fieldOfView) && fieldOfView < std::numbers::pi))
    throw stereo_checks::error("VirtualCamera: opening angle must lie in (0, pi) radians (got ",
                               fieldOfView, ")");
  stereo_checks::requirePositive("VirtualCamera", "aspect ratio", aspect);
}

double VirtualCamera::imageWidth() const {
  const double extent = 2.0 * focalLength * std::tan(0.5 * fieldOfView);  // ch. 4 eq. 3
  return fovAxis == FovAxis::Horizontal ? extent : extent * aspect;
}

}  // namespace camctl
