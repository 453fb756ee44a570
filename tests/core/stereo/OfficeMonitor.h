#pragma once
// ch. 4 Table 1: the office-monitor example used throughout the chapter.
#include "camctl/stereo/Display.h"
#include "camctl/stereo/StereoGeometry.h"
#include "camctl/stereo/VirtualCamera.h"

namespace camctl_test {

inline camctl::Display officeMonitor() {
  return {.name = "office monitor",
          .eyeSeparation = 6.5,    // d_e [cm]
          .viewerDistance = 70.0,  // d_v [cm]
          .screenWidth = 50.0};    // w_s [cm]
}

inline camctl::VirtualCamera officeCamera() {
  return camctl::VirtualCamera::horizontal(1.0472, 0.5);  // α [rad], f [virtual units]
}

inline camctl::StereoGeometry officeGeometry() {
  return camctl::StereoGeometry(officeMonitor(), officeCamera());
}

// b = 2.0, c_cvg = 120.0 [virtual units]
inline camctl::StereoParameters officeParameters() {
  return officeGeometry().parameters(2.0, 120.0);
}

}  // namespace camctl_test
