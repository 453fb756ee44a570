#pragma once
// StereoRig::Fixed: uncontrolled stereo with the constant (b, c_cvg) of
// StereoRig::setInitialParameters (mono without them). No depth measurement.
#include "osgCamCtl/StereoTechnique.h"

namespace osgCamCtl {

class FixedStereo : public StereoTechnique {
 public:
  FixedStereo() = default;
  FixedStereo(const FixedStereo& other, const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY)
      : StereoTechnique(other, copyop) {}
  META_Object(osgCamCtl, FixedStereo);

  StereoRig::Computation computation() const override { return StereoRig::Fixed; }
  bool measuresDepth(const StereoRig&) const override { return false; }
  void updateParameters(StereoRig& rig, const StereoFrame& frame) override;

 protected:
  ~FixedStereo() override = default;
};

}  // namespace osgCamCtl
