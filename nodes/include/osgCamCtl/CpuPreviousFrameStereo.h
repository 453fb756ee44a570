#pragma once
// StereoRig::CpuPreviousFrame (thesis ch. 4 §5): camctl::StereoController runs in the cull
// traversal on the min-max read back in the previous frame, and the rig sets the eye
// matrices there. One frame of latency (geometry entering the view is seen one frame
// late), but no draw-thread callback and no wait for this frame's reduction.
#include "osgCamCtl/StereoTechnique.h"

namespace osgCamCtl {

class CpuPreviousFrameStereo : public StereoTechnique {
 public:
  CpuPreviousFrameStereo() = default;
  CpuPreviousFrameStereo(const CpuPreviousFrameStereo& other,
                         const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY)
      : StereoTechnique(other, copyop) {}
  META_Object(osgCamCtl, CpuPreviousFrameStereo);

  StereoRig::Computation computation() const override { return StereoRig::CpuPreviousFrame; }
  bool readsDepthBack() const override { return true; }
  void updateParameters(StereoRig& rig, const StereoFrame& frame) override;

 protected:
  ~CpuPreviousFrameStereo() override = default;
};

}  // namespace osgCamCtl
