#include "Balancer.h"

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/TexEnv>
#include <osg/Texture2D>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>

#include "camctl/color/ColorSpace.h"
#include "camctl/color/SrgbPixels.h"
#include "common/ImageIO.h"
#include "osgCamCtl/ColorBalancePass.h"
#include "osgCamCtl/HeadlessContext.h"

namespace camctl::balance {

std::vector<float> toSrgbFloats(const cv::Mat& bgr) {
  std::vector<float> rgb(static_cast<std::size_t>(bgr.rows) * bgr.cols * 3);
  std::size_t i = 0;
  for (int y = 0; y < bgr.rows; ++y) {
    const auto* row = bgr.ptr<cv::Vec3b>(y);
    for (int x = 0; x < bgr.cols; ++x) {
      for (int c = 2; c >= 0; --c) rgb[i++] = static_cast<float>(row[x][c]) / 255.0f;
    }
  }
  return rgb;
}

cv::Mat fromSrgbFloats(const std::vector<float>& rgb, int width, int height) {
  cv::Mat bgr(height, width, CV_8UC3);
  std::size_t i = 0;
  for (int y = 0; y < height; ++y) {
    auto* row = bgr.ptr<cv::Vec3b>(y);
    for (int x = 0; x < width; ++x) {
      for (int c = 2; c >= 0; --c) {
        const float v = std::clamp(rgb[i++], 0.0f, 1.0f);
        row[x][c] = static_cast<unsigned char>(std::lround(v * 255.0f));
      }
    }
  }
  return bgr;
}

cv::Mat applyLut(const cv::Mat& bgr, const camctl::ColorLut3d& lut) {
  // The 8-bit path (fixed-point tetrahedral, within 1/255 of the float path): the image
  // is 8-bit already, so nothing is converted to floats and back.
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);  // a new, continuous buffer
  const std::span<std::uint8_t> bytes(rgb.data, rgb.total() * rgb.elemSize());
  lut.applyToSrgb8(bytes, bytes, 3);
  cv::Mat out;
  cv::cvtColor(rgb, out, cv::COLOR_RGB2BGR);
  return out;
}

cv::Mat balanceOnCpu(const cv::Mat& bgr, const camctl::ColorField& field, double blend,
                     const camctl::ColorLut3d* lut) {
  if (lut) return applyLut(bgr, *lut);
  std::vector<float> rgb = toSrgbFloats(bgr);
  field.applyToSrgb(rgb, rgb, 3, blend);
  return fromSrgbFloats(rgb, bgr.cols, bgr.rows);
}

camctl::SrgbTransform blendedTransform(const camctl::AffineColorMap& map, double blend) {
  return [map, blend](const Eigen::Vector3d& srgb) -> Eigen::Vector3d {
    const Eigen::Vector3d lab = camctl::srgbToLab(srgb);
    return camctl::labToSrgb(lab + blend * (map.apply(lab) - lab));
  };
}

cv::Mat balanceOnCpu(const cv::Mat& bgr, const camctl::AffineColorMap& map, double blend,
                     const camctl::ColorLut3d* lut) {
  if (lut) return applyLut(bgr, *lut);
  std::vector<float> rgb = toSrgbFloats(bgr);
  camctl::transformSrgbPixels(
      rgb, rgb, 3, 0,
      [&](const Eigen::Vector3d& lab) -> Eigen::Vector3d {
        return lab + blend * (map.apply(lab) - lab);
      },
      "affine map");
  return fromSrgbFloats(rgb, bgr.cols, bgr.rows);
}

cv::Mat balanceOnGpu(const cv::Mat& bgr, const camctl::ColorField& field, double blend,
                     std::optional<int> lutSize) {
  osgCamCtl::HeadlessContext context(
      osgCamCtl::HeadlessContext::Options{bgr.cols, bgr.rows, 24, false});
  osg::Camera* camera = context.camera();
  camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  camera->setProjectionMatrix(osg::Matrixd::ortho2D(0.0, 1.0, 0.0, 1.0));
  camera->setViewMatrix(osg::Matrixd::identity());

  // The image as an exact texture on a quad covering the viewport: each fragment centre
  // samples exactly one texel.
  osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(osgCamCtl::ImageIO::toImage(bgr));
  texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
  texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
  texture->setResizeNonPowerOfTwoHint(false);
  texture->setUseHardwareMipMapGeneration(false);
  osg::ref_ptr<osg::Geometry> quad = osg::createTexturedQuadGeometry(
      osg::Vec3(0.0f, 0.0f, 0.0f), osg::Vec3(1.0f, 0.0f, 0.0f), osg::Vec3(0.0f, 1.0f, 0.0f));
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(quad.get());
  osg::StateSet* state = geode->getOrCreateStateSet();
  state->setTextureAttributeAndModes(0, texture.get());
  state->setTextureAttribute(0, new osg::TexEnv(osg::TexEnv::REPLACE));
  state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  state->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);

  osg::ref_ptr<osgCamCtl::ColorBalancePass> pass = new osgCamCtl::ColorBalancePass;
  pass->setField(field);
  pass->setBlend(static_cast<float>(blend));
  if (lutSize) pass->setMode(osgCamCtl::ColorBalancePass::Lut3d, *lutSize);
  pass->addChild(geode.get());
  context.setSceneData(pass.get());
  context.frame();
  return osgCamCtl::ImageIO::toBgr(*context.color());
}

}  // namespace camctl::balance
