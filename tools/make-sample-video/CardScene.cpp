#include "CardScene.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Texture2D>

#include "camctl/DeterministicRandom.h"
#include "camctl/Error.h"
#include "camctl/color/ColorSpace.h"
#include "common/ImageIO.h"
#include "common/OsgViewMatrix.h"
#include "osgCamCtl/HeadlessContext.h"

namespace camctl::samplevideo {

namespace {

constexpr double kNear = 0.02, kFar = 10.0;

osg::ref_ptr<osg::Texture2D> texture(osg::Image* image, bool repeat) {
  osg::ref_ptr<osg::Texture2D> t = new osg::Texture2D(image);
  t->setResizeNonPowerOfTwoHint(false);
  t->setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR_MIPMAP_LINEAR);
  t->setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
  t->setMaxAnisotropy(8.0f);
  const osg::Texture::WrapMode wrap = repeat ? osg::Texture::REPEAT : osg::Texture::CLAMP_TO_EDGE;
  t->setWrap(osg::Texture::WRAP_S, wrap);
  t->setWrap(osg::Texture::WRAP_T, wrap);
  return t;
}

// A textured quad in the plane z, corners (x0, y0)-(x1, y1), texture repeated `tiles` times.
osg::ref_ptr<osg::Geode> quad(double x0, double y0, double x1, double y1, double z, double tiles,
                              osg::Texture2D* tex) {
  osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
  vertices->push_back(osg::Vec3(x0, y0, z));
  vertices->push_back(osg::Vec3(x1, y0, z));
  vertices->push_back(osg::Vec3(x1, y1, z));
  vertices->push_back(osg::Vec3(x0, y1, z));
  osg::ref_ptr<osg::Vec2Array> uv = new osg::Vec2Array;
  uv->push_back(osg::Vec2(0, 0));
  uv->push_back(osg::Vec2(tiles, 0));
  uv->push_back(osg::Vec2(tiles, tiles));
  uv->push_back(osg::Vec2(0, tiles));
  osg::ref_ptr<osg::Vec4Array> colors = new osg::Vec4Array;
  colors->push_back(osg::Vec4(1, 1, 1, 1));
  osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
  geometry->setVertexArray(vertices);
  geometry->setTexCoordArray(0, uv);
  geometry->setColorArray(colors, osg::Array::BIND_OVERALL);
  geometry->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, 4));
  geometry->getOrCreateStateSet()->setTextureAttributeAndModes(0, tex, osg::StateAttribute::ON);
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(geometry);
  return geode;
}

// A seeded wood-like table texture: low-frequency blotches and grain, warm mid-brown.
cv::Mat tableTexture(std::uint32_t seed) {
  DeterministicRandom random(seed ^ 0x7ab1e5u);
  cv::Mat coarse(16, 16, CV_32F), grain(256, 8, CV_32F);
  for (int i = 0; i < coarse.rows * coarse.cols; ++i)
    coarse.at<float>(i) = static_cast<float>(random.uniform());
  for (int i = 0; i < grain.rows * grain.cols; ++i)
    grain.at<float>(i) = static_cast<float>(random.uniform());
  cv::Mat a, b;
  cv::resize(coarse, a, cv::Size(512, 512), 0, 0, cv::INTER_CUBIC);
  cv::resize(grain, b, cv::Size(512, 512), 0, 0, cv::INTER_LINEAR);
  cv::Mat bgr(512, 512, CV_8UC3);
  for (int y = 0; y < 512; ++y) {
    for (int x = 0; x < 512; ++x) {
      const double v = 0.75 + 0.25 * a.at<float>(y, x) + 0.12 * (b.at<float>(y, x) - 0.5);
      bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<std::uint8_t>(62 * v),
                                          cv::saturate_cast<std::uint8_t>(98 * v),
                                          cv::saturate_cast<std::uint8_t>(140 * v));
    }
  }
  return bgr;
}

}  // namespace

CardScene::CardScene(const common::MarkerCard& card, const common::CameraIntrinsics& intrinsics,
                     double illumination, int supersample, std::uint32_t seed)
    : _card(card), _intrinsics(intrinsics), _illumination(illumination), _supersample(supersample) {
  const cv::Mat cardBgr = cv::imread(card.imagePath(), cv::IMREAD_COLOR);
  if (cardBgr.empty())
    throw Error(std::string("card image '").append(card.imagePath()).append("': cannot read it"));
  for (int i = 0; i < 256; ++i) {
    _linear[i] = static_cast<float>(illumination * srgbToLinear(i / 255.0));
  }

  _root = new osg::Group;
  const double w = card.size().x() / 2, h = card.size().y() / 2;
  _root->addChild(
      quad(-w, -h, w, h, 0.0, 1.0, texture(osgCamCtl::ImageIO::toImage(cardBgr), false)));
  _root->addChild(quad(-0.6, -0.6, 0.6, 0.6, -0.0004, 3.0,
                       texture(osgCamCtl::ImageIO::toImage(tableTexture(seed)), true)));
  _root->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);

  osgCamCtl::HeadlessContext::Options options;
  options.width = intrinsics.width * supersample;
  options.height = intrinsics.height * supersample;
  options.readDepth = false;
  _context = std::make_unique<osgCamCtl::HeadlessContext>(options);
  _context->setSceneData(_root.get());
  osg::Camera* camera = _context->camera();
  camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  camera->setClearColor(osg::Vec4(0.05f, 0.05f, 0.06f, 1.0f));
  // OpenCV intrinsics → an off-axis frustum; pixel edges are at cx + 0.5 ± …
  const double fx = intrinsics.fx, fy = intrinsics.fy;
  const double left = -(intrinsics.cx + 0.5) / fx * kNear;
  const double right = (intrinsics.width - intrinsics.cx - 0.5) / fx * kNear;
  const double top = (intrinsics.cy + 0.5) / fy * kNear;
  const double bottom = -(intrinsics.height - intrinsics.cy - 0.5) / fy * kNear;
  camera->setProjectionMatrixAsFrustum(left, right, bottom, top, kNear, kFar);
}

CardScene::~CardScene() = default;

void CardScene::renderOne(const CameraPose& pose, const Highlight& highlight,
                          std::vector<float>& sum) {
  // OpenCV camera (x right, y down, z forward) → OSG eye (x right, y up, −z forward).
  _context->camera()->setViewMatrix(common::osgViewMatrix(pose.rotation, pose.translation));
  _context->frame();
  const osg::Image& image = *_context->color();

  const int width = _intrinsics.width, height = _intrinsics.height, ss = _supersample;
  const float scale = 1.0f / static_cast<float>(ss * ss);
  const int renderedHeight = height * ss;
  // Highlight: pixel ray → card plane (z = 0) in card coordinates.
  const Eigen::Matrix3d toCard = pose.rotation.transpose();
  const Eigen::Vector3d centre = -toCard * pose.translation;
  const double halfW = _card.size().x() / 2, halfH = _card.size().y() / 2;
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      float rgb[3] = {0, 0, 0};
      for (int sy = 0; sy < ss; ++sy) {
        const unsigned char* row = image.data(0, renderedHeight - 1 - (v * ss + sy));
        for (int sx = 0; sx < ss; ++sx) {
          const unsigned char* p = row + 4 * (u * ss + sx);
          for (int k = 0; k < 3; ++k) rgb[k] += _linear[p[k]];
        }
      }
      float added = 0.0f;
      if (highlight.active) {
        const Eigen::Vector3d ray =
            toCard * Eigen::Vector3d((u - _intrinsics.cx) / _intrinsics.fx,
                                     (v - _intrinsics.cy) / _intrinsics.fy, 1.0);
        if (ray.z() < 0.0) {
          const Eigen::Vector3d hit = centre - centre.z() / ray.z() * ray;
          if (std::abs(hit.x()) <= halfW && std::abs(hit.y()) <= halfH) {
            added = static_cast<float>(_illumination * highlight.at(hit.head<2>()));
          }
        }
      }
      float* out = &sum[(static_cast<std::size_t>(v) * width + u) * 3];
      for (int k = 0; k < 3; ++k) out[k] += rgb[k] * scale + added;
    }
  }
}

std::vector<float> CardScene::render(const std::vector<CameraPose>& poses,
                                     const Highlight& highlight) {
  std::vector<float> sum(static_cast<std::size_t>(_intrinsics.width) * _intrinsics.height * 3,
                         0.0f);
  for (const CameraPose& pose : poses) renderOne(pose, highlight, sum);
  const float scale = 1.0f / static_cast<float>(poses.size());
  for (float& value : sum) value *= scale;
  return sum;
}

}  // namespace camctl::samplevideo
