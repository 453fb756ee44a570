// The GPU-resident controller (thesis ch. 4 §5: Algorithm 1 in a shader, parameters in a
// small float texture read by the eyes' vertex shader) against the CPU read-back mode
// running camctl::StereoController.
#include <gtest/gtest.h>

#include <vector>

#include "StereoScene.h"
#include "osgCamCtl/StereoRig.h"

using osgCamCtl::HeadlessContext;
using osgCamCtl::StereoRig;
using stereo_test::rectangle;

namespace {

constexpr int kWidth = 64, kHeight = 48, kFrames = 40;
constexpr double kStep = 1.0 / 30.0;

struct ControllerRun {
  std::vector<camctl::StereoParameters> parameters;
  double leftCentroid = 0.0, rightCentroid = 0.0;
};

// A static scene seen from a rig that starts from badly tuned parameters and steers
// toward the target at v = 20 cm/s; per frame the parameters the eyes used.
ControllerRun runRig(StereoRig::Computation computation, StereoRig::Adaptation adaptation) {
  HeadlessContext context(kWidth, kHeight);
  stereo_test::setUpCamera(context);
  osg::ref_ptr<StereoRig> rig = new StereoRig(camctl::Display::pc(), {-8.0, 14.0});
  rig->setComputation(computation);
  rig->setAdaptation(adaptation);
  rig->setInitialParameters(0.6, 12.0);
  rig->setVelocity(20.0);
  rig->setReadBackParameters(true);
  rig->setReadBackEyes(true);
  rig->setOutput(StereoRig::Separate);
  rig->addChild(rectangle(-1.2f, -0.5f, -0.2f, 0.5f, 3.0f, {1, 1, 1, 1}));
  rig->addChild(rectangle(-100, -100, 100, 100, 45.0f, {0, 0, 1, 1}));
  context.setSceneData(rig.get());
  ControllerRun result;
  for (int frame = 1; frame <= kFrames; ++frame) {
    context.makeCurrent();
    context.viewer().frame(frame * kStep);
    result.parameters.push_back(rig->getParameters());
  }
  result.leftCentroid = stereo_test::centroidX(*rig->getEyeImage(StereoRig::Left), 0, 0, kWidth);
  result.rightCentroid = stereo_test::centroidX(*rig->getEyeImage(StereoRig::Right), 0, 0, kWidth);
  return result;
}

void expectSameRuns(const ControllerRun& gpu, const ControllerRun& cpu) {
  ASSERT_EQ(gpu.parameters.size(), cpu.parameters.size());
  for (std::size_t i = 0; i < gpu.parameters.size(); ++i) {
    const camctl::StereoParameters& g = gpu.parameters[i];
    const camctl::StereoParameters& c = cpu.parameters[i];
    ASSERT_TRUE(c.valid()) << "frame " << i + 1;
    EXPECT_NEAR(g.interaxial, c.interaxial, 2e-4 * c.interaxial) << "frame " << i + 1;
    EXPECT_NEAR(g.convergence, c.convergence, 2e-4 * c.convergence) << "frame " << i + 1;
    EXPECT_NEAR(g.sensorShift, c.sensorShift, 2e-4 * c.sensorShift) << "frame " << i + 1;
  }
  // The eyes drawn from the parameter texture match those drawn from CPU matrices.
  EXPECT_NEAR(gpu.leftCentroid, cpu.leftCentroid, 0.05);
  EXPECT_NEAR(gpu.rightCentroid, cpu.rightCentroid, 0.05);
}

}  // namespace

TEST(GpuController, GpuResidentAndCpuReadbackGiveTheSameParameters) {
  const ControllerRun gpu = runRig(StereoRig::GpuResident, StereoRig::Adaptive);
  const ControllerRun cpu = runRig(StereoRig::CpuReadback, StereoRig::Adaptive);
  expectSameRuns(gpu, cpu);
  // The controller did move: the run is an interpolation, not a constant.
  EXPECT_GT(std::abs(cpu.parameters.back().interaxial - 0.6), 0.05);
  EXPECT_NE(cpu.parameters[5].interaxial, cpu.parameters[6].interaxial);
}

TEST(GpuController, FailSafeModesAgree) {
  const ControllerRun gpu = runRig(StereoRig::GpuResident, StereoRig::FailSafe);
  const ControllerRun cpu = runRig(StereoRig::CpuReadback, StereoRig::FailSafe);
  expectSameRuns(gpu, cpu);
}
