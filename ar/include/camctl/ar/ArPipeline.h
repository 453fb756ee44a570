#pragma once
// The per-frame work of camctl-ar (thesis ch. 5 §5, Fig. 25): marker → pose → card colors
// (§5.2 step 1) → color tracking (steps 2–5) → balancing field → render at the marker pose
// → alpha composite. Decoding and encoding stay with the caller (ArRunner), so that a
// benchmark can drive exactly this path.
#include <array>
#include <memory>
#include <optional>

#include <opencv2/core/mat.hpp>
#include <osg/Node>
#include <osg/ref_ptr>

#include "camctl/ar/ArOptions.h"
#include "camctl/ar/CardSampler.h"
#include "camctl/ar/MarkerDetector.h"
#include "camctl/ar/ObjectRenderer.h"
#include "camctl/ar/PoseSource.h"
#include "camctl/color/AffineColorMap.h"
#include "camctl/color/ColorField.h"
#include "camctl/color/ColorTracker.h"
#include "common/CameraIntrinsics.h"
#include "common/MarkerCard.h"

namespace camctl::ar {

// Milliseconds per stage.
struct StageTimes {
  double decode = 0, detect = 0, sample = 0, track = 0, field = 0, render = 0, composite = 0,
         encode = 0;
  double total() const {
    return decode + detect + sample + track + field + render + composite + encode;
  }
  StageTimes& operator+=(const StageTimes& o) {
    decode += o.decode, detect += o.detect, sample += o.sample, track += o.track;
    field += o.field, render += o.render, composite += o.composite, encode += o.encode;
    return *this;
  }
  StageTimes operator/(double n) const {
    return {decode / n, detect / n, sample / n,    track / n,
            field / n,  render / n, composite / n, encode / n};
  }
};

struct FrameReport {
  int frame = 0;
  bool detected = false;       // the card (a tag) or the target was found, plausible pose
  bool poseHeld = false;       // not detected, last pose held (tracking loss)
  bool objectVisible = false;  // the object was composited
  int tags = 0;
  double reprojectionError = 0.0;
  PoseStats pose;  // features, inliers, confidence of the PoseSource
  // The card's (target image's) corners in frame pixels, top-left, top-right, bottom-right,
  // bottom-left; NaN when not detected.
  std::array<Eigen::Vector2d, 4> corners;
  camctl::ColorTrackerFrame tracking;
  StageTimes times;
};

// What ArPipeline::locate() found in one frame: the pose (nullopt when the marker is not
// there), the PoseSource's statistics and the time it took.
struct LocatedFrame {
  std::optional<MarkerPose> pose;
  PoseStats stats;
  double detectMs = 0.0;
};

struct ArPipelineSettings {
  BalanceMode balance = BalanceMode::Rbf;
  bool sideBySide = false;  // a 2x2 grid: input | none / affine | rbf, half size each
  int renderSize = 256;
  int lutSize = 0;  // > 0: the field baked into a lutSize³ LUT per frame (ObjectRenderer)
  int holdFrames = 5;
  MarkerDetectorSettings detector;
  camctl::ColorTrackerSettings tracker;
  camctl::ColorFieldSettings field;
};

class ArPipeline {
 public:
  // The pose from `source` (a MarkerDetector of the card, or a TargetTracker of a planar
  // target; `card` is then the target as common/PlanarTarget.h makes it).
  ArPipeline(const common::MarkerCard& card, std::unique_ptr<PoseSource> source,
             osg::Node* placedModel, const common::CameraIntrinsics& intrinsics,
             const ArPipelineSettings& settings);
  // The card's AprilTags (MarkerDetector with settings.detector).
  ArPipeline(const common::MarkerCard& card, osg::Node* placedModel,
             const common::CameraIntrinsics& intrinsics, const ArPipelineSettings& settings);
  ~ArPipeline();

  // Processes one 8-bit BGR frame into `output` (the composited frame, or the side-by-side
  // panels). Throws camctl::Error for a frame of the wrong size or type.
  // Same as compose(frame, locate(frame), output).
  FrameReport process(const cv::Mat& frame, cv::Mat& output);

  // The two halves of process(), so that a caller can pipeline them (ArRunner detects frame
  // i + 1 on one thread while another renders frame i): locate() touches only the
  // PoseSource, compose() everything else, so each may run on its own thread as long as
  // each half sees the frames in order. Both throw camctl::Error for a bad frame.
  LocatedFrame locate(const cv::Mat& frame);
  FrameReport compose(const cv::Mat& frame, const LocatedFrame& located, cv::Mat& output);

  // The size of what process() writes.
  cv::Size outputSize() const;

  const camctl::ColorTracker& tracker() const { return _tracker; }
  // The current balancing: the RBF field and the affine baseline from the tracker's
  // references (kept from earlier frames while a frame has none).
  const camctl::ColorField& field() const { return _field; }
  const std::optional<camctl::AffineColorMap>& affine() const { return _affine; }
  // The pose the object was last drawn at (nullopt while hidden).
  const std::optional<MarkerPose>& displayedPose() const { return _displayedPose; }
  // The balanced object layer composited by the last process() (the rbf one with
  // side-by-side panels); empty while hidden.
  const ObjectLayer& lastLayer() const { return _layer; }
  ObjectRenderer& renderer() { return *_renderer; }
  const CardSampler& sampler() const { return _sampler; }
  const common::CameraIntrinsics& intrinsics() const { return _intrinsics; }

 private:
  ObjectLayer balancedLayer(const MarkerPose& pose, BalanceMode mode);
  void checkFrame(const cv::Mat& frame, int index) const;

  const common::MarkerCard& _card;
  common::CameraIntrinsics _intrinsics;
  ArPipelineSettings _settings;
  std::unique_ptr<PoseSource> _source;
  CardSampler _sampler;
  camctl::ColorTracker _tracker;
  camctl::ColorField _field;
  std::optional<camctl::AffineColorMap> _affine;
  std::unique_ptr<ObjectRenderer> _renderer;
  std::optional<MarkerPose> _lastPose, _displayedPose;
  ObjectLayer _layer;
  int _framesSinceDetection = 0;
  int _frame = 0;         // frames composed
  int _locatedFrame = 0;  // frames located (ahead of _frame while pipelined)
};

// The affine baseline applied to the rendered object's pixels (alpha > 0), in Lab.
void applyAffine(ObjectLayer& layer, const camctl::AffineColorMap& map);

}  // namespace camctl::ar
