#pragma once
// The virtual camera of each eye (thesis ch. 4 §2.1): focal length f and opening angle
// α. Eq. 3 assumes α is horizontal and measured without image shift; graphics APIs
// often give it vertically (OSG, DirectX), in which case eq. 3 yields the image height
// and the width needs the aspect ratio (the note after eq. 3). Both are supported.

namespace camctl {

struct VirtualCamera {
  enum class FovAxis { Horizontal, Vertical };

  double focalLength = 1.0;  // f, virtual units
  double fieldOfView = 0.0;  // α, radians, in (0, π)
  FovAxis fovAxis = FovAxis::Horizontal;
  double aspect = 1.0;  // image width / height; used for a vertical α only

  static VirtualCamera horizontal(double fieldOfView, double focalLength = 1.0);
  // e.g. osg::Camera::getProjectionMatrixAsPerspective's fovy (converted to radians).
  static VirtualCamera vertical(double fieldOfView, double aspect, double focalLength = 1.0);

  bool valid() const;
  // Throws camctl::Error naming the first bad field.
  void validate() const;

  // ch. 4 eq. 3: w_i = 2 f tan(α/2), times the aspect ratio for a vertical α.
  double imageWidth() const;
};

}  // namespace camctl
