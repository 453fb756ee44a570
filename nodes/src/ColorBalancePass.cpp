#include "osgCamCtl/ColorBalancePass.h"

#include <osgUtil/CullVisitor>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "FullScreenPass.h"
#include "camctl/Error.h"
#include "camctl/color/ColorLut3d.h"
#include "camctl/color/ColorSpace.h"
#include "osgCamCtl/ShaderSource.h"

namespace osgCamCtl {

namespace {

constexpr int kSceneUnit = 0;
constexpr int kReferenceUnit = 1;
constexpr int kLutUnit = 2;

[[noreturn]] void fail(const std::string& why) {
  std::string message("ColorBalancePass: ");
  message += why;
  throw camctl::Error(message);
}

int shapeIndex(camctl::RbfKernel::Shape shape) {
  switch (shape) {
    case camctl::RbfKernel::Shape::Shepard:
      return 0;
    case camctl::RbfKernel::Shape::Gaussian:
      return 1;
    case camctl::RbfKernel::Shape::InverseQuadric:
      return 2;
  }
  return 0;
}

// Rows of a 3x3 matrix as a vec3[3] uniform (color/color_space.glsl).
osg::ref_ptr<osg::Uniform> matrixRows(const char* name, const Eigen::Matrix3d& matrix) {
  osg::ref_ptr<osg::Uniform> uniform = new osg::Uniform(osg::Uniform::FLOAT_VEC3, name, 3);
  for (int row = 0; row < 3; ++row) {
    uniform->setElement(
        row, osg::Vec3f(static_cast<float>(matrix(row, 0)), static_cast<float>(matrix(row, 1)),
                        static_cast<float>(matrix(row, 2))));
  }
  return uniform;
}

osg::ref_ptr<osg::Program> balanceProgram(const std::string& fragment) {
  osg::ref_ptr<osg::Program> program = detail::fullScreenProgram(fragment);
  program->addShader(loadShader(osg::Shader::FRAGMENT, "color/color_space.glsl"));
  return program;
}

}  // namespace

ColorBalancePass::ColorBalancePass() {
  initialize();
}

ColorBalancePass::ColorBalancePass(const ColorBalancePass& other, const osg::CopyOp& copyop)
    : osg::Group(other, copyop),
      _correspondences(other._correspondences),
      _kernel(other._kernel),
      _clusterRadius(other._clusterRadius),
      _blend(other._blend),
      _mode(other._mode),
      _lutSize(other._lutSize),
      _field(other._field) {
  initialize();
}

ColorBalancePass::~ColorBalancePass() = default;

void ColorBalancePass::initialize() {
  // The pass must run even when its children are outside the view: it also balances the
  // clear color, and it draws the camera's whole viewport.
  setCullingActive(false);

  _fieldProgram = balanceProgram("color/balance_field.frag");
  _lutProgram = balanceProgram("color/balance_lut.frag");

  // The full-screen quad draws into whatever the culling camera renders to, with its own
  // absolute matrices (fullscreen.vert ignores them) and no near/far computation, so the
  // main camera's culling can never drop it.
  _quad = detail::fullScreenQuad();
  osg::StateSet* state = _quad->getOrCreateStateSet();
  state->setDataVariance(osg::Object::DYNAMIC);
  state->addUniform(new osg::Uniform("camctl_scene", kSceneUnit));
  state->addUniform(new osg::Uniform("camctl_references", kReferenceUnit));
  state->addUniform(new osg::Uniform("camctl_lut", kLutUnit));
  // The uniforms the pass changes: made, attached and kept in one step.
  const auto dynamic = [state](const char* name, auto value) {
    osg::ref_ptr<osg::Uniform> uniform = new osg::Uniform(name, value);
    state->addUniform(uniform.get());
    return uniform;
  };
  _blendUniform = dynamic("camctl_blend", _blend);
  _countUniform = dynamic("camctl_referenceCount", 0);
  _rowsUniform = dynamic("camctl_referenceRows", 2.0f);
  _shapeUniform = dynamic("camctl_kernelShape", 0);
  _epsilonUniform = dynamic("camctl_epsilon", 1.0f);
  _alphaUniform = dynamic("camctl_alpha", 0.0f);
  _lutSizeUniform = dynamic("camctl_lutSize", static_cast<float>(_lutSize));
  updateKernelUniforms();
  state->addUniform(matrixRows("camctl_rgbToXyz", camctl::linearRgbToXyzMatrix()).get());
  state->addUniform(matrixRows("camctl_xyzToRgb", camctl::xyzToLinearRgbMatrix()).get());
  const Eigen::Vector3d& white = camctl::d65White();
  state->addUniform(new osg::Uniform(
      "camctl_white", osg::Vec3f(static_cast<float>(white.x()), static_cast<float>(white.y()),
                                 static_cast<float>(white.z()))));

  _quadCamera = new osg::Camera;
  _quadCamera->setName("ColorBalancePass quad");
  _quadCamera->setRenderOrder(osg::Camera::NESTED_RENDER);
  _quadCamera->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
  _quadCamera->setProjectionMatrix(osg::Matrixd::ortho2D(-1.0, 1.0, -1.0, 1.0));
  _quadCamera->setViewMatrix(osg::Matrixd::identity());
  _quadCamera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  _quadCamera->setCullingMode(osg::CullSettings::NO_CULLING);
  _quadCamera->setClearMask(0);
  _quadCamera->addChild(_quad.get());

  _referenceCapacity = 0;
  _referenceImage = nullptr;
  _referenceTexture = nullptr;
  _lutImage = nullptr;
  _lutTexture = nullptr;
  _lutDirty = true;
  _sceneWidth = _sceneHeight = 0;
  uploadField();
}

void ColorBalancePass::updateKernelUniforms() {
  _shapeUniform->set(shapeIndex(_kernel.shape()));
  _epsilonUniform->set(static_cast<float>(_kernel.epsilon()));
  _alphaUniform->set(static_cast<float>(_kernel.alpha()));
}

void ColorBalancePass::solve(std::span<const camctl::ColorCorrespondence> correspondences,
                             const camctl::RbfKernel& kernel, double clusterRadius) {
  camctl::ColorField field;  // the identity for an empty set
  if (!correspondences.empty()) {
    try {
      field =
          camctl::ColorField(correspondences, camctl::ColorFieldSettings{kernel, clusterRadius});
    } catch (const camctl::Error& error) {
      fail(error.what());
    }
  }
  // Only now that nothing can throw any more: the pass keeps its previous state on error.
  _field = std::move(field);
  _kernel = kernel;
  _clusterRadius = clusterRadius;
  if (_correspondences.data() != correspondences.data() ||
      _correspondences.size() != correspondences.size())
    _correspondences.assign(correspondences.begin(), correspondences.end());
  updateKernelUniforms();
  uploadField();
}

void ColorBalancePass::setCorrespondences(
    std::span<const camctl::ColorCorrespondence> correspondences) {
  solve(correspondences, _kernel, _clusterRadius);
}

void ColorBalancePass::setField(const camctl::ColorField& field) {
  _field = field;
  _kernel = field.kernel();
  _clusterRadius = 0.0;
  _correspondences.assign(field.references().begin(), field.references().end());
  updateKernelUniforms();
  uploadField();
}

void ColorBalancePass::setKernel(const camctl::RbfKernel& kernel) {
  const std::vector<camctl::ColorCorrespondence> correspondences = _correspondences;
  solve(correspondences, kernel, _clusterRadius);
}

void ColorBalancePass::setClusterRadius(double radius) {
  if (!(radius >= 0.0 && std::isfinite(radius))) {
    std::ostringstream message;
    message << "the cluster radius must be a finite DE76 distance >= 0, got " << radius;
    fail(message.str());
  }
  const std::vector<camctl::ColorCorrespondence> correspondences = _correspondences;
  solve(correspondences, _kernel, radius);
}

void ColorBalancePass::setBlend(float blend) {
  if (!(blend >= 0.0f && blend <= 1.0f)) {
    std::ostringstream message;
    message << "the blend factor must lie in [0, 1], got " << blend;
    fail(message.str());
  }
  _blend = blend;
  _blendUniform->set(blend);
}

void ColorBalancePass::setMode(Mode mode, int lutSize) {
  if (mode != Field && mode != Lut3d) fail("unknown mode " + std::to_string(mode));
  if (lutSize < camctl::ColorLut3d::kMinimumSize || lutSize > camctl::ColorLut3d::kMaximumSize) {
    std::ostringstream message;
    message << "the LUT size must lie in [" << camctl::ColorLut3d::kMinimumSize << ", "
            << camctl::ColorLut3d::kMaximumSize << "], got " << lutSize;
    fail(message.str());
  }
  if (lutSize != _lutSize) _lutDirty = true;
  _mode = mode;
  _lutSize = lutSize;
  if (_mode == Field && _lutTexture) {
    // The LUT is not needed any more: free it (it is rebaked on a switch back).
    _quad->getOrCreateStateSet()->removeTextureAttribute(kLutUnit, _lutTexture.get());
    _lutImage = nullptr;
    _lutTexture = nullptr;
    _lutDirty = true;
  }
}

void ColorBalancePass::uploadField() {
  _lutDirty = true;
  const std::span<const Eigen::Vector3d> centers = _field.centers();
  const std::span<const Eigen::Vector3d> weights = _field.weights();
  const int count = static_cast<int>(centers.size());
  const int blocks = std::max(1, (count + kReferencesPerRow - 1) / kReferencesPerRow);
  const int capacity = blocks * kReferencesPerRow;
  if (capacity > _referenceCapacity) {
    // Grow (never shrink): a new image and texture of the new size.
    _referenceCapacity = capacity;
    _referenceImage = new osg::Image;
    _referenceImage->setDataVariance(osg::Object::DYNAMIC);
    _referenceImage->allocateImage(kReferencesPerRow, 2 * blocks, 1, GL_RGBA, GL_FLOAT);
    _referenceImage->setInternalTextureFormat(GL_RGBA32F_ARB);
    _referenceTexture =
        detail::floatTexture(kReferencesPerRow, 2 * blocks, GL_RGBA32F_ARB, GL_RGBA);
    _referenceTexture->setDataVariance(osg::Object::DYNAMIC);
    _referenceTexture->setImage(_referenceImage.get());
    _quad->getOrCreateStateSet()->setTextureAttributeAndModes(kReferenceUnit,
                                                              _referenceTexture.get());
    _rowsUniform->set(static_cast<float>(2 * blocks));
  }
  auto* texels = reinterpret_cast<float*>(_referenceImage->data());
  std::fill_n(texels, static_cast<std::size_t>(_referenceImage->s()) * _referenceImage->t() * 4,
              0.0f);
  for (int i = 0; i < count; ++i) {
    const int block = i / kReferencesPerRow, column = i % kReferencesPerRow;
    float* center = texels + (static_cast<std::size_t>(2 * block) * kReferencesPerRow + column) * 4;
    float* weight = center + static_cast<std::size_t>(kReferencesPerRow) * 4;
    for (int c = 0; c < 3; ++c) {
      center[c] = static_cast<float>(centers[i][c]);
      weight[c] = static_cast<float>(weights[i][c]);
    }
  }
  _referenceImage->dirty();
  _countUniform->set(count);
}

camctl::ColorLut3d ColorBalancePass::bakeLut(const camctl::ColorField& field, int lutSize) {
  return camctl::ColorLut3d::bake(field, lutSize, 1.0);
}

void ColorBalancePass::rebakeLut() {
  _lutDirty = false;
  const camctl::ColorLut3d lut = bakeLut(_field, _lutSize);
  if (!_lutImage || _lutImage->s() != _lutSize) {
    _lutImage = new osg::Image;
    _lutImage->setDataVariance(osg::Object::DYNAMIC);
    _lutImage->allocateImage(_lutSize, _lutSize, _lutSize, GL_RGB, GL_FLOAT);
    _lutImage->setInternalTextureFormat(GL_RGB32F_ARB);
    _lutTexture = new osg::Texture3D;
    _lutTexture->setDataVariance(osg::Object::DYNAMIC);
    _lutTexture->setInternalFormat(GL_RGB32F_ARB);
    _lutTexture->setSourceFormat(GL_RGB);
    _lutTexture->setSourceType(GL_FLOAT);
    // Nearest: the shader reads the 4 corners of its tetrahedron itself (tetrahedral
    // interpolation, as ColorLut3d and ffmpeg's lut3d; hardware filtering is trilinear).
    _lutTexture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
    _lutTexture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
    _lutTexture->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
    _lutTexture->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
    _lutTexture->setWrap(osg::Texture::WRAP_R, osg::Texture::CLAMP_TO_EDGE);
    _lutTexture->setResizeNonPowerOfTwoHint(false);
    _lutTexture->setUseHardwareMipMapGeneration(false);
    _lutTexture->setImage(_lutImage.get());
    _quad->getOrCreateStateSet()->setTextureAttributeAndModes(kLutUnit, _lutTexture.get());
  }
  // osg::Image's s, t, r order is the LUT's red-fastest order.
  auto* texels = reinterpret_cast<float*>(_lutImage->data());
  for (std::size_t i = 0; i < lut.nodeCount(); ++i) {
    const Eigen::Vector3f node = lut.node(i);
    for (int c = 0; c < 3; ++c) texels[3 * i + c] = node[c];
  }
  _lutImage->dirty();
  _lutSizeUniform->set(static_cast<float>(_lutSize));
}

void ColorBalancePass::buildSceneTarget(int width, int height) {
  _sceneWidth = width;
  _sceneHeight = height;
  _sceneTexture = new osg::Texture2D;
  _sceneTexture->setTextureSize(width, height);
  _sceneTexture->setInternalFormat(GL_RGBA8);
  _sceneTexture->setSourceFormat(GL_RGBA);
  _sceneTexture->setSourceType(GL_UNSIGNED_BYTE);
  _sceneTexture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
  _sceneTexture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
  _sceneTexture->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
  _sceneTexture->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
  _sceneTexture->setResizeNonPowerOfTwoHint(false);
  _sceneTexture->setUseHardwareMipMapGeneration(false);

  // The children, seen exactly as the culling camera sees them (relative reference frame,
  // identity matrices), rendered before it into the texture.
  _sceneCamera = new osg::Camera;
  _sceneCamera->setName("ColorBalancePass scene");
  _sceneCamera->setRenderOrder(osg::Camera::PRE_RENDER);
  _sceneCamera->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
  _sceneCamera->setReferenceFrame(osg::Transform::RELATIVE_RF);
  _sceneCamera->setProjectionMatrix(osg::Matrixd::identity());
  _sceneCamera->setViewMatrix(osg::Matrixd::identity());
  _sceneCamera->setClearMask(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  _sceneCamera->setViewport(0, 0, width, height);
  _sceneCamera->attach(osg::Camera::COLOR_BUFFER, _sceneTexture.get());
  _sceneCamera->attach(osg::Camera::DEPTH_BUFFER, GL_DEPTH_COMPONENT24);
  _sceneCamera->setCullCallback(new detail::CullSubjectChildren(this));
  _quad->getOrCreateStateSet()->setTextureAttributeAndModes(kSceneUnit, _sceneTexture.get());
}

void ColorBalancePass::traverse(osg::NodeVisitor& nv) {
  osgUtil::CullVisitor* cv = nv.asCullVisitor();
  if (!cv) {
    osg::Group::traverse(nv);
    return;
  }
  const osg::Viewport* viewport = cv->getViewport();
  if (!viewport) return;
  const int width = static_cast<int>(viewport->width());
  const int height = static_cast<int>(viewport->height());
  if (width <= 0 || height <= 0) return;
  if (width != _sceneWidth || height != _sceneHeight) buildSceneTarget(width, height);

  if (_mode == Lut3d && (_lutDirty || !_lutImage)) rebakeLut();
  osg::StateSet* state = _quad->getOrCreateStateSet();
  state->setAttributeAndModes(
      _mode == Lut3d ? _lutProgram.get() : _fieldProgram.get(),
      osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE | osg::StateAttribute::PROTECTED);

  // The children see what the culling camera would give them.
  if (const osg::Camera* camera = cv->getCurrentCamera()) {
    _sceneCamera->setClearColor(camera->getClearColor());
  }
  _sceneCamera->setComputeNearFarMode(cv->getComputeNearFarMode());
  _sceneCamera->setNearFarRatio(cv->getNearFarRatio());
  _sceneCamera->setCullMask(cv->getTraversalMask());
  _sceneCamera->accept(*cv);
  _quadCamera->accept(*cv);
}

}  // namespace osgCamCtl
