#pragma once
// StereoRig::GpuResident (thesis ch. 4 §5): stereo_update.frag runs Algorithm 1 on the GPU
// from the depth reduction's 1x1 min-max and the previous state texture; the eyes' vertex
// shader (stereo_eye.vert) reads the parameters: no CPU round trip. The eyes then shade
// with vertex colors (and texture unit 0 when textured); the subgraph's own programs are
// overridden. The rig falls back to CpuReadbackStereo while it has an explicit scene
// range or labels (both need the CPU).
#include <osg/Camera>
#include <osg/Image>
#include <osg/Program>
#include <osg/Texture2D>
#include <osg/Uniform>

#include "osgCamCtl/StereoTechnique.h"

namespace osgCamCtl {

class GpuResidentStereo : public StereoTechnique {
 public:
  GpuResidentStereo();
  GpuResidentStereo(const GpuResidentStereo& other,
                    const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY);
  META_Object(osgCamCtl, GpuResidentStereo);

  // Modulate the eyes' vertex color by texture unit 0.
  void setTextured(bool textured) { _textured->set(textured ? 1.0f : 0.0f); }
  bool getTextured() const;
  // Read the parameter texture back each frame, so the rig's getParameters() and
  // getPerceivedRange() report it.
  void setReadBackParameters(bool readBack);
  bool getReadBackParameters() const { return _parameterImage.valid(); }
  // The controller state, 3x1 RGBA32F (see shaders/stereo_update.frag).
  osg::Texture2D* getParameterTexture() const { return _parameterTexture.get(); }

  StereoRig::Computation computation() const override { return StereoRig::GpuResident; }
  int cullPasses(StereoRig& rig, osgUtil::CullVisitor& cv, const StereoFrame& frame,
                 int order) override;
  EyeShift eyeShift(const StereoRig&, const StereoFrame&) const override {
    return EyeShift::InShader;
  }
  void prepareEyes(StereoRig& rig) override;
  void releaseEyes(StereoRig& rig) override;
  void resetState() override { _stateDirty = true; }
  std::optional<camctl::StereoParameters> readParameters(const StereoRig& rig) const override;
  std::optional<camctl::DepthRange> readPerceivedRange() const override;

 protected:
  ~GpuResidentStereo() override = default;

 private:
  void init();
  void writeInitialState(const StereoRig& rig);
  void setUpUpdatePass(const StereoRig& rig, const StereoFrame& frame);

  osg::ref_ptr<osg::Program> _eyeProgram;
  osg::ref_ptr<osg::Uniform> _textured;
  osg::ref_ptr<osg::Texture2D> _parameterTexture;  // new state, read by the eyes
  osg::ref_ptr<osg::Texture2D> _previousTexture;   // previous state (copied back)
  osg::ref_ptr<osg::Image> _initialState;          // uploaded into _previousTexture on reset
  osg::ref_ptr<osg::Image> _parameterImage;        // read-back of _parameterTexture
  osg::ref_ptr<osg::Camera> _updateCamera;
  osg::ref_ptr<osg::Camera> _copyCamera;
  osg::ref_ptr<osg::StateSet> _updateState;
  bool _stateDirty = true;
};

}  // namespace osgCamCtl
