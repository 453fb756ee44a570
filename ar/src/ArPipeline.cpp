#include "camctl/ar/ArPipeline.h"

#include <chrono>
#include <limits>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "camctl/Error.h"

namespace camctl::ar {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void label(cv::Mat& panel, const char* text) {
  const double scale = std::max(0.4, panel.rows / 400.0);
  const cv::Point origin(8, static_cast<int>(8 + 22 * scale));
  cv::putText(panel, text, origin, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0),
              static_cast<int>(3 * scale + 1), cv::LINE_AA);
  cv::putText(panel, text, origin, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255, 255, 255),
              static_cast<int>(scale + 1), cv::LINE_AA);
}

}  // namespace

void applyAffine(ObjectLayer& layer, const camctl::AffineColorMap& map) {
  if (layer.empty()) return;
  std::vector<float> pixels;
  std::vector<cv::Vec4b*> where;
  for (int y = 0; y < layer.bgra.rows; ++y) {
    cv::Vec4b* row = layer.bgra.ptr<cv::Vec4b>(y);
    for (int x = 0; x < layer.bgra.cols; ++x) {
      if (row[x][3] == 0) continue;
      where.push_back(&row[x]);
      for (int c = 2; c >= 0; --c) pixels.push_back(row[x][c] / 255.0f);
    }
  }
  if (pixels.empty()) return;
  map.applyToSrgb(pixels, pixels, 3, 1);
  for (std::size_t i = 0; i < where.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      (*where[i])[2 - c] = static_cast<uchar>(std::lround(pixels[3 * i + c] * 255.0f));
    }
  }
}

ArPipeline::ArPipeline(const common::MarkerCard& card, osg::Node* placedModel,
                       const common::CameraIntrinsics& intrinsics,
                       const ArPipelineSettings& settings)
    : ArPipeline(card, std::make_unique<MarkerDetector>(card, settings.detector), placedModel,
                 intrinsics, settings) {}

ArPipeline::ArPipeline(const common::MarkerCard& card, std::unique_ptr<PoseSource> source,
                       osg::Node* placedModel, const common::CameraIntrinsics& intrinsics,
                       const ArPipelineSettings& settings)
    : _card(card),
      _intrinsics(intrinsics),
      _settings(settings),
      _source(std::move(source)),
      _sampler(card),
      _tracker(card.digitalLab(), settings.tracker) {
  std::vector<Eigen::Vector2d> positions;
  for (const common::CardSample& sample : card.samples()) positions.push_back(sample.position);
  _tracker.setSamplePositions(positions);
  _renderer = std::make_unique<ObjectRenderer>(placedModel, intrinsics, settings.renderSize,
                                               settings.lutSize);
}

ArPipeline::~ArPipeline() = default;

cv::Size ArPipeline::outputSize() const {
  if (!_settings.sideBySide) return {_intrinsics.width, _intrinsics.height};
  // A 2x2 grid of half-size panels: the input's size and aspect (each panel even-sized).
  const int w = (_intrinsics.width / 2) & ~1, h = (_intrinsics.height / 2) & ~1;
  return {2 * w, 2 * h};
}

ObjectLayer ArPipeline::balancedLayer(const MarkerPose& pose, BalanceMode mode) {
  switch (mode) {
    case BalanceMode::Rbf:
      return _renderer->render(pose, &_field);
    case BalanceMode::Affine: {
      ObjectLayer layer = _renderer->render(pose, nullptr);
      if (_affine) applyAffine(layer, *_affine);
      return layer;
    }
    case BalanceMode::None:
      break;
  }
  return _renderer->render(pose, nullptr);
}

void ArPipeline::checkFrame(const cv::Mat& frame, int index) const {
  if (frame.type() != CV_8UC3 || frame.cols != _intrinsics.width ||
      frame.rows != _intrinsics.height) {
    throw Error("frame " + std::to_string(index) + " is not an 8-bit BGR image of " +
                std::to_string(_intrinsics.width) + "x" + std::to_string(_intrinsics.height));
  }
}

FrameReport ArPipeline::process(const cv::Mat& frame, cv::Mat& output) {
  return compose(frame, locate(frame), output);
}

LocatedFrame ArPipeline::locate(const cv::Mat& frame) {
  checkFrame(frame, _locatedFrame);
  ++_locatedFrame;
  // Marker and pose (the black-box tracking of ch. 5 §5.1).
  const auto start = Clock::now();
  cv::Mat gray;
  cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
  LocatedFrame located;
  located.pose = _source->locate(gray, _intrinsics);
  located.stats = _source->lastStats();
  located.detectMs = millisecondsSince(start);
  return located;
}

FrameReport ArPipeline::compose(const cv::Mat& frame, const LocatedFrame& located,
                                cv::Mat& output) {
  checkFrame(frame, _frame);
  FrameReport report;
  report.frame = _frame++;
  const std::optional<MarkerPose>& pose = located.pose;
  report.times.detect = located.detectMs;
  report.pose = located.stats;
  report.corners.fill(Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()));
  Clock::time_point start;

  // Step 1: card colors; steps 2–5: tracking.
  if (pose) {
    report.detected = true;
    report.tags = pose->tags;
    report.reprojectionError = pose->reprojectionError;
    report.corners = cardCorners(_card, *pose, _intrinsics);
    start = Clock::now();
    const std::vector<Eigen::Vector3d> colors = _sampler.sample(frame, *pose, _intrinsics);
    report.times.sample = millisecondsSince(start);
    start = Clock::now();
    report.tracking = _tracker.update(colors);
    report.times.track = millisecondsSince(start);
    _lastPose = pose;
    _framesSinceDetection = 0;
  } else {
    start = Clock::now();
    report.tracking = _tracker.skipFrame();
    report.times.track = millisecondsSince(start);
    ++_framesSinceDetection;
  }

  // The balancing from the references (kept while a frame has none: tracking loss keeps
  // the last field).
  start = Clock::now();
  const std::vector<camctl::ColorCorrespondence>& pairs = _tracker.correspondences();
  if (report.detected && !pairs.empty()) {
    // Both are cheap next to the render (O(n³) and O(n) for n ≤ a few hundred
    // references), so both stay current whatever is displayed.
    _field = camctl::ColorField(pairs, _settings.field);
    {
      std::vector<Eigen::Vector3d> sources, targets;
      for (const auto& p : pairs) {
        sources.push_back(p.source);
        targets.push_back(p.target);
      }
      if (auto fitted = camctl::AffineColorMap::tryFit(sources, targets)) _affine = fitted;
    }
  }
  report.times.field = millisecondsSince(start);

  // Tracking loss: hold the last pose briefly, then hide the object.
  _displayedPose.reset();
  if (pose) {
    _displayedPose = pose;
  } else if (_lastPose && _framesSinceDetection <= _settings.holdFrames) {
    _displayedPose = _lastPose;
    report.poseHeld = true;
  }

  if (!_settings.sideBySide) {
    start = Clock::now();
    _layer = ObjectLayer{};
    if (_displayedPose) _layer = balancedLayer(*_displayedPose, _settings.balance);
    report.times.render = millisecondsSince(start);
    start = Clock::now();
    frame.copyTo(output);
    compositeLayer(output, _layer);
    report.objectVisible = !_layer.empty();
    report.times.composite = millisecondsSince(start);
    return report;
  }

  // input | none / affine | rbf, each at half size.
  start = Clock::now();
  ObjectLayer none, affine, rbf;
  if (_displayedPose) {
    none = _renderer->render(*_displayedPose, nullptr);
    affine = ObjectLayer{none.bgra.clone(), none.rect};
    if (_affine) applyAffine(affine, *_affine);
    rbf = _renderer->render(*_displayedPose, &_field);
  }
  report.times.render = millisecondsSince(start);
  start = Clock::now();
  const cv::Size size = outputSize();
  const cv::Size panelSize(size.width / 2, size.height / 2);
  output.create(size, CV_8UC3);
  const ObjectLayer* layers[4] = {nullptr, &none, &affine, &rbf};
  const char* names[4] = {"input", "none", "affine", "rbf"};
  for (int i = 0; i < 4; ++i) {
    cv::Mat composited = frame;
    if (layers[i]) {
      composited = frame.clone();
      compositeLayer(composited, *layers[i]);
    }
    cv::Mat panel = output(cv::Rect((i % 2) * panelSize.width, (i / 2) * panelSize.height,
                                    panelSize.width, panelSize.height));
    cv::resize(composited, panel, panelSize, 0, 0, cv::INTER_AREA);
    label(panel, names[i]);
  }
  report.objectVisible = !rbf.empty();
  _layer = rbf;
  report.times.composite = millisecondsSince(start);
  return report;
}

}  // namespace camctl::ar
