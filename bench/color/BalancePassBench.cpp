// bench_color_pass: frame time of osgCamCtl::ColorBalancePass (thesis ch. 5 §3,
// Algorithm 2; issue 7 "Figures") rendered headless through osgCamCtl::HeadlessContext
// (EGL; Mesa llvmpipe here, so these are CPU-rasterizer times). The scene is a
// full-screen textured quad showing a photo-like test frame; the baseline is the same
// scene without the pass (render + read-back), and the pass's cost is the difference.
// Rows with references changing every frame include the re-solve and, in Lut3d mode, the
// rebake. Then the accuracy of the rendered output: a frame of random 8-bit colors through
// the pass, read back, against the direct field (ColorField in double precision) — the
// must-check of issue 7 ("LUT vs direct max ΔE ≤ 0.5") on what the pass really draws.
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
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "camctl/color/ColorLut3d.h"
#include "camctl/color/ColorSpace.h"
#include "camctl/color/DeltaE.h"
#include "common/CliApp.h"
#include "common/ImageSize.h"
#include "common/RunTool.h"
#include "common/ValueParsers.h"
#include "common/ViewArguments.h"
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

// `beforeFrame(i)` runs inside the timed frame (e.g. new references every frame).
double medianFrameMs(osgCamCtl::HeadlessContext& context, int frames,
                     const std::function<void(int)>& beforeFrame = {}) {
  for (int i = 0; i < 2; ++i) context.frame();  // warm-up: shaders, textures, FBOs
  std::vector<double> ms;
  for (int i = 0; i < frames; ++i) {
    const auto start = std::chrono::steady_clock::now();
    if (beforeFrame) beforeFrame(i);
    context.frame();
    ms.push_back(1e3 *
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

// Every pixel its own uniformly random 8-bit color (the accuracy frame).
osg::ref_ptr<osg::Image> randomColors(int width, int height, unsigned seed) {
  osg::ref_ptr<osg::Image> image = new osg::Image;
  image->allocateImage(width, height, 1, GL_RGB, GL_UNSIGNED_BYTE);
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> level(0, 255);
  for (int y = 0; y < height; ++y) {
    unsigned char* row = image->data(0, y);
    for (int x = 0; x < 3 * width; ++x) row[x] = static_cast<unsigned char>(level(random));
  }
  return image;
}

struct Accuracy {
  double max = 0.0, mean = 0.0;   // ΔE2000 vs the direct field
  double maxRounded = 0.0;        // ΔE2000 vs the direct field rounded to 8 bits
  double offByMoreThanOne = 0.0;  // share of pixels with a channel > 1 level off the rounded field
};

// The rendered pass output (read back, 8 bits) against ColorField::apply on the same 8-bit
// inputs in double precision (srgbTransform: sRGB -> Lab -> field -> sRGB, clamped).
Accuracy accuracy(const osg::Image& input, const osg::Image& output,
                  const camctl::SrgbTransform& direct) {
  Accuracy a;
  std::size_t off = 0, count = 0;
  for (int y = 0; y < input.t(); ++y) {
    for (int x = 0; x < input.s(); ++x) {
      const unsigned char* in = input.data(x, y);
      const unsigned char* out = output.data(x, y);
      const Vector3d expected = direct(Vector3d(in[0], in[1], in[2]) / 255.0);
      const Vector3d rounded = (255.0 * expected).array().round() / 255.0;
      const Vector3d got = Vector3d(out[0], out[1], out[2]) / 255.0;
      const Vector3d gotLab = camctl::srgbToLab(got);
      const double e = camctl::deltaE2000(camctl::srgbToLab(expected), gotLab);
      a.max = std::max(a.max, e);
      a.mean += e;
      a.maxRounded = std::max(a.maxRounded, camctl::deltaE2000(camctl::srgbToLab(rounded), gotLab));
      off += (255.0 * (got - rounded)).cwiseAbs().maxCoeff() > 1.5;
      ++count;
    }
  }
  a.mean /= static_cast<double>(count);
  a.offByMoreThanOne = static_cast<double>(off) / static_cast<double>(count);
  return a;
}

}  // namespace

static int benchMain(int argc, char** argv) {
  if (!std::getenv("OSG_NOTIFY_LEVEL")) osg::setNotifyLevel(osg::WARN);
  int width = 1920, height = 1080, frames = 5;
  bool quick = false;
  std::optional<camctl::view::ImageSize> size;
  std::optional<int> framesGiven;
  camctl::cli::CliApp app(
      "bench_color_pass",
      "ColorBalancePass frame time, headless (thesis ch. 5: field and LUT modes).");
  app.add_flag("--quick", quick, "a smoke run: 64x36, one frame");
  camctl::cli::CliApp::addValue(
      app, "--size",
      [&](const std::string& option, const std::string& text) {
        size = camctl::cli::parseSize(option, text);
      },
      "frame size (default 1920x1080)")
      ->type_name("WxH");
  camctl::cli::CliApp::addValue(
      app, "--frames",
      [&](const std::string& option, const std::string& text) {
        framesGiven = static_cast<int>(camctl::cli::parseInteger(option, text, 1, 100000));
      },
      "timed frames per case (default 5)")
      ->type_name("N");
  if (!app.parseOrPrintHelp(argc, argv)) return 0;
  if (quick) width = 64, height = 36, frames = 1;
  if (size) width = size->width, height = size->height;
  if (framesGiven) frames = *framesGiven;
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
  // References changing every frame (a tracked marker, ar_app): Field mode re-solves and
  // re-uploads the data texture; Lut3d mode also rebakes and re-uploads the LUT.
  const std::vector<camctl::ColorCorrespondence> alternate[2] = {references(50, 150),
                                                                 references(50, 151)};
  const auto changingRow = [&](const std::string& name, std::optional<int> lutSize) {
    osg::ref_ptr<osgCamCtl::ColorBalancePass> pass = new osgCamCtl::ColorBalancePass;
    pass->setCorrespondences(alternate[0]);
    if (lutSize) pass->setMode(osgCamCtl::ColorBalancePass::Lut3d, *lutSize);
    pass->addChild(quad.get());
    context.setSceneData(pass.get());
    const double ms = medianFrameMs(
        context, frames, [&](int i) { pass->setCorrespondences(alternate[(i + 1) % 2]); });
    const double passMs = std::max(ms - baseline, 1e-3);
    std::printf("| %s | %.1f | %.1f | %.1f |\n", name.c_str(), ms, passMs, 1e-3 * pixels / passMs);
  };
  changingRow("Field mode, 50 references changed every frame", std::nullopt);
  for (int size : {33, 65}) {
    changingRow("Lut3d mode, " + std::to_string(size) +
                    "³, 50 references changed every frame (rebake + upload)",
                size);
  }

  // --- accuracy of the rendered output -----------------------------------------------------
  // Every pixel a random 8-bit color, balanced by the pass and read back (8-bit RGBA target,
  // as a window's), against the direct field on the same inputs.
  const int side = quick ? 64 : 512;
  osgCamCtl::HeadlessContext exact(osgCamCtl::HeadlessContext::Options{side, side, 24, false});
  exact.camera()->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  exact.camera()->setProjectionMatrix(osg::Matrixd::ortho2D(0.0, 1.0, 0.0, 1.0));
  exact.camera()->setViewMatrix(osg::Matrixd::identity());
  const osg::ref_ptr<osg::Image> colors = randomColors(side, side, 5);
  const osg::ref_ptr<osg::Geode> colorQuad = imageQuad(colors.get());
  const camctl::ColorField field(references(50, 150));
  const camctl::SrgbTransform direct = camctl::srgbTransform(field);
  std::printf(
      "\n## Rendered pass output vs the direct field (%d×%d random 8-bit colors, 50-reference "
      "Shepard field, read back from the 8-bit target and from a float one)\n\n",
      side, side);
  std::printf(
      "| configuration | float target: max ΔE00 vs direct | mean ΔE00 | 8-bit target: max ΔE00 vs "
      "direct | mean ΔE00 | max ΔE00 vs direct rounded to 8 bits | pixels > 1 level off the "
      "rounded field |\n|---|---:|---:|---:|---:|---:|---:|\n");
  double floorMax = 0.0;
  {
    // The floor: the direct field itself rounded to the 8-bit target.
    osg::ref_ptr<osg::Image> rounded = new osg::Image(*colors, osg::CopyOp::DEEP_COPY_ALL);
    for (int y = 0; y < side; ++y) {
      for (int x = 0; x < side; ++x) {
        const unsigned char* in = colors->data(x, y);
        unsigned char* out = rounded->data(x, y);
        const Vector3d v = direct(Vector3d(in[0], in[1], in[2]) / 255.0);
        for (int c = 0; c < 3; ++c) out[c] = static_cast<unsigned char>(std::lround(255.0 * v[c]));
      }
    }
    const Accuracy a = accuracy(*colors, *rounded, direct);
    floorMax = a.max;
    std::printf(
        "| direct field rounded to 8 bits (the floor of any 8-bit output) | — | — | %.3f | "
        "%.4f | %.3f | %.2f %% |\n",
        a.max, a.mean, a.maxRounded, 100.0 * a.offByMoreThanOne);
  }
  bool checked = false;
  Accuracy defaultLut;
  double defaultFloatMax = 0.0;
  const auto accuracyRow = [&](const std::string& name, std::optional<int> lutSize) {
    osg::ref_ptr<osgCamCtl::ColorBalancePass> pass = new osgCamCtl::ColorBalancePass;
    pass->setField(field);
    if (lutSize) pass->setMode(osgCamCtl::ColorBalancePass::Lut3d, *lutSize);
    pass->addChild(colorQuad.get());
    exact.setSceneData(pass.get());
    exact.frame();
    // The read-back is RGBA; compare its RGB with the RGB input.
    osg::ref_ptr<osg::Image> output = new osg::Image;
    output->allocateImage(side, side, 1, GL_RGB, GL_UNSIGNED_BYTE);
    for (int y = 0; y < side; ++y) {
      for (int x = 0; x < side; ++x) {
        const unsigned char* p = exact.color()->data(x, y);
        std::copy(p, p + 3, output->data(x, y));
      }
    }
    const Accuracy a = accuracy(*colors, *output, direct);
    // The same pass under a camera rendering into a float (RGBA32F) texture: the shader's
    // own output, before any 8-bit target rounds it.
    osg::ref_ptr<osg::Image> target = new osg::Image;
    target->allocateImage(side, side, 1, GL_RGBA, GL_FLOAT);
    target->setInternalTextureFormat(GL_RGBA32F_ARB);
    osg::ref_ptr<osg::Camera> floatCamera = new osg::Camera;
    floatCamera->setRenderOrder(osg::Camera::PRE_RENDER);
    floatCamera->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
    floatCamera->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
    floatCamera->setProjectionMatrix(osg::Matrixd::ortho2D(0.0, 1.0, 0.0, 1.0));
    floatCamera->setViewMatrix(osg::Matrixd::identity());
    floatCamera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
    floatCamera->setViewport(0, 0, side, side);
    floatCamera->attach(osg::Camera::COLOR_BUFFER, target.get());
    floatCamera->addChild(pass.get());
    exact.setSceneData(floatCamera.get());
    exact.frame();
    double floatMax = 0.0, floatMean = 0.0;
    for (int y = 0; y < side; ++y) {
      for (int x = 0; x < side; ++x) {
        const unsigned char* in = colors->data(x, y);
        const auto* p = reinterpret_cast<const float*>(target->data(x, y));
        const double e =
            camctl::deltaE2000(camctl::srgbToLab(direct(Vector3d(in[0], in[1], in[2]) / 255.0)),
                               camctl::srgbToLab(Vector3d(p[0], p[1], p[2])));
        floatMax = std::max(floatMax, e);
        floatMean += e / (static_cast<double>(side) * side);
      }
    }
    std::printf("| %s | %.3f | %.4f | %.3f | %.4f | %.3f | %.2f %% |\n", name.c_str(), floatMax,
                floatMean, a.max, a.mean, a.maxRounded, 100.0 * a.offByMoreThanOne);
    if (lutSize && *lutSize == osgCamCtl::ColorBalancePass::kDefaultLutSize) {
      defaultLut = a;
      defaultFloatMax = floatMax;
      checked = true;
    }
  };
  accuracyRow("Field mode (Algorithm 2 per pixel)", std::nullopt);
  for (int size : {33, 65}) {
    accuracyRow("Lut3d mode, " + std::to_string(size) + "³" +
                    (size == osgCamCtl::ColorBalancePass::kDefaultLutSize ? " (default)" : ""),
                size);
  }
  if (checked) {
    std::printf(
        "\n## Issue 7 must-check (rendered)\n\n| check | measured | result |\n|---|---|---|\n");
    std::printf(
        "| ColorBalancePass Lut3d mode at its default %d³, rendered into a float target and "
        "read back: max ΔE2000 ≤ 0.5 vs the direct field | %.3f (8-bit target: %.3f, where the "
        "field's own 8-bit rounding gives %.3f; vs the rounded field %.3f) | %s |\n",
        osgCamCtl::ColorBalancePass::kDefaultLutSize, defaultFloatMax, defaultLut.max, floorMax,
        defaultLut.maxRounded, defaultFloatMax <= 0.5 ? "pass" : "FAIL");
  }
  return 0;
}

int main(int argc, char** argv) {
  return camctl::cli::runTool("bench_color_pass", [&] { return benchMain(argc, argv); });
}
