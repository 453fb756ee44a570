#include "camctl/ar/ObjectRenderer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <osg/ComputeBoundsVisitor>
#include <osgDB/ReadFile>

#include "camctl/Error.h"
#include "common/OsgViewMatrix.h"
#include "osgCamCtl/ColorBalancePass.h"
#include "osgCamCtl/HeadlessContext.h"

namespace camctl::ar {

osg::ref_ptr<osg::MatrixTransform> ObjectRenderer::loadModel(const std::string& path, double scale,
                                                             const Eigen::Vector3d& offset) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw Error("model '" + path + "': no such file");
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw Error("model scale must be positive, not " + std::to_string(scale));
  osg::ref_ptr<osg::Node> model;
  try {
    model = osgDB::readRefNodeFile(path);
  } catch (const std::exception& e) {
    throw Error("model '" + path + "': cannot read it (" + e.what() + ")");
  }
  if (!model) throw Error("model '" + path + "': OSG cannot read it (unknown format or corrupt)");
  osg::ComputeBoundsVisitor bounds;
  model->accept(bounds);
  if (!bounds.getBoundingBox().valid()) throw Error("model '" + path + "': it has no geometry");
  osg::ref_ptr<osg::MatrixTransform> placed = new osg::MatrixTransform;
  placed->setMatrix(osg::Matrixd::scale(scale, scale, scale) *
                    osg::Matrixd::translate(offset.x(), offset.y(), offset.z()));
  placed->getOrCreateStateSet()->setMode(GL_NORMALIZE, osg::StateAttribute::ON);
  placed->addChild(model);
  return placed;
}

ObjectRenderer::ObjectRenderer(osg::Node* placedModel, const common::CameraIntrinsics& intrinsics,
                               int renderSize, int lutSize)
    : _intrinsics(intrinsics) {
  if (renderSize < 16) throw Error("render size must be at least 16 pixels");
  _width = std::min(renderSize, intrinsics.width);
  _height = std::min(renderSize, intrinsics.height);
  osg::ComputeBoundsVisitor bounds;
  placedModel->accept(bounds);
  const osg::BoundingBox& box = bounds.getBoundingBox();
  _boxMin = Eigen::Vector3d(box.xMin(), box.yMin(), box.zMin());
  _boxMax = Eigen::Vector3d(box.xMax(), box.yMax(), box.zMax());

  osgCamCtl::HeadlessContext::Options options;
  options.width = _width;
  options.height = _height;
  options.readDepth = false;
  _context = std::make_unique<osgCamCtl::HeadlessContext>(options);
  osg::Camera* camera = _context->camera();
  camera->setClearColor(osg::Vec4(0.0f, 0.0f, 0.0f, 0.0f));  // alpha 0: the video shows
  camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  _balance = new osgCamCtl::ColorBalancePass;
  if (lutSize > 0) {
    _balance->setMode(osgCamCtl::ColorBalancePass::Lut3d, lutSize);  // throws for a bad size
  } else {
    _balance->setMode(osgCamCtl::ColorBalancePass::Field);
  }
  _balance->addChild(placedModel);
  _context->setSceneData(_balance.get());
}

ObjectRenderer::~ObjectRenderer() = default;

std::string ObjectRenderer::glRenderer() {
  return _context->renderer();
}

ObjectLayer ObjectRenderer::render(const MarkerPose& pose, const camctl::ColorField* field) {
  const common::CameraIntrinsics& k = _intrinsics;
  // The model's box in the image: its pixel extent and depth range.
  double u0 = 1e30, v0 = 1e30, u1 = -1e30, v1 = -1e30, zMin = 1e30, zMax = -1e30;
  bool behind = false;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p((corner & 1) ? _boxMax.x() : _boxMin.x(),
                            (corner & 2) ? _boxMax.y() : _boxMin.y(),
                            (corner & 4) ? _boxMax.z() : _boxMin.z());
    const Eigen::Vector3d c = pose.rotation * p + pose.translation;
    zMin = std::min(zMin, c.z());
    zMax = std::max(zMax, c.z());
    if (c.z() <= 1e-4) {
      behind = true;
      continue;
    }
    const Eigen::Vector2d pixel = k.project(c);
    const double u = pixel.x(), v = pixel.y();
    u0 = std::min(u0, u);
    u1 = std::max(u1, u);
    v0 = std::min(v0, v);
    v1 = std::max(v1, v);
  }
  if (zMax <= 1e-4) return {};  // entirely behind the camera
  if (behind) {
    u0 = 0;
    v0 = 0;
    u1 = k.width;
    v1 = k.height;
  }
  // Clip to the frame (pixel edges at ±0.5).
  u0 = std::max(u0, -0.5);
  v0 = std::max(v0, -0.5);
  u1 = std::min(u1, k.width - 0.5);
  v1 = std::min(v1, k.height - 0.5);
  if (u1 <= u0 || v1 <= v0) return {};

  // The window: _width × _height pixels at 1:1 when the box fits, else scaled.
  const double boxWidth = u1 - u0 + 2.0, boxHeight = v1 - v0 + 2.0;
  const double scale = std::max({1.0, boxWidth / _width, boxHeight / _height});
  const int rw = static_cast<int>(std::ceil(_width * scale));
  const int rh = static_cast<int>(std::ceil(_height * scale));
  int rx = static_cast<int>(std::floor(0.5 * (u0 + u1) - 0.5 * rw + 0.5));
  int ry = static_cast<int>(std::floor(0.5 * (v0 + v1) - 0.5 * rh + 0.5));
  if (scale == 1.0) {  // keep the window inside the frame where it fits
    rx = std::clamp(rx, 0, std::max(0, k.width - rw));
    ry = std::clamp(ry, 0, std::max(0, k.height - rh));
  }

  // Off-centre frustum through the window's pixel edges (OpenCV pixel centres at
  // integers: column rx spans [rx − ½, rx + ½]). Eye space is OpenCV's camera with y and z
  // flipped (OSG: y up, looking down −z).
  const double zNear = std::max(1e-3, 0.5 * std::max(zMin, 1e-3));
  const double zFar = std::max(zNear * 2.0, 2.0 * zMax);
  const double left = zNear * ((rx - 0.5) - k.cx) / k.fx;
  const double right = zNear * ((rx + rw - 0.5) - k.cx) / k.fx;
  const double top = zNear * (k.cy - (ry - 0.5)) / k.fy;
  const double bottom = zNear * (k.cy - (ry + rh - 0.5)) / k.fy;
  osg::Camera* camera = _context->camera();
  camera->setProjectionMatrixAsFrustum(left, right, bottom, top, zNear, zFar);
  // View: X_eye = F (R X_card + t), F = diag(1, −1, −1).
  camera->setViewMatrix(common::osgViewMatrix(pose.rotation, pose.translation));

  if (field && !field->isIdentity()) {
    _balance->setBlend(1.0f);
    _balance->setField(*field);
  } else {
    // Blend 0: both shaders pass the rendering through exactly, and the field (and, in
    // Lut3d mode, its baked LUT) stays for the next balanced render.
    _balance->setBlend(0.0f);
  }
  _context->frame();

  const osg::Image* image = _context->color();
  const cv::Mat rgba(image->t(), image->s(), CV_8UC4, const_cast<unsigned char*>(image->data()));
  ObjectLayer layer;
  cv::Mat flipped;
  cv::flip(rgba, flipped, 0);  // GL rows are bottom-up
  cv::cvtColor(flipped, layer.bgra, cv::COLOR_RGBA2BGRA);
  layer.rect = cv::Rect(rx, ry, rw, rh);
  return layer;
}

void compositeLayer(cv::Mat& frame, const ObjectLayer& layer) {
  if (layer.empty()) return;
  cv::Mat bgra = layer.bgra;
  if (bgra.cols != layer.rect.width || bgra.rows != layer.rect.height)
    cv::resize(layer.bgra, bgra, layer.rect.size(), 0, 0, cv::INTER_LINEAR);
  const cv::Rect visible = layer.rect & cv::Rect(0, 0, frame.cols, frame.rows);
  for (int y = visible.y; y < visible.y + visible.height; ++y) {
    cv::Vec3b* out = frame.ptr<cv::Vec3b>(y);
    const cv::Vec4b* in = bgra.ptr<cv::Vec4b>(y - layer.rect.y);
    for (int x = visible.x; x < visible.x + visible.width; ++x) {
      const cv::Vec4b& p = in[x - layer.rect.x];
      const int a = p[3];
      if (a == 0) continue;
      cv::Vec3b& q = out[x];
      for (int c = 0; c < 3; ++c)
        q[c] = static_cast<uchar>((p[c] * a + q[c] * (255 - a) + 127) / 255);
    }
  }
}

}  // namespace camctl::ar
