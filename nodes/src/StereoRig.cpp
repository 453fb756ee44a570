#include "osgCamCtl/StereoRig.h"

#include <osg/Notify>
#include <osgUtil/CullVisitor>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "FullScreenPass.h"
#include "camctl/Error.h"
#include "camctl/stereo/StereoConstraintSolver.h"
#include "osgCamCtl/ShaderSource.h"

namespace osgCamCtl {

namespace {

constexpr int kParameterTexels = 3;  // see shaders/stereo_update.frag
constexpr int kParameterUnit = 7;    // texture unit of the parameter texture in the eyes
constexpr float kGpuInfinity = 1e30f;

std::string describeRange(const camctl::DepthRange& range) {
  std::ostringstream out;
  out << '[' << range.near << ", " << range.far << ']';
  return out.str();
}

bool validTarget(const camctl::Display& display, const camctl::DepthRange& range) {
  return range.ordered() && range.near > -display.viewerDistance;
}

osg::ref_ptr<osg::Texture2D> colorTexture(int width, int height) {
  osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D;
  texture->setTextureSize(width, height);
  texture->setInternalFormat(GL_RGBA8);
  texture->setSourceFormat(GL_RGBA);
  texture->setSourceType(GL_UNSIGNED_BYTE);
  texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR);
  texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
  texture->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
  texture->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
  texture->setResizeNonPowerOfTwoHint(false);
  return texture;
}

// The virtual camera of ch. 4 §2.1 from an OSG perspective projection (vertical angle,
// aspect of the frustum; exact image width f (right - left) / near also off-axis).
bool cameraOf(const osg::Matrixd& projection, camctl::VirtualCamera& camera) {
  if (projection(0, 3) == 0.0 && projection(1, 3) == 0.0 && projection(2, 3) == 0.0)
    return false;  // orthographic: no perspective stereo
  double left = 0, right = 0, bottom = 0, top = 0, zNear = 0, zFar = 0;
  if (!projection.getFrustum(left, right, bottom, top, zNear, zFar)) return false;
  if (!(zNear > 0.0 && right > left && top > bottom)) return false;
  camera = camctl::VirtualCamera{.focalLength = 1.0,
                                 .fieldOfView = 2.0 * std::atan((top - bottom) / (2.0 * zNear)),
                                 .fovAxis = camctl::VirtualCamera::FovAxis::Vertical,
                                 .aspect = (right - left) / (top - bottom)};
  return camera.valid();
}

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

// CpuReadback: the left eye camera's initial draw callback. By the time the left eye's
// render stage starts, the pre-pass and the reduction of the same frame have drawn and
// their 1x1 result has been read back (glReadPixels at the end of the last reduction
// stage): run the controller on it and patch the eyes' projections of this frame.
class StereoRig::InFrameUpdate : public osg::Camera::DrawCallback {
 public:
  explicit InFrameUpdate(StereoRig* rig) : _rig(rig) {}
  void operator()(osg::RenderInfo& renderInfo) const override {
    osg::ref_ptr<StereoRig> rig;
    const osg::State* state = renderInfo.getState();
    if (_rig.lock(rig)) rig->applyInFrame(state ? state->getFrameStamp() : nullptr);
  }

 private:
  osg::observer_ptr<StereoRig> _rig;
};

// CpuReadback: records the projection matrix an eye camera's render leaves will use (the
// RefMatrix the cull visitor pushed for the camera; near/far clamping later changes it in
// place), then culls the rig's children.
class StereoRig::CaptureEyeProjection : public osg::NodeCallback {
 public:
  CaptureEyeProjection(StereoRig* rig, int eye) : _rig(rig), _eye(eye) {
    setNestedCallback(new detail::CullSubjectChildren(rig));
  }
  void operator()(osg::Node* node, osg::NodeVisitor* nv) override {
    osgUtil::CullVisitor* cv = nv->asCullVisitor();
    osg::ref_ptr<StereoRig> rig;
    if (cv && _rig.lock(rig) && rig->_cullRecord)
      rig->_cullRecord->projections[_eye] = cv->getProjectionMatrix();
    traverse(node, nv);
  }

 private:
  osg::observer_ptr<StereoRig> _rig;
  int _eye;
};

StereoRig::StereoRig() : _display(camctl::Display::pc()), _targetRange(_display.comfortRange) {
  init();
}

StereoRig::StereoRig(const camctl::Display& display, const camctl::DepthRange& targetRange) {
  setDisplay(display);
  setTargetRange(targetRange);
  init();
}

StereoRig::StereoRig(const StereoRig& other, const osg::CopyOp& copyop)
    : osg::Group(other, copyop),
      _display(other._display),
      _targetRange(other._targetRange),
      _track(other._track),
      _velocity(other._velocity),
      _adaptation(other._adaptation),
      _initial(other._initial),
      _sceneRange(other._sceneRange),
      _environmentWeight(other._environmentWeight),
      _output(other._output),
      _computation(other._computation),
      _gpuTextured(other._gpuTextured),
      _readBackEyes(other._readBackEyes),
      _readBackParameters(other._readBackParameters) {
  init();
  if (other._depthPass) _depthPass = new DepthRangePass(*other._depthPass, copyop);
  for (const Label& label : other._labels)
    addLabel(label.nodeMask, label.targetRange, label.weight);
}

StereoRig::~StereoRig() = default;

void StereoRig::init() {
  if (!_depthPass) _depthPass = new DepthRangePass;
  _depthPass->setDrawChildren(false);
  _eyeSign[Left] = new osg::Uniform("camctl_eyeSign", -1.0f);
  _eyeSign[Right] = new osg::Uniform("camctl_eyeSign", 1.0f);
  _textured = new osg::Uniform("camctl_textured", 0.0f);
  _eyeProgram = new osg::Program;
  _eyeProgram->setName("StereoRig eye");
  _eyeProgram->addShader(loadShader(osg::Shader::VERTEX, "stereo_eye.vert"));
  _eyeProgram->addShader(loadShader(osg::Shader::FRAGMENT, "stereo_eye.frag"));

  // Composite: a nested full-screen pass in the culling camera.
  _layout = new osg::Uniform("camctl_layout", 0.0f);
  _composite = new osg::Camera;
  _composite->setName("StereoRig composite");
  _composite->setRenderOrder(osg::Camera::NESTED_RENDER);
  _composite->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
  _composite->setProjectionMatrix(osg::Matrixd::ortho2D(-1.0, 1.0, -1.0, 1.0));
  _composite->setViewMatrix(osg::Matrixd::identity());
  _composite->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  _composite->setCullingMode(osg::CullSettings::NO_CULLING);
  _composite->setClearMask(0);
  osg::ref_ptr<osg::Geode> quad = detail::fullScreenQuad();
  quad->getOrCreateStateSet()->setRenderBinDetails(1000, "RenderBin");
  _composite->addChild(quad.get());
  osg::StateSet* compositeState = _composite->getOrCreateStateSet();
  compositeState->setAttributeAndModes(
      detail::fullScreenProgram("stereo_composite.frag").get(),
      osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE | osg::StateAttribute::PROTECTED);
  compositeState->addUniform(new osg::Uniform("camctl_left", 0));
  compositeState->addUniform(new osg::Uniform("camctl_right", 1));
  compositeState->addUniform(_layout.get());

  // GPU-resident controller: update (previous -> parameter), then copy back.
  _parameterTexture = detail::floatTexture(kParameterTexels, 1, GL_RGBA32F_ARB, GL_RGBA);
  _previousTexture = detail::floatTexture(kParameterTexels, 1, GL_RGBA32F_ARB, GL_RGBA);
  _initialState = new osg::Image;
  _initialState->allocateImage(kParameterTexels, 1, 1, GL_RGBA, GL_FLOAT);
  _initialState->setInternalTextureFormat(GL_RGBA32F_ARB);
  _previousTexture->setImage(_initialState.get());
  _updateCamera = detail::fullScreenPassCamera(
      _parameterTexture.get(), detail::fullScreenProgram("stereo_update.frag").get(), 0);
  _updateCamera->setName("StereoRig controller update");
  _updateState = _updateCamera->getOrCreateStateSet();
  _updateState->setTextureAttributeAndModes(1, _previousTexture.get(), osg::StateAttribute::ON);
  _updateState->addUniform(new osg::Uniform("camctl_minMax", 0));
  _updateState->addUniform(new osg::Uniform("camctl_previous", 1));
  _copyCamera = detail::fullScreenPassCamera(
      _previousTexture.get(), detail::fullScreenProgram("copy_texels.frag").get(), 0);
  _copyCamera->setName("StereoRig controller copy");
  osg::StateSet* copyState = _copyCamera->getOrCreateStateSet();
  copyState->setTextureAttributeAndModes(0, _parameterTexture.get(), osg::StateAttribute::ON);
  copyState->addUniform(new osg::Uniform("camctl_input", 0));
  copyState->addUniform(new osg::Uniform("camctl_inputSize", osg::Vec2f(kParameterTexels, 1.0f)));
  _gpuStateDirty = true;
}

// --- settings ---------------------------------------------------------------------------

void StereoRig::setDisplay(const camctl::Display& display) {
  display.validate();  // camctl::Error names the bad field
  if (_targetRange.ordered() && !validTarget(display, _targetRange))
    throw camctl::Error("StereoRig: target range " + describeRange(_targetRange) +
                        " does not fit the new display (needs -d_v < near < far)");
  _display = display;
  _controller.reset();
  _gpuStateDirty = true;
}

void StereoRig::setTargetRange(const camctl::DepthRange& range) {
  if (!validTarget(_display, range)) {
    std::ostringstream message;
    message << "StereoRig: target range " << describeRange(range)
            << " must satisfy -d_v < near < far < infinity (d_v = " << _display.viewerDistance
            << ")";
    throw camctl::Error(message.str());
  }
  _targetRange = range;
}

void StereoRig::setVelocity(double velocity) {
  if (!(velocity > 0.0)) {
    std::ostringstream message;
    message << "StereoRig: velocity v must be positive (got " << velocity << ")";
    throw camctl::Error(message.str());
  }
  _velocity = velocity;
}

void StereoRig::setAdaptation(Adaptation adaptation) {
  _adaptation = adaptation;
  resetController();
}

void StereoRig::setInitialParameters(double interaxial, double convergence) {
  camctl::StereoParameters parameters{.interaxial = interaxial, .convergence = convergence};
  if (!parameters.valid()) {
    std::ostringstream message;
    message << "StereoRig: initial parameters b = " << interaxial << ", c_cvg = " << convergence
            << " must be positive and finite";
    throw camctl::Error(message.str());
  }
  _initial = parameters;
  resetController();
}

void StereoRig::clearInitialParameters() {
  _initial.reset();
  resetController();
}

void StereoRig::setSceneRange(const camctl::DepthRange& range) {
  if (!(range.ordered() && range.near > 0.0))
    throw camctl::Error("StereoRig: scene range " + describeRange(range) +
                        " must satisfy 0 < near < far < infinity");
  _sceneRange = range;
}

void StereoRig::setDepthRangePass(DepthRangePass* pass) {
  _depthPass = pass ? pass : new DepthRangePass;
  _depthPass->setDrawChildren(false);
}

void StereoRig::addLabel(unsigned int nodeMask, const camctl::DepthRange& targetRange,
                         double weight) {
  if (nodeMask == 0) throw camctl::Error("StereoRig: a label's node mask must not be 0");
  if (!validTarget(_display, targetRange))
    throw camctl::Error("StereoRig: label target range " + describeRange(targetRange) +
                        " must satisfy -d_v < near < far < infinity");
  if (!(std::isfinite(weight) && weight > 0.0))
    throw camctl::Error("StereoRig: a label's weight must be positive and finite");
  _labels.push_back({nodeMask, targetRange, weight});
  osg::ref_ptr<DepthRangePass> pass = new DepthRangePass;
  pass->setDrawChildren(false);
  pass->setTraversalMask(nodeMask);
  pass->setResolution(_depthPass->getResolution());
  pass->setClipRange(_depthPass->getClipRange());
  pass->setReadBack(true);
  _labelPasses.push_back(pass);
}

void StereoRig::clearLabels() {
  _labels.clear();
  _labelPasses.clear();
}

void StereoRig::setEnvironmentWeight(double weight) {
  if (!(std::isfinite(weight) && weight > 0.0))
    throw camctl::Error("StereoRig: the environment weight must be positive and finite");
  _environmentWeight = weight;
}

void StereoRig::setReadBackEyes(bool readBack) {
  if (readBack == _readBackEyes) return;
  _readBackEyes = readBack;
  _eyeWidth = _eyeHeight = 0;  // rebuild the eye cameras with(out) images
}

void StereoRig::setReadBackParameters(bool readBack) {
  _readBackParameters = readBack;
  if (readBack) {
    _parameterImage = new osg::Image;
    _parameterImage->allocateImage(kParameterTexels, 1, 1, GL_RGBA, GL_FLOAT);
    std::fill_n(reinterpret_cast<float*>(_parameterImage->data()), 4 * kParameterTexels, 0.0f);
    _updateCamera->attach(osg::Camera::COLOR_BUFFER, _parameterImage.get());
  } else {
    _parameterImage = nullptr;
    _updateCamera->attach(osg::Camera::COLOR_BUFFER, static_cast<osg::Image*>(nullptr));
  }
  _updateCamera->dirtyAttachmentMap();
}

void StereoRig::resetController() {
  const std::lock_guard<std::mutex> lock(_mutex);
  _controller.reset();
  _parameters = {};
  _gpuStateDirty = true;
}

// --- results ----------------------------------------------------------------------------

camctl::StereoParameters StereoRig::getParameters() const {
  if (_builtComputation != GpuResident) {
    const std::lock_guard<std::mutex> lock(_mutex);
    return _parameters;
  }
  if (!_parameterImage) return {};
  const auto* texel = reinterpret_cast<const float*>(_parameterImage->data());
  if (!(texel[3] > 0.5f)) return {};
  camctl::StereoParameters parameters{.interaxial = texel[0], .convergence = texel[1]};
  parameters.sensorShift = texel[2];
  parameters.imageShift = _geometry ? texel[2] * _geometry->imageWidth() : 0.0;
  return parameters;
}

camctl::DepthRange StereoRig::getPerceivedRange() const {
  if (_builtComputation == GpuResident && _parameterImage) {
    const auto* texel = reinterpret_cast<const float*>(_parameterImage->data()) + 4;
    return {texel[0], texel[1]};
  }
  const std::lock_guard<std::mutex> lock(_mutex);
  if (_geometry && _lastSceneRange && _parameters.valid())
    return _geometry->perceivedRange(_parameters, *_lastSceneRange);
  return {};
}

std::optional<camctl::DepthRange> StereoRig::getLastSceneRange() const {
  const std::lock_guard<std::mutex> lock(_mutex);
  return _lastSceneRange;
}

osg::Matrixd StereoRig::getEyeViewMatrix(Eye eye) const {
  const std::lock_guard<std::mutex> lock(_mutex);
  return _eyeView[eye];
}

osg::Matrixd StereoRig::getEyeProjectionMatrix(Eye eye) const {
  const std::lock_guard<std::mutex> lock(_mutex);
  return _eyeProjection[eye];
}

// --- per frame --------------------------------------------------------------------------

void StereoRig::updateEyeTargets(int width, int height) {
  if (width == _eyeWidth && height == _eyeHeight && _eyeCameras[Left]) return;
  _eyeWidth = width;
  _eyeHeight = height;
  for (int eye = 0; eye < 2; ++eye) {
    _eyeTextures[eye] = colorTexture(width, height);
    osg::ref_ptr<osg::Camera> camera = new osg::Camera;
    camera->setName(eye == Left ? "StereoRig left eye" : "StereoRig right eye");
    camera->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
    camera->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
    camera->setClearMask(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    camera->setViewport(0, 0, width, height);
    camera->attach(osg::Camera::COLOR_BUFFER, _eyeTextures[eye].get());
    camera->attach(osg::Camera::DEPTH_BUFFER, GL_DEPTH_COMPONENT24);
    if (_readBackEyes) {
      _eyeImages[eye] = new osg::Image;
      _eyeImages[eye]->allocateImage(width, height, 1, GL_RGBA, GL_UNSIGNED_BYTE);
      camera->attach(osg::Camera::COLOR_BUFFER, _eyeImages[eye].get());
    } else {
      _eyeImages[eye] = nullptr;
    }
    camera->setCullCallback(new CaptureEyeProjection(this, eye));
    if (eye == Left) camera->setInitialDrawCallback(new InFrameUpdate(this));
    osg::StateSet* state = camera->getOrCreateStateSet();
    state->addUniform(_eyeSign[eye].get());
    _eyeCameras[eye] = camera;
  }
  osg::StateSet* compositeState = _composite->getOrCreateStateSet();
  compositeState->setTextureAttributeAndModes(0, _eyeTextures[Left].get(), osg::StateAttribute::ON);
  compositeState->setTextureAttributeAndModes(1, _eyeTextures[Right].get(),
                                              osg::StateAttribute::ON);
  _builtComputation = static_cast<Computation>(-1);  // re-apply the eyes' shading state
}

camctl::StereoController& StereoRig::controllerFor(const camctl::StereoGeometry& geometry,
                                                   const camctl::DepthRange& target) {
  const camctl::VirtualCamera& camera = geometry.camera();
  if (_controller) {
    // A new projection (zoom, vertigo shot, Fig. 18) changes w_i of eq. 3: the controller
    // keeps its state (current and fail-safe tuned b, c_cvg) and recomputes the shifts.
    if (camera.fieldOfView != _controllerFovy || camera.aspect != _controllerAspect) {
      _controller->setGeometry(geometry);
      _controllerFovy = camera.fieldOfView;
      _controllerAspect = camera.aspect;
    }
    if (!(_controller->settings().targetRange == target)) _controller->setTargetRange(target);
    if (_controller->settings().velocity != _velocity) _controller->setVelocity(_velocity);
    return *_controller;
  }
  const camctl::StereoController::Settings settings{
      .targetRange = target,
      .velocity = _velocity,
      .mode = _adaptation == FailSafe ? camctl::StereoController::Mode::FailSafe
                                      : camctl::StereoController::Mode::Adaptive};
  if (_initial)
    _controller = std::make_unique<camctl::StereoController>(geometry, settings, *_initial);
  else
    _controller = std::make_unique<camctl::StereoController>(geometry, settings);
  _controllerFovy = camera.fieldOfView;
  _controllerAspect = camera.aspect;
  return *_controller;
}

void StereoRig::updateCpuParameters(const camctl::StereoGeometry& geometry,
                                    const camctl::DepthRange& target, double timeStep) {
  const std::optional<camctl::DepthRange> scene =
      _sceneRange ? _sceneRange : _depthPass->sceneRange();
  if (scene) _lastSceneRange = scene;
  const bool sceneValid = scene && scene->ordered() && scene->near > 0.0;
  if (!_labels.empty() && !_sceneRange) {
    // ch. 4 §3.2, Fig. 15: environment and labels in the least-squares sense.
    if (!sceneValid) return;  // nothing rendered: keep the previous parameters
    camctl::StereoConstraintSolver solver(geometry);
    solver.addRange(*scene, target, _environmentWeight);
    for (std::size_t i = 0; i < _labels.size(); ++i) {
      const std::optional<camctl::DepthRange> labelRange = _labelPasses[i]->sceneRange();
      if (labelRange && labelRange->ordered())
        solver.addRange(*labelRange, _labels[i].targetRange, _labels[i].weight);
    }
    const camctl::StereoConstraintResult result =
        _parameters.valid() ? solver.solve(_parameters) : solver.solve();
    if (result.valid())
      _parameters =
          geometry.parameters(result.parameters.interaxial, result.parameters.convergence);
    return;
  }
  camctl::StereoController& controller = controllerFor(geometry, target);
  _parameters = controller.update(sceneValid ? *scene : camctl::DepthRange{}, timeStep);
}

void StereoRig::writeInitialGpuState() {
  auto* texel = reinterpret_cast<float*>(_initialState->data());
  std::fill_n(texel, 4 * kParameterTexels, 0.0f);
  if (_initial) {
    const auto b = static_cast<float>(_initial->interaxial);
    const auto c = static_cast<float>(_initial->convergence);
    texel[0] = b;
    texel[1] = c;
    texel[3] = 1.0f;                                   // initialized
    texel[6] = _adaptation == Adaptive ? 1.0f : 0.0f;  // engaged
    texel[8] = b;
    texel[9] = c;
    texel[10] = 1.0f;  // has tuned
  }
  _initialState->dirty();
  _gpuStateDirty = false;
}

void StereoRig::setUpGpuState(const camctl::StereoGeometry& geometry,
                              const camctl::DepthRange& target, double timeStep) {
  if (_gpuStateDirty) writeInitialGpuState();
  const camctl::Display& display = geometry.display();
  _updateState->setTextureAttributeAndModes(0, _depthPass->getResultTexture(),
                                            osg::StateAttribute::ON);
  auto uniform = [this](const char* name, auto value) {
    osg::Uniform* u = _updateState->getOrCreateUniform(
        name, std::is_same_v<decltype(value), float>        ? osg::Uniform::FLOAT
              : std::is_same_v<decltype(value), osg::Vec2f> ? osg::Uniform::FLOAT_VEC2
                                                            : osg::Uniform::FLOAT_VEC3);
    u->set(value);
  };
  uniform("camctl_display", osg::Vec3f(static_cast<float>(display.eyeSeparation),
                                       static_cast<float>(display.viewerDistance),
                                       static_cast<float>(display.screenWidth)));
  uniform("camctl_imageWidth", static_cast<float>(geometry.imageWidth()));
  uniform("camctl_focalLength", static_cast<float>(geometry.camera().focalLength));
  uniform("camctl_targetRange",
          osg::Vec2f(static_cast<float>(target.near), static_cast<float>(target.far)));
  uniform("camctl_velocity",
          std::isfinite(_velocity) ? static_cast<float>(_velocity) : kGpuInfinity);
  uniform("camctl_timeStep", static_cast<float>(timeStep));
  uniform("camctl_failSafe", _adaptation == FailSafe ? 1.0f : 0.0f);
  uniform("camctl_failSafeTolerance", 1e-6f);
}

void StereoRig::cull(osgUtil::CullVisitor& cv) {
  const osg::FrameStamp* stamp = cv.getFrameStamp();
  const unsigned int frame = stamp ? stamp->getFrameNumber() : 0u;
  const double time = stamp ? stamp->getSimulationTime() : 0.0;
  const bool newFrame = frame != _lastFrame;
  const double timeStep = newFrame && _haveTime ? std::max(0.0, time - _lastTime) : 0.0;
  const osg::Viewport* viewport = cv.getViewport();
  if (!viewport) return;
  const int width = std::max(1, static_cast<int>(viewport->width()));
  const int height = std::max(1, static_cast<int>(viewport->height()));
  switch (_output) {
    case SideBySide:
      updateEyeTargets(std::max(1, width / 2), height);
      break;
    case TopBottom:
      updateEyeTargets(width, std::max(1, height / 2));
      break;
    default:
      updateEyeTargets(width, height);
      break;
  }

  const osg::Matrixd modelView = *cv.getModelViewMatrix();
  const osg::Matrixd projection = *cv.getProjectionMatrix();
  camctl::VirtualCamera camera;
  const bool perspective = cameraOf(projection, camera);
  if (perspective)
    _geometry.emplace(_display, camera);
  else
    _geometry.reset();

  camctl::DepthRange target = _targetRange;
  if (_track && !_track->empty()) {
    const camctl::DepthRange keyed = _track->evaluate(time);
    if (validTarget(_display, keyed))
      target = keyed;
    else
      OSG_WARN << "StereoRig: key-framed target range " << describeRange(keyed)
               << " is not perceivable on this display; using the fixed target" << std::endl;
  }

  Computation computation = _computation;
  if (computation == GpuResident && (_sceneRange || !_labels.empty())) computation = CpuReadback;
  if (computation != _builtComputation) {
    for (int eye = 0; eye < 2; ++eye) {
      osg::StateSet* state = _eyeCameras[eye]->getOrCreateStateSet();
      if (computation == GpuResident) {
        state->setAttributeAndModes(_eyeProgram.get(),
                                    osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
        state->setTextureAttribute(kParameterUnit, _parameterTexture.get(),
                                   osg::StateAttribute::OVERRIDE);
        state->getOrCreateUniform("camctl_stereoParameters", osg::Uniform::INT)
            ->set(kParameterUnit);
        state->getOrCreateUniform("camctl_stereoParametersWidth", osg::Uniform::FLOAT)
            ->set(static_cast<float>(kParameterTexels));
        state->getOrCreateUniform("camctl_texture0", osg::Uniform::INT)->set(0);
        state->addUniform(_textured.get());
      } else {
        state->removeAttribute(_eyeProgram.get());
        state->removeTextureAttribute(kParameterUnit, osg::StateAttribute::TEXTURE);
      }
    }
    if (computation == GpuResident || _builtComputation == GpuResident) _gpuStateDirty = true;
    _builtComputation = computation;
  }
  _textured->set(_gpuTextured ? 1.0f : 0.0f);

  int order = 0;
  const bool measure = !_sceneRange && computation != Fixed;
  const bool cpu = computation == CpuReadback || computation == CpuPreviousFrame;
  if (measure) {
    _depthPass->setReadBack(cpu);
    for (auto& pass : _labelPasses) pass->setReadBack(true);
  }
  // CpuReadback with a measured range: the controller runs in this frame's draw, between
  // the reduction and the eyes (applyInFrame); the eyes are culled with the centre view.
  const bool inFrame = perspective && measure && computation == CpuReadback;
  std::optional<FrameRecord> record;
  if (perspective) {
    const camctl::StereoGeometry& geometry = *_geometry;
    if (inFrame) {
      record.emplace(FrameRecord{.geometry = geometry,
                                 .target = target,
                                 .frame = frame,
                                 .timeStep = timeStep,
                                 .newFrame = newFrame,
                                 .view = modelView,
                                 .projections = {}});
    } else if (cpu && newFrame) {
      // CpuPreviousFrame: the read-back of the previous frame; an explicit scene range:
      // nothing to wait for.
      const std::lock_guard<std::mutex> lock(_mutex);
      updateCpuParameters(geometry, target, timeStep);
    } else if (computation == Fixed) {
      const std::lock_guard<std::mutex> lock(_mutex);
      _parameters = _initial ? geometry.parameters(_initial->interaxial, _initial->convergence)
                             : camctl::StereoParameters{};
    }
    if (measure) {
      order = _depthPass->cullPasses(cv, *this, order);
      if (cpu)
        for (auto& pass : _labelPasses) order = pass->cullPasses(cv, *this, order);
    }
    if (computation == GpuResident) {
      setUpGpuState(geometry, target, timeStep);
      _updateCamera->setRenderOrder(osg::Camera::PRE_RENDER, order++);
      _updateCamera->accept(cv);
      _copyCamera->setRenderOrder(osg::Camera::PRE_RENDER, order++);
      _copyCamera->accept(cv);
    }
  }
  if (newFrame) {
    _lastFrame = frame;
    _lastTime = time;
    _haveTime = true;
  }

  // The eyes: parallel cameras at x = ∓b/2 of the view, frusta shifted by the sensor
  // shift toward the other eye (ch. 4 eq. 9). Never a rotation: both view directions
  // stay the culling camera's.
  camctl::StereoParameters parameters;
  if (!inFrame) {
    const std::lock_guard<std::mutex> lock(_mutex);
    parameters = _parameters;
  }
  const bool stereo = perspective && computation != GpuResident && !inFrame && parameters.valid();
  _cullRecord = record ? &*record : nullptr;
  for (int eye = 0; eye < 2; ++eye) {
    const double sign = eye == Left ? -1.0 : 1.0;
    osg::Camera& camera = *_eyeCameras[eye];
    osg::Matrixd view = modelView;
    osg::Matrixd projectionOfEye = projection;
    if (stereo) {
      view = modelView * osg::Matrixd::translate(-sign * 0.5 * parameters.interaxial, 0.0, 0.0);
      osg::Matrixd shift;  // clip.x += sign * 2 s * clip.w
      shift(3, 0) = sign * 2.0 * parameters.sensorShift;
      projectionOfEye = projection * shift;
    }
    camera.setViewMatrix(view);
    camera.setProjectionMatrix(projectionOfEye);
    camera.setComputeNearFarMode(cv.getComputeNearFarMode());
    camera.setNearFarRatio(cv.getNearFarRatio());
    // GpuResident, and CpuReadback before its draw: the cull does not know the shifted
    // frusta; do not cull at their sides.
    unsigned int culling = cv.getCullingMode();
    if (computation == GpuResident || inFrame)
      culling &= ~static_cast<unsigned int>(osg::CullSettings::VIEW_FRUSTUM_SIDES_CULLING |
                                            osg::CullSettings::SMALL_FEATURE_CULLING);
    camera.setCullingMode(culling);
    camera.setRenderOrder(osg::Camera::PRE_RENDER, order++);
    camera.accept(cv);
    if (!inFrame) {
      const std::lock_guard<std::mutex> lock(_mutex);
      _eyeView[eye] = view;
      _eyeProjection[eye] = projectionOfEye;
    }
  }
  _cullRecord = nullptr;
  if (record) {
    const std::lock_guard<std::mutex> lock(_mutex);
    // A frame culled but never drawn must not pile up records.
    constexpr std::size_t kMaxPendingFrames = 4;
    while (_records.size() >= kMaxPendingFrames) _records.pop_front();
    _records.push_back(std::move(*record));
  }
  _layout->set(static_cast<float>(_output));
  _composite->accept(cv);
}

void StereoRig::applyInFrame(const osg::FrameStamp* stamp) {
  const std::lock_guard<std::mutex> lock(_mutex);
  if (_records.empty()) return;  // not an in-frame frame (another mode, orthographic)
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
    if (record.newFrame) updateCpuParameters(record.geometry, record.target, record.timeStep);
  } catch (const std::exception& error) {
    OSG_WARN << "StereoRig: controller update failed, keeping the previous parameters: "
             << error.what() << std::endl;
  }
  for (int eye = 0; eye < 2; ++eye) {
    osg::RefMatrix* projection = record.projections[eye].get();
    if (!projection) continue;
    if (_parameters.valid())
      projection->set(eyeProjection(*projection, _parameters, eye == Left ? -1.0 : 1.0));
    _eyeView[eye] = record.view;
    _eyeProjection[eye] = *projection;
  }
}

void StereoRig::traverse(osg::NodeVisitor& nv) {
  if (osgUtil::CullVisitor* cv = nv.asCullVisitor()) {
    cull(*cv);
    return;
  }
  osg::Group::traverse(nv);
}

}  // namespace osgCamCtl
