#include "osgCamCtl/StereoRig.h"

#include <osg/Notify>
#include <osgUtil/CullVisitor>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "FullScreenPass.h"
#include "camctl/Error.h"
#include "camctl/stereo/StereoConstraintSolver.h"
#include "osgCamCtl/CpuPreviousFrameStereo.h"
#include "osgCamCtl/CpuReadbackStereo.h"
#include "osgCamCtl/FixedStereo.h"
#include "osgCamCtl/GpuResidentStereo.h"
#include "osgCamCtl/StereoTechnique.h"

namespace osgCamCtl {

namespace {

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

osg::ref_ptr<StereoTechnique> defaultTechnique(StereoRig::Computation computation) {
  switch (computation) {
    case StereoRig::GpuResident:
      return new GpuResidentStereo;
    case StereoRig::Fixed:
      return new FixedStereo;
    case StereoRig::CpuPreviousFrame:
      return new CpuPreviousFrameStereo;
    case StereoRig::CpuReadback:
      break;
  }
  return new CpuReadbackStereo;
}

}  // namespace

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
      _readBackEyes(other._readBackEyes) {
  // Each rig gets its own techniques (their state is per rig), with the same settings.
  for (int i = 0; i < 4; ++i) _techniques[i] = osg::clone(other._techniques[i].get(), copyop);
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

  for (int computation = 0; computation < 4; ++computation)
    if (!_techniques[computation])
      _techniques[computation] = defaultTechnique(static_cast<Computation>(computation));
}

// --- settings ---------------------------------------------------------------------------

void StereoRig::setDisplay(const camctl::Display& display) {
  display.validate();  // camctl::Error names the bad field
  if (_targetRange.ordered() && !validTarget(display, _targetRange))
    throw camctl::Error("StereoRig: target range " + describeRange(_targetRange) +
                        " does not fit the new display (needs -d_v < near < far)");
  _display = display;
  _controller.reset();
  for (const auto& technique : _techniques)
    if (technique) technique->resetState();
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

void StereoRig::setTechnique(StereoTechnique* technique) {
  osg::ref_ptr<StereoTechnique> chosen = technique;
  if (!chosen) chosen = defaultTechnique(_computation);
  _computation = chosen->computation();
  _techniques[_computation] = chosen;
}

GpuResidentStereo& StereoRig::gpuTechnique() const {
  return static_cast<GpuResidentStereo&>(*_techniques[GpuResident]);
}

void StereoRig::setGpuTextured(bool textured) {
  gpuTechnique().setTextured(textured);
}

bool StereoRig::getGpuTextured() const {
  return gpuTechnique().getTextured();
}

void StereoRig::setReadBackParameters(bool readBack) {
  gpuTechnique().setReadBackParameters(readBack);
}

bool StereoRig::getReadBackParameters() const {
  return gpuTechnique().getReadBackParameters();
}

osg::Texture2D* StereoRig::getParameterTexture() const {
  return gpuTechnique().getParameterTexture();
}

void StereoRig::resetController() {
  const std::lock_guard<std::mutex> lock(_mutex);
  _controller.reset();
  _parameters = {};
  for (const auto& technique : _techniques)
    if (technique) technique->resetState();
}

// --- results ----------------------------------------------------------------------------

camctl::StereoParameters StereoRig::getParameters() const {
  if (_builtTechnique)
    if (const auto parameters = _builtTechnique->readParameters(*this)) return *parameters;
  const std::lock_guard<std::mutex> lock(_mutex);
  return _parameters;
}

camctl::DepthRange StereoRig::getPerceivedRange() const {
  if (_builtTechnique)
    if (const auto range = _builtTechnique->readPerceivedRange()) return *range;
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
    camera->setCullCallback(new detail::CullSubjectChildren(this));
    osg::StateSet* state = camera->getOrCreateStateSet();
    state->addUniform(_eyeSign[eye].get());
    _eyeCameras[eye] = camera;
  }
  osg::StateSet* compositeState = _composite->getOrCreateStateSet();
  compositeState->setTextureAttributeAndModes(0, _eyeTextures[Left].get(), osg::StateAttribute::ON);
  compositeState->setTextureAttributeAndModes(1, _eyeTextures[Right].get(),
                                              osg::StateAttribute::ON);
  _builtTechnique = nullptr;  // set the new eyes up for the technique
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

StereoTechnique& StereoRig::activeTechnique() {
  if (_computation == GpuResident && (_sceneRange || !_labels.empty()))
    return *_techniques[CpuReadback];
  return *_techniques[_computation];
}

void StereoRig::cull(osgUtil::CullVisitor& cv) {
  const osg::FrameStamp* stamp = cv.getFrameStamp();
  const unsigned int frameNumber = stamp ? stamp->getFrameNumber() : 0u;
  const double time = stamp ? stamp->getSimulationTime() : 0.0;
  const bool newFrame = frameNumber != _lastFrame;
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

  StereoFrame frame{.geometry = nullptr,
                    .target = _targetRange,
                    .view = *cv.getModelViewMatrix(),
                    .projection = *cv.getProjectionMatrix(),
                    .frame = frameNumber,
                    .timeStep = newFrame && _haveTime ? std::max(0.0, time - _lastTime) : 0.0,
                    .newFrame = newFrame,
                    .measure = false};
  camctl::VirtualCamera camera;
  if (cameraOf(frame.projection, camera))
    _geometry.emplace(_display, camera);
  else
    _geometry.reset();
  frame.geometry = _geometry ? &*_geometry : nullptr;

  if (_track && !_track->empty()) {
    const camctl::DepthRange keyed = _track->evaluate(time);
    if (validTarget(_display, keyed))
      frame.target = keyed;
    else
      OSG_WARN << "StereoRig: key-framed target range " << describeRange(keyed)
               << " is not perceivable on this display; using the fixed target" << std::endl;
  }

  StereoTechnique& technique = activeTechnique();
  if (&technique != _builtTechnique.get()) {
    if (_builtTechnique) _builtTechnique->releaseEyes(*this);
    technique.prepareEyes(*this);
    _builtTechnique = &technique;
  }

  int order = 0;
  frame.measure = technique.measuresDepth(*this);
  const bool readBack = technique.readsDepthBack();
  if (frame.measure) {
    _depthPass->setReadBack(readBack);
    for (auto& pass : _labelPasses) pass->setReadBack(true);
  }
  if (frame.geometry) {
    technique.updateParameters(*this, frame);
    if (frame.measure) {
      order = _depthPass->cullPasses(cv, *this, order);
      if (readBack)
        for (auto& pass : _labelPasses) order = pass->cullPasses(cv, *this, order);
    }
    order = technique.cullPasses(*this, cv, frame, order);
  }
  if (newFrame) {
    _lastFrame = frameNumber;
    _lastTime = time;
    _haveTime = true;
  }

  cullEyes(cv, technique, frame, order);
  technique.eyesCulled(*this);
  _layout->set(static_cast<float>(_output));
  _composite->accept(cv);
}

// The eyes: parallel cameras at x = ∓b/2 of the view, frusta shifted by the sensor shift
// toward the other eye (ch. 4 eq. 9). Never a rotation: both view directions stay the
// culling camera's. Set here unless the technique applies them later (draw, shader).
void StereoRig::cullEyes(osgUtil::CullVisitor& cv, StereoTechnique& technique,
                         const StereoFrame& frame, int order) {
  using EyeShift = StereoTechnique::EyeShift;
  const EyeShift shift = technique.eyeShift(*this, frame);
  camctl::StereoParameters parameters;
  if (shift == EyeShift::AtCull) {
    const std::lock_guard<std::mutex> lock(_mutex);
    parameters = _parameters;
  }
  const bool stereo = frame.geometry && shift == EyeShift::AtCull && parameters.valid();
  for (int eye = 0; eye < 2; ++eye) {
    const double sign = eye == Left ? -1.0 : 1.0;
    osg::Camera& camera = *_eyeCameras[eye];
    osg::Matrixd view = frame.view;
    osg::Matrixd projectionOfEye = frame.projection;
    if (stereo) {
      view = frame.view * osg::Matrixd::translate(-sign * 0.5 * parameters.interaxial, 0.0, 0.0);
      osg::Matrixd shiftMatrix;  // clip.x += sign * 2 s * clip.w
      shiftMatrix(3, 0) = sign * 2.0 * parameters.sensorShift;
      projectionOfEye = frame.projection * shiftMatrix;
    }
    camera.setViewMatrix(view);
    camera.setProjectionMatrix(projectionOfEye);
    camera.setComputeNearFarMode(cv.getComputeNearFarMode());
    camera.setNearFarRatio(cv.getNearFarRatio());
    // Shifted later (draw, shader): the cull does not know the shifted frusta; do not
    // cull at their sides.
    unsigned int culling = cv.getCullingMode();
    if (shift != EyeShift::AtCull)
      culling &= ~static_cast<unsigned int>(osg::CullSettings::VIEW_FRUSTUM_SIDES_CULLING |
                                            osg::CullSettings::SMALL_FEATURE_CULLING);
    camera.setCullingMode(culling);
    camera.setRenderOrder(osg::Camera::PRE_RENDER, order++);
    camera.accept(cv);
    if (shift != EyeShift::InDraw) {
      const std::lock_guard<std::mutex> lock(_mutex);
      _eyeView[eye] = view;
      _eyeProjection[eye] = projectionOfEye;
    }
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
