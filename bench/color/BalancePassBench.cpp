// bench_color_pass: frame time of osgCamCtl::ColorBalancePass (thesis ch. 5 §3,
// Algorithm 2; issue 7 "Figures") rendered headless through osgCamCtl::HeadlessContext
// (EGL; Mesa llvmpipe here, so these are CPU-rasterizer times). The scene is a
// full-screen textured quad showing a photo-like test frame; the baseline is the same
// scene without the pass (render + read-back), and the pass's cost is the difference.
//
//   bench_color_pass [--quick] [--size WxH] [--frames N]
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Notify>
#include <osg/TexEnv>
#include <osg/Texture2D>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "camctl/color/ColorSpace.h"
#include "osgCamCtl/ColorBalancePass.h"
#include "osgCamCtl/HeadlessContext.h"

namespace {

using Eigen::Vector3d;

// A photo-like RGB8 frame: smooth gradients and a little noise (as bench_color).
osg::ref_ptr<osg::Image> testImage(int width, int height) {
  osg::ref_ptr<osg::Image> image = new osg::Image;
  image->allocateImage(width, height, 1, GL_RGB, GL_UNSIGNED_BYTE);
  std::mt19937 random(2);
  std::normal_distribution<float> noise(0.0f, 0.01f);
  for (int y = 0; y < height; ++y) {
    unsigned char* row = image->data(0, y);
    for (int x = 0; x < width; ++x) {
      const float u = static_cast<float>(x) / static_cast<float>(width);
      const float v = static_cast<float>(y) / static_cast<float>(height);
      const float value[3] = {u, v, 0.5f + 0.5f * std::sin(6.2831853f * (u + 2.0f * v))};
      for (int c = 0; c < 3; ++c) {
        row[3 * x + c] = static_cast<unsigned char>(
            std::lround(255.0f * std::clamp(value[c] + noise(random), 0.0f, 1.0f)));
      }
    }
  }
  return image;
}

osg::ref_ptr<osg::Geode> imageQuad(osg::Image* image) {
  osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(image);
  texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
  texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
  texture->setResizeNonPowerOfTwoHint(false);
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(
      osg::createTexturedQuadGeometry(osg::Vec3(0, 0, 0), osg::Vec3(1, 0, 0), osg::Vec3(0, 1, 0)));
  osg::StateSet* state = geode->getOrCreateStateSet();
  state->setTextureAttributeAndModes(0, texture.get());
  state->setTextureAttribute(0, new osg::TexEnv(osg::TexEnv::REPLACE));
  state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  state->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
  return geode;
}

// The synthetic camera change of bench_color.
std::vector<camctl::ColorCorrespondence> references(std::size_t count, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<camctl::ColorCorrespondence> pairs;
  for (std::size_t i = 0; i < count; ++i) {
    const Vector3d lab = camctl::srgbToLab({unit(random), unit(random), unit(random)});
    const double l = std::clamp(lab.x(), 0.0, 100.0);
    pairs.push_back({lab,
                     {100.0 * std::pow(l / 100.0, 0.8) + 2.0, 1.1 * lab.y() - 0.15 * lab.z() + 3.0,
                      0.15 * lab.y() + 0.9 * lab.z() - 4.0 + 0.002 * lab.y() * lab.y()}});
  }
  return pairs;
}

double medianFrameMs(osgCamCtl::HeadlessContext& context, int frames) {
  for (int i = 0; i < 2; ++i) context.frame();  // warm-up: shaders, textures, FBOs
  std::vector<double> ms;
  for (int i = 0; i < frames; ++i) {
    const auto start = std::chrono::steady_clock::now();
    context.frame();
    ms.push_back(1e3 *
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (!std::getenv("OSG_NOTIFY_LEVEL")) osg::setNotifyLevel(osg::WARN);
  int width = 1920, height = 1080, frames = 5;
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
      width = 64;
      height = 36;
      frames = 1;
    } else if (std::strcmp(argv[i], "--size") == 0 && i + 1 < argc &&
               std::sscanf(argv[i + 1], "%dx%d", &width, &height) == 2 && width > 0 && height > 0) {
      ++i;
    } else if (std::strcmp(argv[i], "--frames") == 0 && i + 1 < argc) {
      frames = std::max(1, std::atoi(argv[++i]));
    } else {
      std::fprintf(stderr, "usage: bench_color_pass [--quick] [--size WxH] [--frames N]\n");
      return 2;
    }
  }
  osgCamCtl::HeadlessContext context(osgCamCtl::HeadlessContext::Options{width, height, 24, false});
  osg::Camera* camera = context.camera();
  camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  camera->setProjectionMatrix(osg::Matrixd::ortho2D(0.0, 1.0, 0.0, 1.0));
  camera->setViewMatrix(osg::Matrixd::identity());
  const osg::ref_ptr<osg::Image> image = testImage(width, height);
  const osg::ref_ptr<osg::Geode> quad = imageQuad(image.get());

  std::printf("# ColorBalancePass frame time%s\n\n", quick ? " (quick smoke run)" : "");
  std::printf(
      "%dx%d, headless EGL (HeadlessContext; Mesa llvmpipe on this machine), median of %d "
      "frames after 2 warm-up frames; each frame includes the color read-back.\n\n",
      width, height, frames);
  std::printf("| configuration | frame ms | pass ms (minus baseline) | Mpixel/s |\n");
  std::printf("|---|---:|---:|---:|\n");
  context.setSceneData(quad.get());
  const double baseline = medianFrameMs(context, frames);
  std::printf("| baseline: the scene without the pass | %.1f | — | — |\n", baseline);
  const double pixels = static_cast<double>(width) * height;
  const auto row = [&](const std::string& name,
                       const std::function<void(osgCamCtl::ColorBalancePass&)>& set) {
    osg::ref_ptr<osgCamCtl::ColorBalancePass> pass = new osgCamCtl::ColorBalancePass;
    set(*pass);
    pass->addChild(quad.get());
    context.setSceneData(pass.get());
    const double ms = medianFrameMs(context, frames);
    const double passMs = std::max(ms - baseline, 1e-3);
    std::printf("| %s | %.1f | %.1f | %.1f |\n", name.c_str(), ms, passMs, 1e-3 * pixels / passMs);
  };
  for (std::size_t n : {10u, 50u, 256u}) {
    row("Field mode, Shepard, " + std::to_string(n) + " references",
        [&](auto& pass) { pass.setCorrespondences(references(n, 150)); });
  }
  row("Field mode, inverse quadric, 50 references", [&](auto& pass) {
    pass.setKernel(camctl::RbfKernel::inverseQuadric());
    pass.setCorrespondences(references(50, 150));
  });
  for (int size : {33, 65}) {
    row("Lut3d mode, " + std::to_string(size) + "³, tetrahedral, 50 references", [&](auto& pass) {
      pass.setCorrespondences(references(50, 150));
      pass.setMode(osgCamCtl::ColorBalancePass::Lut3d, size);
    });
  }
  return 0;
}
