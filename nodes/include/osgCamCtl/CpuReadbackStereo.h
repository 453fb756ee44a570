#pragma once
// StereoRig::CpuReadback (the default, thesis ch. 4 §5): the 1x1 min-max of the depth
// reduction is read back right after it is drawn and camctl::StereoController runs in the
// left eye's initial draw callback, on the draw thread, before either eye draws; it writes
// the eye offset and frustum shift into the eyes' projection matrices of that frame
// (culled with the centre view, without side culling). So a frame's parameters come from
// that same frame's depth range: no frame of latency, at the cost of one GPU->CPU sync
// per frame. With an explicit scene range (nothing to wait for) or labels measured on the
// CPU it behaves like CpuPreviousFrameStereo for the parts that do not need the draw.
#include <deque>
#include <optional>

#include <osg/Matrix>
#include <osg/observer_ptr>

#include "osgCamCtl/StereoTechnique.h"

namespace osg {
class FrameStamp;
}

namespace osgCamCtl {

class CpuReadbackStereo : public StereoTechnique {
 public:
  CpuReadbackStereo() = default;
  CpuReadbackStereo(const CpuReadbackStereo& other,
                    const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY);
  META_Object(osgCamCtl, CpuReadbackStereo);

  StereoRig::Computation computation() const override { return StereoRig::CpuReadback; }
  bool readsDepthBack() const override { return true; }
  void updateParameters(StereoRig& rig, const StereoFrame& frame) override;
  EyeShift eyeShift(const StereoRig& rig, const StereoFrame& frame) const override;
  void eyesCulled(StereoRig& rig) override;
  void prepareEyes(StereoRig& rig) override;
  void releaseEyes(StereoRig& rig) override;

 protected:
  ~CpuReadbackStereo() override = default;

 private:
  class InFrameUpdate;
  class CaptureEyeProjection;
  // What the cull traversal of one frame hands to its draw (FIFO, so a draw thread
  // running one frame behind the cull thread still pairs them up).
  struct FrameRecord {
    camctl::StereoGeometry geometry;
    camctl::DepthRange target;
    unsigned int frame = 0;  // frame number of the cull
    double timeStep = 0.0;
    bool newFrame = false;
    osg::Matrixd view;
    osg::ref_ptr<osg::RefMatrix> projections[2];  // the eye stages' projections, patched
  };

  static bool inFrame(const StereoFrame& frame) { return frame.geometry && frame.measure; }
  void applyInFrame(StereoRig& rig, const osg::FrameStamp* stamp);  // draw thread

  std::optional<FrameRecord> _cullRecord;  // being filled by the eye cameras' cull
  std::deque<FrameRecord> _records;        // guarded by the rig's mutex
};

}  // namespace osgCamCtl
