#include "osgCamCtl/FixedStereo.h"

namespace osgCamCtl {

void FixedStereo::updateParameters(StereoRig& rig, const StereoFrame& frame) {
  const std::optional<camctl::StereoParameters> initial = rig.getInitialParameters();
  const std::lock_guard<std::mutex> lock(mutex(rig));
  // The shifts of ch. 4 eq. 9 follow the frame's projection (zoom changes w_i).
  parameters(rig) = initial ? frame.geometry->parameters(initial->interaxial, initial->convergence)
                            : camctl::StereoParameters{};
}

}  // namespace osgCamCtl
