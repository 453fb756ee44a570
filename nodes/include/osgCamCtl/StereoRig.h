#pragma once
// StereoRig: renders its subgraph for two eyes with image-shift convergence (thesis ch. 4
// §2, Fig. 2c: parallel sensors, off-axis frusta shifted by h = f b / (2 c_cvg), eq. 9;
// never toe-in), from the view and projection of the camera that culls it, and keeps the
// perceived depth inside a target range on a given display with the temporal
// controller of Algorithm 1 (camctl::StereoController).
//
// Each frame: a DepthRangePass measures the scene depth range [c1, c2] of the subgraph
// (unless it is set explicitly), the controller finds (b, c_cvg), two PRE_RENDER cameras
// render the eyes into textures, and a full-screen pass composes the output layout.
// The passes of one frame, in render order (ch. 4 §5, Fig. 12):
//   1. depth-only pre-pass of the centre view (the culling camera's view and frustum),
//   2. min-max reduction to 1x1 (DepthRangePass), 3. controller update, 4. the two eyes.
// Where and when the controller runs is the rig's StereoTechnique, one per Computation
// (the osgShadow pattern: ShadowedScene + ShadowTechnique):
//   CpuReadback (default, CpuReadbackStereo): the same frame's min-max read back, the
//     controller in the draw before the eyes; no frame of latency, one GPU->CPU sync.
//     Works with any subgraph state; labels (per-node-mask ranges, Fig. 15) need it.
//   CpuPreviousFrame (CpuPreviousFrameStereo): the controller in the cull on the previous
//     frame's min-max (one frame of latency).
//   GpuResident (GpuResidentStereo): Algorithm 1 in a shader, the eyes' vertex shader
//     reads the parameters; no CPU round trip; the subgraph's own programs are overridden.
//   Fixed (FixedStereo): constant (b, c_cvg) from setInitialParameters.
// Nested cameras and osg::Projection nodes inside the subgraph keep their own
// projections (no stereo).
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include <osg/Camera>
#include <osg/Group>
#include <osg/Image>
#include <osg/Texture2D>

#include "camctl/stereo/DepthRange.h"
#include "camctl/stereo/Display.h"
#include "camctl/stereo/StereoController.h"
#include "camctl/stereo/StereoGeometry.h"
#include "camctl/stereo/StereoParameters.h"
#include "osgCamCtl/DepthRangePass.h"
#include "osgCamCtl/TargetRangeTrack.h"

namespace osgUtil {
class CullVisitor;
}

namespace osgCamCtl {

class GpuResidentStereo;
class StereoTechnique;
struct StereoFrame;

class StereoRig : public osg::Group {
 public:
  enum Output { Anaglyph, SideBySide, TopBottom, Separate };
  enum Computation { CpuReadback, GpuResident, Fixed, CpuPreviousFrame };
  enum Adaptation { Adaptive, FailSafe };  // camctl::StereoController::Mode
  enum Eye { Left = 0, Right = 1 };

  // A labelled part of the scene (node mask) that should appear in its own target range.
  struct Label {
    unsigned int nodeMask = 0;
    camctl::DepthRange targetRange;
    double weight = 1.0;
  };

  // Display::pc() and its comfort range.
  StereoRig();
  // Throws camctl::Error for an invalid display or target range.
  StereoRig(const camctl::Display& display, const camctl::DepthRange& targetRange);
  StereoRig(const StereoRig& other, const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY);
  META_Node(osgCamCtl, StereoRig);

  // --- viewing conditions and goal (throw camctl::Error for bad values) ---------------
  void setDisplay(const camctl::Display& display);
  const camctl::Display& getDisplay() const { return _display; }
  // [z1, z2] perceived depth around the screen: -d_v < z1 < z2 < infinity.
  void setTargetRange(const camctl::DepthRange& range);
  const camctl::DepthRange& getTargetRange() const { return _targetRange; }
  // Key-framed target range (§6.2), evaluated at the frame's simulation time; overrides
  // getTargetRange() while set. nullptr removes it.
  void setTargetRangeTrack(TargetRangeTrack* track) { _track = track; }
  TargetRangeTrack* getTargetRangeTrack() { return _track.get(); }
  const TargetRangeTrack* getTargetRangeTrack() const { return _track.get(); }
  // v of eq. 30, display units per second (> 0; +infinity: per-frame solution).
  void setVelocity(double velocity);
  double getVelocity() const { return _velocity; }
  void setAdaptation(Adaptation adaptation);
  Adaptation getAdaptation() const { return _adaptation; }
  // Starting (fail-safe: tuned; Fixed: constant) parameters b, c_cvg; both > 0.
  void setInitialParameters(double interaxial, double convergence);
  void clearInitialParameters();
  std::optional<camctl::StereoParameters> getInitialParameters() const { return _initial; }

  // --- scene depth -----------------------------------------------------------------------
  // An explicit scene range replaces the measurement (runs the controller on the CPU).
  void setSceneRange(const camctl::DepthRange& range);  // 0 < c1 < c2 < infinity
  void clearSceneRange() { _sceneRange.reset(); }
  std::optional<camctl::DepthRange> getSceneRange() const { return _sceneRange; }
  // The environment's depth pass (resolution, clip range, traversal mask); nullptr
  // installs a default one. Its children are not used: it measures the rig's children.
  void setDepthRangePass(DepthRangePass* pass);
  DepthRangePass* getDepthRangePass() { return _depthPass.get(); }
  const DepthRangePass* getDepthRangePass() const { return _depthPass.get(); }
  // Labels (CpuReadback only): the scene range of the nodes matching `nodeMask` should
  // appear in `targetRange`; solved with the environment range by camctl::
  // StereoConstraintSolver in the least-squares sense each frame (no interpolation).
  void addLabel(unsigned int nodeMask, const camctl::DepthRange& targetRange, double weight = 1.0);
  void clearLabels();
  const std::vector<Label>& getLabels() const { return _labels; }
  void setEnvironmentWeight(double weight);
  double getEnvironmentWeight() const { return _environmentWeight; }

  // --- rendering ---------------------------------------------------------------------------
  void setOutput(Output output) { _output = output; }
  Output getOutput() const { return _output; }
  // The computation mode: selects the rig's technique of that kind (see above).
  void setComputation(Computation computation) { _computation = computation; }
  Computation getComputation() const { return _computation; }
  // The technique of the current computation mode. setTechnique replaces the rig's
  // technique of technique->computation() and selects that mode; nullptr restores the
  // default technique of the current mode.
  void setTechnique(StereoTechnique* technique);
  StereoTechnique* getTechnique() { return _techniques[_computation].get(); }
  const StereoTechnique* getTechnique() const { return _techniques[_computation].get(); }
  // GpuResident: modulate the vertex color by texture unit 0 (GpuResidentStereo).
  void setGpuTextured(bool textured);
  bool getGpuTextured() const;
  // Read both eye images back every frame (getEyeImage); Separate output's CPU side.
  void setReadBackEyes(bool readBack);
  bool getReadBackEyes() const { return _readBackEyes; }
  // GpuResident: read the parameter texture back so getParameters() reports it.
  void setReadBackParameters(bool readBack);
  bool getReadBackParameters() const;

  // --- results -----------------------------------------------------------------------------
  // The parameters the eyes used in the last frame (CpuReadback: the last drawn frame;
  // CpuPreviousFrame, Fixed: the last culled frame; GpuResident: those read back after
  // the last frame, when setReadBackParameters(true); else zero).
  camctl::StereoParameters getParameters() const;
  // The scene range the controller used last, and its perceived range (eq. 11).
  std::optional<camctl::DepthRange> getLastSceneRange() const;
  camctl::DepthRange getPerceivedRange() const;
  // The view and projection matrices each eye drew with in the last frame (CpuReadback:
  // the eye offset folded into the projection, the view is the centre view).
  osg::Matrixd getEyeViewMatrix(Eye eye) const;
  osg::Matrixd getEyeProjectionMatrix(Eye eye) const;
  // The stereo geometry of the last frame (display + the culling camera's projection).
  std::optional<camctl::StereoGeometry> getGeometry() const { return _geometry; }
  osg::Texture2D* getEyeTexture(Eye eye) const { return _eyeTextures[eye].get(); }
  osg::Image* getEyeImage(Eye eye) const { return _eyeImages[eye].get(); }
  osg::Camera* getEyeCamera(Eye eye) const { return _eyeCameras[eye].get(); }
  // GpuResident state, 3x1 RGBA32F (see shaders/stereo_update.frag).
  osg::Texture2D* getParameterTexture() const;
  // The controller of the CPU modes (nullptr before the first frame). CpuReadback updates
  // it on the draw thread: read it between frames.
  const camctl::StereoController* getController() const { return _controller.get(); }

  // Forget the controller state (back to the initial parameters or to snapping).
  void resetController();

  void traverse(osg::NodeVisitor& nv) override;

 protected:
  ~StereoRig() override;

 private:
  friend class StereoTechnique;  // the controller state, for the techniques

  void init();
  void cull(osgUtil::CullVisitor& cv);
  void cullEyes(osgUtil::CullVisitor& cv, StereoTechnique& technique, const StereoFrame& frame,
                int order);
  void updateEyeTargets(int width, int height);
  // The technique that runs this frame: GpuResident needs the CPU for an explicit scene
  // range or labels and falls back to CpuReadback then.
  StereoTechnique& activeTechnique();
  GpuResidentStereo& gpuTechnique() const;
  // Call with _mutex held.
  void updateCpuParameters(const camctl::StereoGeometry& geometry, const camctl::DepthRange& target,
                           double timeStep);
  camctl::StereoController& controllerFor(const camctl::StereoGeometry& geometry,
                                          const camctl::DepthRange& target);

  // settings
  camctl::Display _display;
  camctl::DepthRange _targetRange;
  osg::ref_ptr<TargetRangeTrack> _track;
  double _velocity = 10.0;
  Adaptation _adaptation = Adaptive;
  std::optional<camctl::StereoParameters> _initial;
  std::optional<camctl::DepthRange> _sceneRange;
  osg::ref_ptr<DepthRangePass> _depthPass;
  std::vector<Label> _labels;
  std::vector<osg::ref_ptr<DepthRangePass>> _labelPasses;
  double _environmentWeight = 1.0;
  Output _output = Anaglyph;
  Computation _computation = CpuReadback;
  bool _readBackEyes = false;
  // One technique per Computation, indexed by it.
  osg::ref_ptr<StereoTechnique> _techniques[4];

  // state
  std::unique_ptr<camctl::StereoController> _controller;
  double _controllerFovy = 0.0, _controllerAspect = 0.0;
  camctl::StereoParameters _parameters;
  std::optional<camctl::DepthRange> _lastSceneRange;
  std::optional<camctl::StereoGeometry> _geometry;
  unsigned int _lastFrame = ~0u;
  double _lastTime = 0.0;
  bool _haveTime = false;
  osg::ref_ptr<StereoTechnique> _builtTechnique;  // the one the eye cameras are set up for
  // Guards the controller, _parameters, _lastSceneRange and the eye matrices (CpuReadback
  // updates them on the draw thread).
  mutable std::mutex _mutex;
  osg::Matrixd _eyeView[2], _eyeProjection[2];

  // rendering
  osg::ref_ptr<osg::Camera> _eyeCameras[2];
  osg::ref_ptr<osg::Texture2D> _eyeTextures[2];
  osg::ref_ptr<osg::Image> _eyeImages[2];
  osg::ref_ptr<osg::Uniform> _eyeSign[2];
  int _eyeWidth = 0, _eyeHeight = 0;
  osg::ref_ptr<osg::Camera> _composite;
  osg::ref_ptr<osg::Uniform> _layout;
};

}  // namespace osgCamCtl
