#include "osgCamCtl/CpuReadbackStereo.h"

#include <osg/Notify>
#include <osgUtil/CullVisitor>

#include <algorithm>
#include <exception>

#include "FullScreenPass.h"

namespace osgCamCtl {

namespace {

// The eye offset and frustum shift of one eye (ch. 4 eq. 9) as a change of projection:
// view * T(∓b/2) * P * S equals view * (T(∓b/2) * P * S), so the centre view stays the
// eye's view and the whole stereo part goes into the projection.
osg::Matrixd eyeProjection(const osg::Matrixd& projection, const camctl::StereoParameters& stereo,
                           double sign) {
  osg::Matrixd shift;  // clip.x += sign * 2 s * clip.w
  shift(3, 0) = sign * 2.0 * stereo.sensorShift;
  return osg::Matrixd::translate(-sign * 0.5 * stereo.interaxial, 0.0, 0.0) * projection * shift;
}

}  // namespace

// The left eye camera's initial draw callback. By the time the left eye's render stage
// starts, the pre-pass and the reduction of the same frame have drawn and their 1x1
// result has been read back (glReadPixels at the end of the last reduction stage): run
// the controller on it and patch the eyes' projections of this frame.
class CpuReadbackStereo::InFrameUpdate : public osg::Camera::DrawCallback {
 public:
  InFrameUpdate(CpuReadbackStereo* technique, StereoRig* rig) : _technique(technique), _rig(rig) {}
  void operator()(osg::RenderInfo& renderInfo) const override {
    osg::ref_ptr<CpuReadbackStereo> technique;
    osg::ref_ptr<StereoRig> rig;
    const osg::State* state = renderInfo.getState();
    if (_technique.lock(technique) && _rig.lock(rig))
      technique->applyInFrame(*rig, state ? state->getFrameStamp() : nullptr);
  }

 private:
  osg::observer_ptr<CpuReadbackStereo> _technique;
  osg::observer_ptr<StereoRig> _rig;
};

// Records the projection matrix an eye camera's render leaves will use (the RefMatrix the
// cull visitor pushed for the camera; near/far clamping later changes it in place), then
// culls the rig's children.
class CpuReadbackStereo::CaptureEyeProjection : public osg::NodeCallback {
 public:
  CaptureEyeProjection(CpuReadbackStereo* technique, StereoRig* rig, int eye)
      : _technique(technique), _eye(eye) {
    setNestedCallback(new detail::CullSubjectChildren(rig));
  }
  void operator()(osg::Node* node, osg::NodeVisitor* nv) override {
    osgUtil::CullVisitor* cv = nv->asCullVisitor();
    osg::ref_ptr<CpuReadbackStereo> technique;
    if (cv && _technique.lock(technique) && technique->_cullRecord)
      technique->_cullRecord->projections[_eye] = cv->getProjectionMatrix();
    traverse(node, nv);
  }

 private:
  osg::observer_ptr<CpuReadbackStereo> _technique;
  int _eye;
};

CpuReadbackStereo::CpuReadbackStereo(const CpuReadbackStereo& other, const osg::CopyOp& copyop)
    : StereoTechnique(other, copyop) {}

void CpuReadbackStereo::updateParameters(StereoRig& rig, const StereoFrame& frame) {
  if (inFrame(frame)) {
    // The controller runs in this frame's draw, between the reduction and the eyes.
    _cullRecord.emplace(FrameRecord{.geometry = *frame.geometry,
                                    .target = frame.target,
                                    .frame = frame.frame,
                                    .timeStep = frame.timeStep,
                                    .newFrame = frame.newFrame,
                                    .view = frame.view,
                                    .projections = {}});
  } else if (frame.newFrame) {
    // An explicit scene range: nothing to wait for.
    const std::lock_guard<std::mutex> lock(mutex(rig));
    updateController(rig, *frame.geometry, frame.target, frame.timeStep);
  }
}

StereoTechnique::EyeShift CpuReadbackStereo::eyeShift(const StereoRig&,
                                                      const StereoFrame& frame) const {
  return inFrame(frame) ? EyeShift::InDraw : EyeShift::AtCull;
}

void CpuReadbackStereo::eyesCulled(StereoRig& rig) {
  if (!_cullRecord) return;
  const std::lock_guard<std::mutex> lock(mutex(rig));
  // A frame culled but never drawn must not pile up records.
  constexpr std::size_t kMaxPendingFrames = 4;
  while (_records.size() >= kMaxPendingFrames) _records.pop_front();
  _records.push_back(std::move(*_cullRecord));
  _cullRecord.reset();
}

void CpuReadbackStereo::prepareEyes(StereoRig& rig) {
  for (int eye = 0; eye < 2; ++eye)
    rig.getEyeCamera(StereoRig::Eye(eye))
        ->setCullCallback(new CaptureEyeProjection(this, &rig, eye));
  rig.getEyeCamera(StereoRig::Left)->setInitialDrawCallback(new InFrameUpdate(this, &rig));
}

void CpuReadbackStereo::releaseEyes(StereoRig& rig) {
  for (int eye = 0; eye < 2; ++eye)
    rig.getEyeCamera(StereoRig::Eye(eye))->setCullCallback(new detail::CullSubjectChildren(&rig));
  rig.getEyeCamera(StereoRig::Left)->setInitialDrawCallback(nullptr);
}

void CpuReadbackStereo::applyInFrame(StereoRig& rig, const osg::FrameStamp* stamp) {
  const std::lock_guard<std::mutex> lock(mutex(rig));
  if (_records.empty()) return;  // not an in-frame frame (explicit range, orthographic)
  // The record of the frame being drawn; records of frames culled but never drawn before
  // it are dropped (their matrices belong to the cull visitor's pool again). Without a
  // matching frame number the oldest record is this draw's (cull and draw alternate).
  if (stamp) {
    const auto match = std::find_if(_records.begin(), _records.end(), [&](const FrameRecord& r) {
      return r.frame == stamp->getFrameNumber();
    });
    if (match != _records.end()) _records.erase(_records.begin(), match);
  }
  FrameRecord record = std::move(_records.front());
  _records.pop_front();
  // ch. 4 Algorithm 1 on this frame's min-max (read back at the end of the reduction).
  // An exception must not leave the draw traversal: keep the previous parameters.
  try {
    if (record.newFrame) updateController(rig, record.geometry, record.target, record.timeStep);
  } catch (const std::exception& error) {
    OSG_WARN << "StereoRig: controller update failed, keeping the previous parameters: "
             << error.what() << std::endl;
  }
  const camctl::StereoParameters& stereo = parameters(rig);
  for (int eye = 0; eye < 2; ++eye) {
    osg::RefMatrix* projection = record.projections[eye].get();
    if (!projection) continue;
    if (stereo.valid()) projection->set(eyeProjection(*projection, stereo, eye == 0 ? -1.0 : 1.0));
    setEyeMatrices(rig, StereoRig::Eye(eye), record.view, *projection);
  }
}

}  // namespace osgCamCtl
