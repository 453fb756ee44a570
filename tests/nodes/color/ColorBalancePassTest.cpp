// ColorBalancePass rendered headless (thesis ch. 5 §3, Algorithm 2): a scene of flat unlit
// colored quads drawn through the pass must come out as camctl::ColorField::applyToSrgb
// computes on the CPU, within 2/255 per channel, in the field mode and the LUT mode, for
// each kernel and 1 … 300 references; blend 0 is the identity; references can change
// between frames; bad input throws camctl::Error.
#include "osgCamCtl/ColorBalancePass.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/TexEnv>
#include <osg/Texture2D>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>

#include "ColorTestSupport.h"
#include "RequiredTestData.h"
#include "camctl/Error.h"
#include "camctl/color/ColorLut3d.h"
#include "camctl/color/DeltaE.h"
#include "common/ImageIO.h"
#include "osgCamCtl/HeadlessContext.h"

using osgCamCtl::ColorBalancePass;
using osgCamCtl::HeadlessContext;
using namespace color_test;

namespace {

constexpr int kColumns = 32;  // quads per row; one quad is kCell x kCell pixels
constexpr int kCell = 2;

// The flat-quad scene of `colors` under a ColorBalancePass, in a headless context.
class PassScene {
 public:
  explicit PassScene(const std::vector<Rgb8>& colors)
      : _colors(colors),
        _rows(static_cast<int>((colors.size() + kColumns - 1) / kColumns)),
        _context(kColumns * kCell, _rows * kCell) {
    osg::Camera* camera = _context.camera();
    camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
    camera->setProjectionMatrix(osg::Matrixd::ortho(0, kColumns, 0, _rows, -1, 1));
    camera->setViewMatrix(osg::Matrixd::identity());
    camera->setClearColor({0.0f, 0.0f, 0.0f, 1.0f});
    _pass = new ColorBalancePass;
    _pass->addChild(colorGrid(colors, kColumns).get());
    _context.setSceneData(_pass.get());
  }

  ColorBalancePass& pass() { return *_pass; }
  HeadlessContext& context() { return _context; }

  // Renders a frame and returns the color of every quad (all its pixels must agree).
  std::vector<Rgb8> render() {
    _context.frame();
    std::vector<Rgb8> out;
    const osg::Image& image = *_context.color();
    for (std::size_t i = 0; i < _colors.size(); ++i) {
      const int x0 = static_cast<int>(i % kColumns) * kCell,
                y0 = static_cast<int>(i / kColumns) * kCell;
      const Rgb8 first = pixel(image, x0, y0);
      for (int y = 0; y < kCell; ++y)
        for (int x = 0; x < kCell; ++x)
          EXPECT_EQ(pixel(image, x0 + x, y0 + y), first) << "quad " << i;
      out.push_back(first);
    }
    return out;
  }

 private:
  std::vector<Rgb8> _colors;
  int _rows;
  HeadlessContext _context;
  osg::ref_ptr<ColorBalancePass> _pass;
};

std::string describe(const Agreement& a) {
  std::ostringstream text;
  text << "max " << a.maxDifference << "/255, mean " << a.meanDifference << "/255, "
       << 100.0 * a.exactFraction << " % of channels exact";
  return text.str();
}

struct Case {
  const char* name;
  camctl::RbfKernel kernel;
  std::size_t references;
};

const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      {"shepard/1", camctl::RbfKernel::shepard(), 1},
      {"shepard/10", camctl::RbfKernel::shepard(), 10},
      {"shepard/256", camctl::RbfKernel::shepard(), 256},
      {"shepard/300", camctl::RbfKernel::shepard(), 300},
      {"gaussian/1", camctl::RbfKernel::gaussian(), 1},
      {"gaussian/10", camctl::RbfKernel::gaussian(), 10},
      {"gaussian/256", camctl::RbfKernel::gaussian(), 256},
      {"narrow-gaussian/10", camctl::RbfKernel::gaussian(0.5), 10},
      {"invquadric/1", camctl::RbfKernel::inverseQuadric(), 1},
      {"invquadric/10", camctl::RbfKernel::inverseQuadric(), 10},
      {"invquadric/256", camctl::RbfKernel::inverseQuadric(), 256},
  };
  return all;
}

}  // namespace

TEST(ColorBalancePass, FieldModeMatchesTheCpuFieldForEveryKernel) {
  const std::vector<Rgb8> colors = testColors(1024);
  PassScene scene(colors);
  for (const Case& c : cases()) {
    scene.pass().setClusterRadius(0.0);  // keep every reference: 256 in the texture
    scene.pass().setKernel(c.kernel);
    scene.pass().setCorrespondences(lookCorrespondences(c.references));
    ASSERT_EQ(scene.pass().getField().referenceCount(), c.references) << c.name;
    const Agreement a = compare(scene.render(), cpuBalance(scene.pass().getField(), colors, 1.0));
    std::cout << "[ field ] " << c.name << ": " << describe(a) << std::endl;
    EXPECT_LE(a.maxDifference, 2) << c.name << ": " << describe(a) << " (worst color " << a.worst
                                  << ")";
  }
}

TEST(ColorBalancePass, FieldModeReproducesTheReferencedColors) {
  // The sources themselves (quantized to 8 bits) land on their targets.
  const std::vector<camctl::ColorCorrespondence> pairs = lookCorrespondences(10);
  std::vector<Rgb8> sources;
  for (const auto& pair : pairs) {
    const Eigen::Vector3d srgb = camctl::labToSrgb(pair.source) * 255.0;
    sources.push_back({static_cast<std::uint8_t>(std::lround(srgb.x())),
                       static_cast<std::uint8_t>(std::lround(srgb.y())),
                       static_cast<std::uint8_t>(std::lround(srgb.z()))});
  }
  PassScene scene(sources);
  scene.pass().setCorrespondences(pairs);
  const std::vector<Rgb8> out = scene.render();
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const Eigen::Vector3d target = camctl::labToSrgb(pairs[i].target) * 255.0;
    // 8-bit quantization of the source moves the result by up to ~1 step more.
    EXPECT_NEAR(out[i].r, target.x(), 3.0) << i;
    EXPECT_NEAR(out[i].g, target.y(), 3.0) << i;
    EXPECT_NEAR(out[i].b, target.z(), 3.0) << i;
  }
}

// The LUT mode is checked twice: against the CPU's ColorLut3d (what the GPU must
// reproduce: same nodes, tetrahedral interpolation) and against the field itself. The
// latter also measures the LUT's own tabulation error, which depends on the field, not on
// the GPU: for these strong random-reference fields a 33³ LUT is off by up to 3/255 (10
// references) … 23/255 (256 Gaussian references), 65³ by up to 3/255, 129³ by up to 1–2/255
// (ColorLut3d's baking, measured on the CPU). So the sizes below are the smallest that
// keep the field within ±2/255 (±3/255 for 256 references at 65³, to keep the bake fast),
// and the narrow Gaussian (features narrower than a cell) is checked against the LUT only.
TEST(ColorBalancePass, LutModeMatchesTheCpuLutAndTheField) {
  const std::vector<Rgb8> colors = testColors(1024);
  PassScene scene(colors);
  for (const Case& c : cases()) {
    if (c.references == 300) continue;  // the LUT does not depend on the texture layout
    const bool narrow = std::string(c.name).starts_with("narrow");
    const int size = c.references <= 1 ? 33 : c.references <= 10 ? 129 : 65;
    const int fieldTolerance = c.references <= 10 ? 2 : 3;
    scene.pass().setKernel(c.kernel);
    scene.pass().setCorrespondences(lookCorrespondences(c.references));
    scene.pass().setMode(ColorBalancePass::Lut3d, size);
    const std::vector<Rgb8> gpu = scene.render();
    const Agreement field = compare(gpu, cpuBalance(scene.pass().getField(), colors, 1.0));

    const camctl::ColorLut3d lut = camctl::ColorLut3d::bake(scene.pass().getField(), size);
    std::vector<float> rgb;
    for (const Rgb8& color : colors) {
      for (double v : toUnit(color)) rgb.push_back(static_cast<float>(v));
    }
    lut.applyToSrgb(rgb, rgb, 3);
    std::vector<Rgb8> cpuLut;
    for (std::size_t i = 0; i < colors.size(); ++i) {
      auto level = [&](int ch) {
        return static_cast<std::uint8_t>(std::lround(rgb[3 * i + ch] * 255.0f));
      };
      cpuLut.push_back({level(0), level(1), level(2)});
    }
    const Agreement table = compare(gpu, cpuLut);
    std::cout << "[ lut" << size << " ] " << c.name << ": vs CPU LUT " << describe(table)
              << "; vs field " << describe(field) << std::endl;
    EXPECT_LE(table.maxDifference, 1) << c.name << ": " << describe(table);
    if (!narrow) {
      EXPECT_LE(field.maxDifference, fieldTolerance) << c.name << ": " << describe(field);
    }
    scene.pass().setMode(ColorBalancePass::Field);
  }
}

// Issue 7's "LUT vs direct max ΔE2000 ≤ 0.5" on what the pass draws, for bench_color's
// 50-reference camera change, in the default Lut3d mode (65³ node-sampled, float texture):
//   - into a float (RGBA32F) target, the shader's own output: within 0.5 of the field in
//     double precision on the same 8-bit inputs;
//   - into the context's 8-bit target: no worse than the field's own rounding to 8 bits.
//     Against the unrounded field no 8-bit output can beat that rounding (up to ~0.67
//     ΔE2000 in dark colors here), so the 8-bit figure is bounded by it, not by 0.5.
// And the uploaded nodes are exactly ColorBalancePass::bakeLut (what bench_color measures).
TEST(ColorBalancePass, DefaultLutModeStaysWithinHalfADeltaE2000OfTheField) {
  std::vector<camctl::ColorCorrespondence> pairs;
  std::mt19937 random(150);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d lab = camctl::srgbToLab({unit(random), unit(random), unit(random)});
    const double l = std::clamp(lab.x(), 0.0, 100.0);
    pairs.push_back({lab,
                     {100.0 * std::pow(l / 100.0, 0.8) + 2.0, 1.1 * lab.y() - 0.15 * lab.z() + 3.0,
                      0.15 * lab.y() + 0.9 * lab.z() - 4.0 + 0.002 * lab.y() * lab.y()}});
  }
  const std::vector<Rgb8> colors = testColors(4096, 33);
  PassScene scene(colors);
  scene.pass().setCorrespondences(pairs);
  scene.pass().setMode(ColorBalancePass::Lut3d);
  EXPECT_EQ(scene.pass().getLutSize(), 65);
  const camctl::ColorField& field = scene.pass().getField();
  const camctl::SrgbTransform direct = camctl::srgbTransform(field);

  // The 8-bit target.
  const std::vector<Rgb8> gpu = scene.render();
  double worst8 = 0.0, floor = 0.0;
  int maxLevels = 0;
  for (std::size_t i = 0; i < colors.size(); ++i) {
    const Eigen::Vector3d expected = direct(toUnit(colors[i]));
    const Eigen::Vector3d levels = (255.0 * expected).array().round();
    const Eigen::Vector3d lab = camctl::srgbToLab(expected);
    worst8 = std::max(worst8, camctl::deltaE2000(lab, camctl::srgbToLab(toUnit(gpu[i]))));
    floor = std::max(floor, camctl::deltaE2000(lab, camctl::srgbToLab(levels / 255.0)));
    const Eigen::Vector3d got(gpu[i].r, gpu[i].g, gpu[i].b);
    maxLevels = std::max(maxLevels, static_cast<int>((got - levels).cwiseAbs().maxCoeff()));
  }
  // The LUT's tabulation error is up to 3 levels in saturated colors, where a level is a
  // small ΔE (the largest ΔE2000 above is the 8-bit rounding's, in a dark color).
  EXPECT_LE(maxLevels, 3);

  // The same pass under a camera that renders into a float texture, read back as floats.
  const int width = kColumns * kCell, rows = static_cast<int>(colors.size() / kColumns);
  osg::ref_ptr<osg::Image> target = new osg::Image;
  target->allocateImage(width, rows * kCell, 1, GL_RGBA, GL_FLOAT);
  target->setInternalTextureFormat(GL_RGBA32F_ARB);
  osg::ref_ptr<osg::Camera> floatCamera = new osg::Camera;
  floatCamera->setRenderOrder(osg::Camera::PRE_RENDER);
  floatCamera->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
  floatCamera->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
  floatCamera->setProjectionMatrix(osg::Matrixd::ortho(0, kColumns, 0, rows, -1, 1));
  floatCamera->setViewMatrix(osg::Matrixd::identity());
  floatCamera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  floatCamera->setViewport(0, 0, width, rows * kCell);
  floatCamera->setClearColor({0.0f, 0.0f, 0.0f, 1.0f});
  floatCamera->attach(osg::Camera::COLOR_BUFFER, target.get());
  floatCamera->addChild(&scene.pass());
  scene.context().setSceneData(floatCamera.get());
  scene.context().frame();
  double worst = 0.0, mean = 0.0;
  for (std::size_t i = 0; i < colors.size(); ++i) {
    const int x = static_cast<int>(i % kColumns) * kCell,
              y = static_cast<int>(i / kColumns) * kCell;
    const auto* p = reinterpret_cast<const float*>(target->data(x, y));
    const double e = camctl::deltaE2000(camctl::srgbToLab(direct(toUnit(colors[i]))),
                                        camctl::srgbToLab(Eigen::Vector3d(p[0], p[1], p[2])));
    worst = std::max(worst, e);
    mean += e / static_cast<double>(colors.size());
  }
  std::cout << "[ default lut ] float target vs direct field: max ΔE2000 " << worst << ", mean "
            << mean << "; 8-bit target: max " << worst8
            << " (the field's own 8-bit rounding: " << floor << "), max " << maxLevels
            << " level(s) off the rounded field" << std::endl;
  EXPECT_LE(worst, 0.5);
  EXPECT_GT(worst, 0.0);           // really the pass's output, not the input or a copy of the field
  EXPECT_LE(worst8, floor + 0.1);  // measured: equal

  const camctl::ColorLut3d lut = ColorBalancePass::bakeLut(field, 65);
  const osg::Image* image = scene.pass().getLutImage();
  ASSERT_NE(image, nullptr);
  ASSERT_EQ(image->s(), 65);
  const auto* texels = reinterpret_cast<const float*>(image->data());
  for (std::size_t n = 0; n < lut.nodeCount(); n += 97) {
    for (int c = 0; c < 3; ++c) ASSERT_EQ(texels[3 * n + c], lut.node(n)[c]) << n;
  }
}

TEST(ColorBalancePass, BlendZeroIsTheIdentityAndBlendIsAUniform) {
  const std::vector<Rgb8> colors = testColors(512);
  PassScene scene(colors);
  scene.pass().setCorrespondences(lookCorrespondences(10));
  for (ColorBalancePass::Mode mode : {ColorBalancePass::Field, ColorBalancePass::Lut3d}) {
    scene.pass().setMode(mode);
    scene.pass().setBlend(0.0f);
    EXPECT_EQ(scene.render(), colors) << "mode " << mode;
    scene.pass().setBlend(0.5f);
    const Agreement half =
        compare(scene.render(), cpuBalance(scene.pass().getField(), colors, 0.5));
    std::cout << "[ blend 0.5 ] mode " << mode << ": " << describe(half) << std::endl;
    EXPECT_LE(half.maxDifference, 2) << "mode " << mode << ": " << describe(half);
    scene.pass().setBlend(1.0f);
  }
}

TEST(ColorBalancePass, ReferencesUpdatedBetweenFramesChangeTheOutput) {
  const std::vector<Rgb8> colors = testColors(256);
  PassScene scene(colors);
  scene.pass().setCorrespondences(lookCorrespondences(20, 1, 1.0));
  const osg::Image* data = scene.pass().getReferenceImage();
  const std::vector<Rgb8> first = scene.render();
  const unsigned int modified = data->getModifiedCount();

  // Another reference set of a count that fits: same image, rewritten and dirtied.
  scene.pass().setCorrespondences(lookCorrespondences(30, 2, -1.0));
  EXPECT_EQ(scene.pass().getReferenceImage(), data);
  EXPECT_GT(data->getModifiedCount(), modified);
  const std::vector<Rgb8> second = scene.render();
  EXPECT_NE(first, second);
  EXPECT_LE(compare(second, cpuBalance(scene.pass().getField(), colors, 1.0)).maxDifference, 2);

  // A set beyond the capacity grows the texture.
  scene.pass().setClusterRadius(0.0);
  scene.pass().setCorrespondences(lookCorrespondences(400, 3, 0.5));
  EXPECT_EQ(scene.pass().getReferenceCapacity(), 512);
  EXPECT_EQ(scene.pass().getReferenceImage()->t(), 4);
  EXPECT_LE(compare(scene.render(), cpuBalance(scene.pass().getField(), colors, 1.0)).maxDifference,
            2);

  // Every frame a new set, as a tracker would deliver them.
  for (int frame = 0; frame < 5; ++frame) {
    scene.pass().setCorrespondences(lookCorrespondences(8, 100 + frame, 0.2 * frame));
    const Agreement a = compare(scene.render(), cpuBalance(scene.pass().getField(), colors, 1.0));
    EXPECT_LE(a.maxDifference, 2) << "frame " << frame << ": " << describe(a);
  }
  EXPECT_EQ(scene.pass().getReferenceCapacity(), 512);  // never shrinks, never reallocates
}

TEST(ColorBalancePass, EmptyCorrespondencesAreTheIdentity) {
  const std::vector<Rgb8> colors = testColors(256);
  PassScene scene(colors);
  scene.pass().setCorrespondences(lookCorrespondences(10));
  EXPECT_NE(scene.render(), colors);
  scene.pass().setCorrespondences(std::vector<camctl::ColorCorrespondence>{});
  EXPECT_TRUE(scene.pass().getField().isIdentity());
  EXPECT_EQ(scene.render(), colors);
  scene.pass().setMode(ColorBalancePass::Lut3d, 17);
  const Agreement lut = compare(scene.render(), colors);
  EXPECT_LE(lut.maxDifference, 1) << describe(lut);  // the identity LUT, interpolated
}

TEST(ColorBalancePass, NonFiniteCorrespondencesThrowAndKeepThePreviousField) {
  osg::ref_ptr<ColorBalancePass> pass = new ColorBalancePass;
  pass->setCorrespondences(lookCorrespondences(5));
  std::vector<camctl::ColorCorrespondence> bad = lookCorrespondences(5);
  bad[3].target.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(pass->setCorrespondences(bad), camctl::Error);
  bad[3].target.y() = 0.0;
  bad[1].source.x() = std::numeric_limits<double>::infinity();
  try {
    pass->setCorrespondences(bad);
    FAIL() << "no camctl::Error";
  } catch (const camctl::Error& error) {
    EXPECT_NE(std::string(error.what()).find("ColorBalancePass"), std::string::npos)
        << error.what();
  }
  EXPECT_EQ(pass->getField().referenceCount(), 5u);
  EXPECT_EQ(pass->getCorrespondences().size(), 5u);
  EXPECT_TRUE(pass->getCorrespondences()[1].source.allFinite());
}

TEST(ColorBalancePass, RejectsBadSettings) {
  osg::ref_ptr<ColorBalancePass> pass = new ColorBalancePass;
  EXPECT_THROW(pass->setBlend(1.5f), camctl::Error);
  EXPECT_THROW(pass->setBlend(-0.1f), camctl::Error);
  EXPECT_THROW(pass->setBlend(std::numeric_limits<float>::quiet_NaN()), camctl::Error);
  EXPECT_THROW(pass->setMode(ColorBalancePass::Lut3d, 1), camctl::Error);
  EXPECT_THROW(pass->setMode(ColorBalancePass::Lut3d, 257), camctl::Error);
  EXPECT_THROW(pass->setClusterRadius(-1.0), camctl::Error);
  EXPECT_EQ(pass->getBlend(), 1.0f);
  EXPECT_EQ(pass->getMode(), ColorBalancePass::Field);
  EXPECT_EQ(pass->getLutSize(), ColorBalancePass::kDefaultLutSize);
}

TEST(ColorBalancePass, SetFieldUsesTheSolvedFieldAsItIs) {
  const camctl::ColorField field(lookCorrespondences(12), {camctl::RbfKernel::inverseQuadric()});
  const std::vector<Rgb8> colors = testColors(256);
  PassScene scene(colors);
  scene.pass().setField(field);
  EXPECT_EQ(scene.pass().getKernel(), field.kernel());
  EXPECT_EQ(scene.pass().getClusterRadius(), 0.0);
  EXPECT_LE(compare(scene.render(), cpuBalance(field, colors, 1.0)).maxDifference, 2);
  // Re-solving from the stored references gives the same field.
  scene.pass().setKernel(field.kernel());
  ASSERT_EQ(scene.pass().getField().referenceCount(), field.referenceCount());
  for (std::size_t i = 0; i < field.referenceCount(); ++i)
    EXPECT_LT((scene.pass().getField().weights()[i] - field.weights()[i]).norm(), 1e-9);
}

TEST(ColorBalancePass, BalancesTheClearColorAndFollowsViewportResizes) {
  const std::vector<Rgb8> colors = testColors(64);  // 32 x 2 quads in a 64 x 4 image
  PassScene scene(colors);
  scene.pass().setCorrespondences(lookCorrespondences(10));
  scene.render();
  EXPECT_EQ(scene.pass().getSceneTexture()->getTextureWidth(), kColumns * kCell);
  // A smaller viewport: the scene texture follows, the quads still map 1:1.
  scene.context().camera()->setViewport(0, 0, kColumns, 2);
  scene.context().frame();
  EXPECT_EQ(scene.pass().getSceneTexture()->getTextureWidth(), kColumns);
  EXPECT_EQ(scene.pass().getSceneTexture()->getTextureHeight(), 2);
  const std::vector<Rgb8> expected = cpuBalance(scene.pass().getField(), colors, 1.0);
  for (int i = 0; i < kColumns; ++i) {
    const Rgb8 got = pixel(*scene.context().color(), i, 0);
    EXPECT_LE(compare({got}, {expected[i]}).maxDifference, 2) << i;
  }
  // The children away from the view: the pass still draws the balanced clear color.
  scene.context().camera()->setViewport(0, 0, kColumns * kCell, 4);
  scene.context().camera()->setClearColor({0.2f, 0.4f, 0.6f, 1.0f});
  scene.context().camera()->setViewMatrix(osg::Matrixd::translate(1000.0, 0.0, 0.0));
  scene.context().frame();
  const Rgb8 clear{51, 102, 153};
  const Rgb8 balanced = cpuBalance(scene.pass().getField(), {clear}, 1.0)[0];
  EXPECT_NE(balanced, clear);
  EXPECT_LE(compare({pixel(*scene.context().color(), 5, 1)}, {balanced}).maxDifference, 2);
}

TEST(ColorBalancePass, CopiesKeepTheirSettings) {
  osg::ref_ptr<ColorBalancePass> pass = new ColorBalancePass;
  pass->setKernel(camctl::RbfKernel::gaussian());
  pass->setCorrespondences(lookCorrespondences(7));
  pass->setBlend(0.25f);
  pass->setMode(ColorBalancePass::Lut3d, 9);
  osg::ref_ptr<ColorBalancePass> copy =
      dynamic_cast<ColorBalancePass*>(pass->clone(osg::CopyOp::SHALLOW_COPY));
  ASSERT_TRUE(copy);
  EXPECT_EQ(copy->getKernel(), pass->getKernel());
  EXPECT_EQ(copy->getCorrespondences().size(), 7u);
  EXPECT_EQ(copy->getField().referenceCount(), pass->getField().referenceCount());
  EXPECT_EQ(copy->getBlend(), 0.25f);
  EXPECT_EQ(copy->getMode(), ColorBalancePass::Lut3d);
  EXPECT_EQ(copy->getLutSize(), 9);
  EXPECT_NE(copy->getReferenceImage(), pass->getReferenceImage());  // own GPU data
}

TEST(ColorBalancePass, RealPhotographMatchesTheCpuField) {
  const std::filesystem::path data = skimageData();
  CAMCTL_REQUIRE_TEST_DATA(!data.empty(), "python3-skimage's CC0 test photographs",
                           color_test::kSkimageProvider);
  const cv::Mat photo = cv::imread((data / "coffee.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(photo.empty());
  HeadlessContext context(photo.cols, photo.rows);
  osg::Camera* camera = context.camera();
  camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  camera->setProjectionMatrix(osg::Matrixd::ortho2D(0.0, 1.0, 0.0, 1.0));
  camera->setViewMatrix(osg::Matrixd::identity());
  osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(osgCamCtl::ImageIO::toImage(photo));
  texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
  texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
  texture->setResizeNonPowerOfTwoHint(false);
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(osg::createTexturedQuadGeometry({0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
  geode->getOrCreateStateSet()->setTextureAttributeAndModes(0, texture.get());
  geode->getOrCreateStateSet()->setTextureAttribute(0, new osg::TexEnv(osg::TexEnv::REPLACE));
  geode->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  osg::ref_ptr<ColorBalancePass> pass = new ColorBalancePass;
  pass->addChild(geode.get());
  context.setSceneData(pass.get());

  // Colors of the photograph itself as sources, balanced toward the camera look.
  std::vector<Rgb8> pixels;
  for (int y = 0; y < photo.rows; ++y)
    for (int x = 0; x < photo.cols; ++x) {
      const cv::Vec3b bgr = photo.at<cv::Vec3b>(photo.rows - 1 - y, x);  // bottom-up
      pixels.push_back({bgr[2], bgr[1], bgr[0]});
    }
  std::vector<camctl::ColorCorrespondence> pairs;
  for (std::size_t i = 0; i < 40; ++i) {
    const Eigen::Vector3d srgb = toUnit(pixels[(i * 7919u * 31u) % pixels.size()]);
    pairs.push_back({camctl::srgbToLab(srgb), camctl::srgbToLab(cameraLook(srgb))});
  }
  for (ColorBalancePass::Mode mode : {ColorBalancePass::Field, ColorBalancePass::Lut3d}) {
    pass->setCorrespondences(pairs);
    pass->setMode(mode, 65);
    context.frame();
    std::vector<Rgb8> gpu;
    for (int y = 0; y < photo.rows; ++y)
      for (int x = 0; x < photo.cols; ++x) gpu.push_back(pixel(*context.color(), x, y));
    const Agreement a = compare(gpu, cpuBalance(pass->getField(), pixels, 1.0));
    std::cout << "[ coffee.png " << photo.cols << "x" << photo.rows << " ] mode " << mode << ": "
              << describe(a) << std::endl;
    EXPECT_LE(a.maxDifference, 2) << "mode " << mode << ": " << describe(a);
  }
}
