#include "osgCamCtl/CpuPreviousFrameStereo.h"

namespace osgCamCtl {

void CpuPreviousFrameStereo::updateParameters(StereoRig& rig, const StereoFrame& frame) {
  if (!frame.newFrame) return;  // a second view of the same frame keeps its parameters
  const std::lock_guard<std::mutex> lock(mutex(rig));
  updateController(rig, *frame.geometry, frame.target, frame.timeStep);
}

}  // namespace osgCamCtl
