#pragma once
// StereoTechnique: how a StereoRig computes its stereo parameters each frame (thesis ch. 4
// §5), one subclass per StereoRig::Computation, as osgShadow's ShadowedScene delegates to
// a ShadowTechnique. The rig does what every mode shares (eye targets, the depth pre-pass
// and its reduction, the two eye cameras, the composite); its technique decides
//   - whether the depth passes run and are read back to the CPU,
//   - where the controller (Algorithm 1) runs: in the cull (CpuPreviousFrameStereo,
//     FixedStereo), in the draw before the eyes (CpuReadbackStereo) or on the GPU
//     (GpuResidentStereo, its own passes after the reduction),
//   - and so where the eyes get their offset and frustum shift: set by the rig at cull
//     time, patched into the eyes' projections in the draw, or applied by the eyes' shader.
//
//   rig->setTechnique(new osgCamCtl::GpuResidentStereo);  // or setComputation(GpuResident)
#include <mutex>
#include <optional>

#include <osg/Matrixd>
#include <osg/Object>

#include "camctl/stereo/DepthRange.h"
#include "camctl/stereo/StereoGeometry.h"
#include "camctl/stereo/StereoParameters.h"
#include "osgCamCtl/StereoRig.h"

namespace osgUtil {
class CullVisitor;
}

namespace osgCamCtl {

// What the rig's cull traversal found out about one frame, for its technique.
struct StereoFrame {
  const camctl::StereoGeometry* geometry = nullptr;  // nullptr: orthographic, drawn mono
  camctl::DepthRange target;                         // fixed or key-framed target range
  osg::Matrixd view, projection;                     // of the camera culling the rig
  unsigned int frame = 0;                            // frame number
  double timeStep = 0.0;                             // simulation time since the last frame
  bool newFrame = false;                             // first cull of this frame number
  bool measure = false;                              // the depth passes run this frame
};

class StereoTechnique : public osg::Object {
 public:
  // Where the eyes of a frame get their offset ∓b/2 and frustum shift (ch. 4 eq. 9).
  enum class EyeShift {
    AtCull,    // the rig sets them from the rig's parameters when it culls the eyes
    InDraw,    // the technique patches the eyes' projections in the draw traversal
    InShader,  // the eyes' vertex shader applies them (centre view at cull)
  };

  StereoTechnique() = default;
  StereoTechnique(const StereoTechnique& other, const osg::CopyOp& copyop)
      : osg::Object(other, copyop) {}

  // The StereoRig::Computation value this technique implements.
  virtual StereoRig::Computation computation() const = 0;

  // --- per frame, called by the rig's cull in this order ---------------------------------
  // Whether the depth pre-pass and reduction run (default: unless the rig has an explicit
  // scene range), and whether their result is read back to the CPU.
  virtual bool measuresDepth(const StereoRig& rig) const { return !rig.getSceneRange(); }
  virtual bool readsDepthBack() const { return false; }
  // Perspective frames: the controller step before the passes are culled.
  virtual void updateParameters(StereoRig&, const StereoFrame&) {}
  // Perspective frames: the technique's own render passes after the depth reduction,
  // render orders from `order` on; returns the next free order.
  virtual int cullPasses(StereoRig&, osgUtil::CullVisitor&, const StereoFrame&, int order) {
    return order;
  }
  virtual EyeShift eyeShift(const StereoRig&, const StereoFrame&) const { return EyeShift::AtCull; }
  // After both eyes are culled.
  virtual void eyesCulled(StereoRig&) {}

  // --- set-up and results ----------------------------------------------------------------
  // The rig's eye cameras (new ones after a resize) start or stop using this technique.
  virtual void prepareEyes(StereoRig&) {}
  virtual void releaseEyes(StereoRig&) {}
  // The controller state is forgotten (new display, initial parameters, adaptation).
  virtual void resetState() {}
  // Results the technique holds itself (GPU state); nullopt: the rig's CPU results.
  virtual std::optional<camctl::StereoParameters> readParameters(const StereoRig&) const {
    return std::nullopt;
  }
  virtual std::optional<camctl::DepthRange> readPerceivedRange() const { return std::nullopt; }

 protected:
  ~StereoTechnique() override = default;

  // The rig's CPU controller state, for the subclasses. The mutex guards the controller,
  // the rig's parameters and its eye matrices; the other three need it held.
  static std::mutex& mutex(StereoRig& rig) { return rig._mutex; }
  static void updateController(StereoRig& rig, const camctl::StereoGeometry& geometry,
                               const camctl::DepthRange& target, double timeStep) {
    rig.updateCpuParameters(geometry, target, timeStep);
  }
  static camctl::StereoParameters& parameters(StereoRig& rig) { return rig._parameters; }
  static void setEyeMatrices(StereoRig& rig, StereoRig::Eye eye, const osg::Matrixd& view,
                             const osg::Matrixd& projection) {
    rig._eyeView[eye] = view;
    rig._eyeProjection[eye] = projection;
  }
};

}  // namespace osgCamCtl
