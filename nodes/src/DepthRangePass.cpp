#include "osgCamCtl/DepthRangePass.h"

#include <osgUtil/CullVisitor>

#include <algorithm>
#include <sstream>

#include "FullScreenPass.h"
#include "camctl/Error.h"

namespace osgCamCtl {

namespace {

// Near plane floor of an automatic perspective clip range, relative to the far plane:
// keeps 24-bit depth precise to ~1e-4 of the far distance.
constexpr double kNearFloor = 1e-3;

bool isOrthographic(const osg::Matrixd& p) {
  return p(0, 3) == 0.0 && p(1, 3) == 0.0 && p(2, 3) == 0.0;
}

// `projection` with its near and far planes replaced, keeping the field of view.
osg::Matrixd withClipPlanes(const osg::Matrixd& projection, double zNear, double zFar) {
  double left = 0, right = 0, bottom = 0, top = 0, oldNear = 0, oldFar = 0;
  if (isOrthographic(projection)) {
    projection.getOrtho(left, right, bottom, top, oldNear, oldFar);
    return osg::Matrixd::ortho(left, right, bottom, top, zNear, zFar);
  }
  projection.getFrustum(left, right, bottom, top, oldNear, oldFar);
  const double scale = zNear / oldNear;
  return osg::Matrixd::frustum(left * scale, right * scale, bottom * scale, top * scale, zNear,
                               zFar);
}

// The near/far planes of `projection` (both ways of building it in OSG).
bool clipPlanesOf(const osg::Matrixd& projection, double& zNear, double& zFar) {
  double left = 0, right = 0, bottom = 0, top = 0;
  if (isOrthographic(projection)) return projection.getOrtho(left, right, bottom, top, zNear, zFar);
  return projection.getFrustum(left, right, bottom, top, zNear, zFar);
}

}  // namespace

DepthRangePass::DepthRangePass() {
  _result = detail::floatTexture(1, 1, GL_RG32F, GL_RG);
  _depthToEye = new osg::Uniform("camctl_depthToEye", osg::Vec2f(-1.0f, -1.0f));
  _orthographic = new osg::Uniform("camctl_orthographic", 0.0f);
}

DepthRangePass::DepthRangePass(const DepthRangePass& other, const osg::CopyOp& copyop)
    : osg::Group(other, copyop),
      _resolution(other._resolution),
      _traversalMask(other._traversalMask),
      _clipRange(other._clipRange),
      _readBack(other._readBack),
      _drawChildren(other._drawChildren),
      _inputDepth(other._inputDepth),
      _inputProjection(other._inputProjection) {
  _result = detail::floatTexture(1, 1, GL_RG32F, GL_RG);
  _depthToEye = new osg::Uniform("camctl_depthToEye", osg::Vec2f(-1.0f, -1.0f));
  _orthographic = new osg::Uniform("camctl_orthographic", 0.0f);
}

DepthRangePass::~DepthRangePass() = default;

void DepthRangePass::setResolution(const osg::Vec2i& resolution) {
  const bool automatic = resolution.x() == 0 && resolution.y() == 0;
  if (!automatic && (resolution.x() <= 0 || resolution.y() <= 0 || resolution.x() > 16384 ||
                     resolution.y() > 16384)) {
    std::ostringstream message;
    message << "DepthRangePass: resolution " << resolution.x() << "x" << resolution.y()
            << " must be 1..16384 on each side, or 0x0 to follow the viewport";
    throw camctl::Error(message.str());
  }
  _resolution = resolution;
}

void DepthRangePass::setClipRange(const camctl::DepthRange& range) {
  const bool automatic = range.near == 0.0 && range.far == 0.0;
  if (!automatic && !(range.ordered() && range.near > 0.0)) {
    std::ostringstream message;
    message << "DepthRangePass: clip range [" << range.near << ", " << range.far
            << "] must satisfy 0 < near < far < infinity, or be {0, 0} for automatic";
    throw camctl::Error(message.str());
  }
  _clipRange = range;
}

void DepthRangePass::setReadBack(bool readBack) {
  if (readBack == _readBack) return;
  _readBack = readBack;
  _builtSize = {0, 0};  // re-attach the result image
}

void DepthRangePass::setInputDepthTexture(osg::Texture2D* depth, const osg::Matrixd& projection) {
  _inputDepth = depth;
  _inputProjection = projection;
  _builtSize = {0, 0};
}

std::optional<camctl::DepthRange> DepthRangePass::sceneRange() const {
  if (!_readBack || !_resultImage || !_resultImage->data()) return std::nullopt;
  const auto* texel = reinterpret_cast<const float*>(_resultImage->data());
  const double lo = texel[0], hi = texel[1];
  if (!(lo > 0.0 && hi >= lo)) return std::nullopt;  // nothing rendered (or not yet)
  return camctl::DepthRange{lo, hi};
}

void DepthRangePass::build(const osg::Vec2i& size) {
  _builtSize = size;
  _builtWithInput = _inputDepth.valid();
  _sizes.assign(1, size);
  osg::Vec2i s = size;
  do {  // ch. 4 Fig. 12: halve (rounding up) until one texel remains
    s = osg::Vec2i((s.x() + 1) / 2, (s.y() + 1) / 2);
    _sizes.push_back(s);
  } while (s.x() > 1 || s.y() > 1);

  _depthCamera = nullptr;
  _depthTexture = nullptr;
  if (!_inputDepth) {
    _depthTexture = new osg::Texture2D;
    _depthTexture->setTextureSize(size.x(), size.y());
    _depthTexture->setInternalFormat(GL_DEPTH_COMPONENT24);
    _depthTexture->setSourceFormat(GL_DEPTH_COMPONENT);
    _depthTexture->setSourceType(GL_FLOAT);
    _depthTexture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
    _depthTexture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
    _depthTexture->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
    _depthTexture->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
    _depthTexture->setResizeNonPowerOfTwoHint(false);

    _depthCamera = new osg::Camera;
    _depthCamera->setName("DepthRangePass depth");
    _depthCamera->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
    _depthCamera->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
    _depthCamera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
    _depthCamera->setClearMask(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    _depthCamera->setClearColor(osg::Vec4(0.0f, 0.0f, 0.0f, 0.0f));
    _depthCamera->setClearDepth(1.0);
    _depthCamera->setViewport(0, 0, size.x(), size.y());
    _depthCamera->attach(osg::Camera::COLOR_BUFFER, GL_RGBA8);
    _depthCamera->attach(osg::Camera::DEPTH_BUFFER, _depthTexture.get());
    _depthCamera->setCullCallback(new detail::CullSubjectChildren(this));
  }

  osg::ref_ptr<osg::Program> first = detail::fullScreenProgram("depth_reduce_first.frag");
  osg::ref_ptr<osg::Program> later = detail::fullScreenProgram("depth_reduce.frag");
  _reductionCameras.clear();
  _reductionTextures.clear();
  const std::size_t passes = _sizes.size() - 1;
  for (std::size_t i = 0; i < passes; ++i) {
    const osg::Vec2i& out = _sizes[i + 1];
    const bool last = i + 1 == passes;
    osg::ref_ptr<osg::Texture2D> target =
        last ? _result : detail::floatTexture(out.x(), out.y(), GL_RG32F, GL_RG);
    osg::Texture2D* input = i == 0 ? (_inputDepth ? _inputDepth.get() : _depthTexture.get())
                                   : _reductionTextures.back().get();
    osg::ref_ptr<osg::Camera> camera =
        detail::fullScreenPassCamera(target.get(), i == 0 ? first.get() : later.get(), 0);
    camera->setName("DepthRangePass reduction");
    osg::StateSet* state = camera->getOrCreateStateSet();
    state->setTextureAttributeAndModes(0, input, osg::StateAttribute::ON);
    state->addUniform(new osg::Uniform("camctl_input", 0));
    state->addUniform(new osg::Uniform(
        "camctl_inputSize",
        osg::Vec2f(static_cast<float>(_sizes[i].x()), static_cast<float>(_sizes[i].y()))));
    if (i == 0) {
      state->addUniform(_depthToEye.get());
      state->addUniform(_orthographic.get());
    }
    if (last && _readBack) {
      _resultImage = new osg::Image;
      _resultImage->allocateImage(1, 1, 1, GL_RGBA, GL_FLOAT);
      std::fill_n(reinterpret_cast<float*>(_resultImage->data()), 4, 0.0f);
      camera->attach(osg::Camera::COLOR_BUFFER, _resultImage.get());
    }
    _reductionCameras.push_back(camera);
    _reductionTextures.push_back(target);
  }
  if (!_readBack) _resultImage = nullptr;
}

osg::Matrixd DepthRangePass::depthProjection(osgUtil::CullVisitor& cv, osg::Group& subject) const {
  const osg::Matrixd& projection = *cv.getProjectionMatrix();
  if (_clipRange.ordered()) return withClipPlanes(projection, _clipRange.near, _clipRange.far);
  const osg::BoundingSphere& bound = subject.getBound();
  if (!bound.valid()) return projection;
  const osg::Vec3d center = osg::Vec3d(bound.center()) * (*cv.getModelViewMatrix());
  const double radius = bound.radius();
  double zFar = -center.z() + radius;
  double zNear = -center.z() - radius;
  const bool orthographic = isOrthographic(projection);
  if (!orthographic) {
    if (!(zFar > 0.0)) return projection;  // everything behind the camera
    zNear = std::max(zNear, zFar * kNearFloor);
  }
  double cameraNear = 0, cameraFar = 0;
  if (cv.getComputeNearFarMode() == osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR &&
      clipPlanesOf(projection, cameraNear, cameraFar)) {
    zNear = std::max(zNear, cameraNear);
    zFar = std::min(zFar, cameraFar);
  }
  if (!(zNear < zFar)) return projection;
  return withClipPlanes(projection, zNear, zFar);
}

int DepthRangePass::cullPasses(osgUtil::CullVisitor& cv, osg::Group& subject,
                               int firstRenderOrder) {
  osg::Vec2i size = _resolution;
  if (_inputDepth) {
    size = osg::Vec2i(_inputDepth->getTextureWidth(), _inputDepth->getTextureHeight());
  } else if (size.x() == 0 || size.y() == 0) {
    const osg::Viewport* viewport = cv.getViewport();
    if (!viewport) return firstRenderOrder;
    size = osg::Vec2i(static_cast<int>(viewport->width()), static_cast<int>(viewport->height()));
  }
  if (size.x() <= 0 || size.y() <= 0) return firstRenderOrder;
  if (size != _builtSize || _builtWithInput != _inputDepth.valid()) build(size);

  int order = firstRenderOrder;
  const osg::Matrixd projection = _inputDepth ? _inputProjection : depthProjection(cv, subject);
  _depthProjection = projection;
  // Linear eye depth from window depth (depth_reduce_first.frag).
  _depthToEye->set(
      osg::Vec2f(static_cast<float>(projection(2, 2)), static_cast<float>(projection(3, 2))));
  _orthographic->set(isOrthographic(projection) ? 1.0f : 0.0f);
  if (_depthCamera) {
    if (auto* callback =
            dynamic_cast<detail::CullSubjectChildren*>(_depthCamera->getCullCallback()))
      callback->setSubject(&subject);
    _depthCamera->setViewMatrix(*cv.getModelViewMatrix());
    _depthCamera->setProjectionMatrix(projection);
    _depthCamera->setCullMask(_traversalMask & cv.getTraversalMask());
    _depthCamera->setRenderOrder(osg::Camera::PRE_RENDER, order++);
    _depthCamera->accept(cv);
  }
  for (osg::ref_ptr<osg::Camera>& camera : _reductionCameras) {
    camera->setRenderOrder(osg::Camera::PRE_RENDER, order++);
    camera->accept(cv);
  }
  return order;
}

void DepthRangePass::traverse(osg::NodeVisitor& nv) {
  osgUtil::CullVisitor* cv = nv.asCullVisitor();
  if (!cv) {
    osg::Group::traverse(nv);
    return;
  }
  cullPasses(*cv, *this, -10000);
  if (_drawChildren) osg::Group::traverse(nv);
}

}  // namespace osgCamCtl
