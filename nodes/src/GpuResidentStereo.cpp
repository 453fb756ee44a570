#include "osgCamCtl/GpuResidentStereo.h"

#include <osgUtil/CullVisitor>

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "FullScreenPass.h"
#include "osgCamCtl/ShaderSource.h"

namespace osgCamCtl {

namespace {

constexpr int kParameterTexels = 3;  // see shaders/stereo_update.frag
constexpr int kParameterUnit = 7;    // texture unit of the parameter texture in the eyes
constexpr float kGpuInfinity = 1e30f;

}  // namespace

GpuResidentStereo::GpuResidentStereo() {
  init();
}

// Settings are copied; the GPU state is the copy's own, starting afresh.
GpuResidentStereo::GpuResidentStereo(const GpuResidentStereo& other, const osg::CopyOp& copyop)
    : StereoTechnique(other, copyop) {
  init();
  setTextured(other.getTextured());
  setReadBackParameters(other.getReadBackParameters());
}

// The eyes' program, and the update pass (previous state -> parameter texture) followed
// by a copy back.
void GpuResidentStereo::init() {
  _textured = new osg::Uniform("camctl_textured", 0.0f);
  _eyeProgram = new osg::Program;
  _eyeProgram->setName("StereoRig eye");
  _eyeProgram->addShader(loadShader(osg::Shader::VERTEX, "stereo_eye.vert"));
  _eyeProgram->addShader(loadShader(osg::Shader::FRAGMENT, "stereo_eye.frag"));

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
}

bool GpuResidentStereo::getTextured() const {
  float textured = 0.0f;
  _textured->get(textured);
  return textured > 0.5f;
}

void GpuResidentStereo::setReadBackParameters(bool readBack) {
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

void GpuResidentStereo::writeInitialState(const StereoRig& rig) {
  auto* texel = reinterpret_cast<float*>(_initialState->data());
  std::fill_n(texel, 4 * kParameterTexels, 0.0f);
  if (const std::optional<camctl::StereoParameters> initial = rig.getInitialParameters()) {
    const auto b = static_cast<float>(initial->interaxial);
    const auto c = static_cast<float>(initial->convergence);
    texel[0] = b;
    texel[1] = c;
    texel[3] = 1.0f;                                                      // initialized
    texel[6] = rig.getAdaptation() == StereoRig::Adaptive ? 1.0f : 0.0f;  // engaged
    texel[8] = b;
    texel[9] = c;
    texel[10] = 1.0f;  // has tuned
  }
  _initialState->dirty();
  _stateDirty = false;
}

void GpuResidentStereo::setUpUpdatePass(const StereoRig& rig, const StereoFrame& frame) {
  if (_stateDirty) writeInitialState(rig);
  const camctl::StereoGeometry& geometry = *frame.geometry;
  const camctl::Display& display = geometry.display();
  _updateState->setTextureAttributeAndModes(0, rig.getDepthRangePass()->getResultTexture(),
                                            osg::StateAttribute::ON);
  auto uniform = [this](const char* name, auto value) {
    osg::Uniform* u = _updateState->getOrCreateUniform(
        name, std::is_same_v<decltype(value), float>        ? osg::Uniform::FLOAT
              : std::is_same_v<decltype(value), osg::Vec2f> ? osg::Uniform::FLOAT_VEC2
                                                            : osg::Uniform::FLOAT_VEC3);
    u->set(value);
  };
  const double velocity = rig.getVelocity();
  uniform("camctl_display", osg::Vec3f(static_cast<float>(display.eyeSeparation),
                                       static_cast<float>(display.viewerDistance),
                                       static_cast<float>(display.screenWidth)));
  uniform("camctl_imageWidth", static_cast<float>(geometry.imageWidth()));
  uniform("camctl_focalLength", static_cast<float>(geometry.camera().focalLength));
  uniform("camctl_targetRange",
          osg::Vec2f(static_cast<float>(frame.target.near), static_cast<float>(frame.target.far)));
  uniform("camctl_velocity", std::isfinite(velocity) ? static_cast<float>(velocity) : kGpuInfinity);
  uniform("camctl_timeStep", static_cast<float>(frame.timeStep));
  uniform("camctl_failSafe", rig.getAdaptation() == StereoRig::FailSafe ? 1.0f : 0.0f);
  uniform("camctl_failSafeTolerance", 1e-6f);
}

int GpuResidentStereo::cullPasses(StereoRig& rig, osgUtil::CullVisitor& cv,
                                  const StereoFrame& frame, int order) {
  setUpUpdatePass(rig, frame);
  _updateCamera->setRenderOrder(osg::Camera::PRE_RENDER, order++);
  _updateCamera->accept(cv);
  _copyCamera->setRenderOrder(osg::Camera::PRE_RENDER, order++);
  _copyCamera->accept(cv);
  return order;
}

void GpuResidentStereo::prepareEyes(StereoRig& rig) {
  for (int eye = 0; eye < 2; ++eye) {
    osg::StateSet* state = rig.getEyeCamera(StereoRig::Eye(eye))->getOrCreateStateSet();
    state->setAttributeAndModes(_eyeProgram.get(),
                                osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
    state->setTextureAttribute(kParameterUnit, _parameterTexture.get(),
                               osg::StateAttribute::OVERRIDE);
    state->getOrCreateUniform("camctl_stereoParameters", osg::Uniform::INT)->set(kParameterUnit);
    state->getOrCreateUniform("camctl_stereoParametersWidth", osg::Uniform::FLOAT)
        ->set(static_cast<float>(kParameterTexels));
    state->getOrCreateUniform("camctl_texture0", osg::Uniform::INT)->set(0);
    state->addUniform(_textured.get());
  }
  _stateDirty = true;  // start from the initial state
}

void GpuResidentStereo::releaseEyes(StereoRig& rig) {
  for (int eye = 0; eye < 2; ++eye) {
    osg::StateSet* state = rig.getEyeCamera(StereoRig::Eye(eye))->getOrCreateStateSet();
    state->removeAttribute(_eyeProgram.get());
    state->removeTextureAttribute(kParameterUnit, osg::StateAttribute::TEXTURE);
  }
  _stateDirty = true;
}

std::optional<camctl::StereoParameters> GpuResidentStereo::readParameters(
    const StereoRig& rig) const {
  if (!_parameterImage) return camctl::StereoParameters{};
  const auto* texel = reinterpret_cast<const float*>(_parameterImage->data());
  if (!(texel[3] > 0.5f)) return camctl::StereoParameters{};
  camctl::StereoParameters parameters{.interaxial = texel[0], .convergence = texel[1]};
  parameters.sensorShift = texel[2];
  const std::optional<camctl::StereoGeometry> geometry = rig.getGeometry();
  parameters.imageShift = geometry ? texel[2] * geometry->imageWidth() : 0.0;
  return parameters;
}

std::optional<camctl::DepthRange> GpuResidentStereo::readPerceivedRange() const {
  if (!_parameterImage) return std::nullopt;
  const auto* texel = reinterpret_cast<const float*>(_parameterImage->data()) + 4;
  return camctl::DepthRange{texel[0], texel[1]};
}

}  // namespace osgCamCtl
