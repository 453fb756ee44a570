#pragma once
// The two stereoscopic parameters the controller sets (thesis ch. 4 §2, Fig. 2c), plus
// what an off-axis (image-shift, never toe-in) rig needs to render them.
#include "camctl/stereo/VirtualCamera.h"

namespace camctl {

struct StereoParameters {
  double interaxial = 0.0;   // b: distance between the two cameras, virtual units
  double convergence = 0.0;  // c_cvg: distance at which the cameras' views converge
  // h (ch. 4 eq. 9/16): each camera's image window is shifted by h toward the other
  // camera (left camera to +x, right camera to -x), in image-plane units at distance f.
  double imageShift = 0.0;
  // h / w_i: the same shift as a fraction of the image width, independent of f. An
  // off-axis frustum [left, right] moves by sensorShift * (right - left).
  double sensorShift = 0.0;

  // Fills in the image and sensor shift of (b, c_cvg) for `camera`.
  static StereoParameters forCamera(const VirtualCamera& camera, double interaxial,
                                    double convergence);
  // b and c_cvg positive and finite (a converged rig with separated cameras).
  bool valid() const;
};

}  // namespace camctl
