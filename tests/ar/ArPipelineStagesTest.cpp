// ArPipeline's two halves, locate() and compose(), as camctl-ar pipelines them on two threads
// (thesis ch. 5 §5; issue 19 part 4): locating frames ahead of composing them gives exactly
// what process() gives frame by frame, on the real frames of the committed sample clip with
// the real tracker, render and composite.
#include <gtest/gtest.h>

#include <deque>

#include <opencv2/core.hpp>

#include "camctl/Error.h"
#include "camctl/ar/ArPipeline.h"
#include "common/CameraIntrinsics.h"
#include "common/MarkerCard.h"
#include "common/ToyModel.h"
#include "common/VideoFileReader.h"

using camctl::ar::ArPipeline;
using camctl::ar::FrameReport;
using camctl::ar::LocatedFrame;

namespace {

std::vector<cv::Mat> sampleFrames(int count) {
  camctl::common::VideoFileReader reader(std::string(CAMCTL_SOURCE_DIR) +
                                         "/media/sample_video/sample.mp4");
  std::vector<cv::Mat> frames;
  camctl::common::VideoFrame frame;
  while (static_cast<int>(frames.size()) < count && reader.read(frame))
    frames.push_back(frame.bgr.clone());
  return frames;
}

}  // namespace

TEST(ArPipelineStages, LocatingAheadOfComposingGivesWhatProcessGives) {
  const std::vector<cv::Mat> frames = sampleFrames(12);
  ASSERT_EQ(frames.size(), 12u);
  const camctl::common::MarkerCard card =
      camctl::common::MarkerCard::load(std::string(CAMCTL_SOURCE_DIR) + "/media/marker/card.json");
  const auto k =
      camctl::common::CameraIntrinsics::fromVerticalFov(36.0, frames[0].cols, frames[0].rows);
  osg::ref_ptr<osg::MatrixTransform> model = new osg::MatrixTransform;
  model->addChild(camctl::common::makeToyModel());
  camctl::ar::ArPipelineSettings settings;
  settings.lutSize = 17;
  ArPipeline serial(card, model.get(), k, settings);
  ArPipeline pipelined(card, model.get(), k, settings);
  // The pipelined one locates two frames ahead, as the locate thread may run ahead.
  std::deque<LocatedFrame> ahead;
  std::size_t next = 0;
  int detected = 0, shown = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    SCOPED_TRACE(i);
    while (next < frames.size() && next <= i + 2) ahead.push_back(pipelined.locate(frames[next++]));
    cv::Mat want, got;
    const FrameReport a = serial.process(frames[i], want);
    const FrameReport b = pipelined.compose(frames[i], ahead.front(), got);
    ahead.pop_front();
    EXPECT_EQ(a.frame, b.frame);
    ASSERT_EQ(a.detected, b.detected);
    EXPECT_EQ(a.poseHeld, b.poseHeld);
    EXPECT_EQ(a.objectVisible, b.objectVisible);
    EXPECT_EQ(a.tags, b.tags);
    EXPECT_EQ(a.tracking.inliers, b.tracking.inliers);
    EXPECT_EQ(a.tracking.references, b.tracking.references);
    for (int c = 0; c < 4 && a.detected; ++c) EXPECT_EQ(a.corners[c], b.corners[c]);
    ASSERT_EQ(want.size(), got.size());
    EXPECT_EQ(cv::norm(want, got, cv::NORM_INF), 0.0);  // the same composited frame
    detected += a.detected;
    shown += a.objectVisible;
  }
  EXPECT_GT(detected, 6);  // the clip shows the card (and the object) in most of these frames
  EXPECT_GT(shown, 6);
}

TEST(ArPipelineStages, BothHalvesRefuseABadFrame) {
  const camctl::common::MarkerCard card =
      camctl::common::MarkerCard::load(std::string(CAMCTL_SOURCE_DIR) + "/media/marker/card.json");
  const auto k = camctl::common::CameraIntrinsics::fromVerticalFov(36.0, 320, 180);
  osg::ref_ptr<osg::MatrixTransform> model = new osg::MatrixTransform;
  model->addChild(camctl::common::makeToyModel());
  ArPipeline pipeline(card, model.get(), k, {});
  cv::Mat out;
  const cv::Mat wrongSize(90, 160, CV_8UC3, cv::Scalar::all(100));
  const cv::Mat gray(180, 320, CV_8UC1, cv::Scalar::all(100));
  const cv::Mat good(180, 320, CV_8UC3, cv::Scalar::all(100));
  for (const cv::Mat& bad : {wrongSize, gray, cv::Mat()}) {
    EXPECT_THROW(pipeline.locate(bad), camctl::Error);
    EXPECT_THROW(pipeline.compose(bad, LocatedFrame{}, out), camctl::Error);
  }
  // A good frame goes through after the refusals; the frame numbers count only good frames.
  const FrameReport report = pipeline.compose(good, pipeline.locate(good), out);
  EXPECT_FALSE(report.detected);
  EXPECT_EQ(report.frame, 0);
  EXPECT_EQ(out.size(), good.size());
}
