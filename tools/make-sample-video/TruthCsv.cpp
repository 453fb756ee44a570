#include "TruthCsv.h"

#include <charconv>
#include <cmath>

#include "camctl/color/ColorSpace.h"
#include "camctl/color/DeltaE.h"

namespace camctl::samplevideo {

namespace {

std::string number(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

std::string idList(const std::vector<int>& ids) {
  std::string text;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (i) text += ';';
    text += std::to_string(ids[i]);
  }
  return text;
}

}  // namespace

std::vector<std::optional<Eigen::Vector2d>> cardCorners(const common::MarkerCard& card,
                                                        const common::CameraIntrinsics& k,
                                                        const CameraPose& pose) {
  const double x = 0.5 * card.size().x(), y = 0.5 * card.size().y();
  std::vector<std::optional<Eigen::Vector2d>> corners;
  for (const Eigen::Vector3d& c : {Eigen::Vector3d(-x, y, 0), Eigen::Vector3d(x, y, 0),
                                   Eigen::Vector3d(x, -y, 0), Eigen::Vector3d(-x, -y, 0)}) {
    const Eigen::Vector3d camera = pose.toCamera(c);
    corners.push_back(camera.z() > 0.0 ? std::optional(k.project(camera)) : std::nullopt);
  }
  return corners;
}

TruthCsv::TruthCsv(const common::MarkerCard& card, const common::CameraIntrinsics& intrinsics,
                   double illumination)
    : _card(card), _intrinsics(intrinsics), _illumination(illumination) {}

bool TruthCsv::targetVisible(const FramePlan& plan, const HandShape& hand) const {
  if (plan.heavyBlur) return false;
  constexpr int kGrid = 16;
  int seen = 0;
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      const Eigen::Vector3d m(((i + 0.5) / kGrid - 0.5) * _card.size().x(),
                              ((j + 0.5) / kGrid - 0.5) * _card.size().y(), 0.0);
      const Eigen::Vector3d camera = plan.pose.toCamera(m);
      if (camera.z() <= 0.0) continue;
      const Eigen::Vector2d p = _intrinsics.project(camera);
      seen += p.x() >= 0 && p.y() >= 0 && p.x() <= _intrinsics.width - 1 &&
              p.y() <= _intrinsics.height - 1 && hand.coverage(p) == 0.0;
    }
  }
  return seen >= kTargetVisibleShare * kGrid * kGrid;
}

FrameTruth TruthCsv::evaluate(const FramePlan& plan, const HandShape& hand,
                              const std::vector<float>& withoutHand,
                              const std::vector<float>& withHand) const {
  FrameTruth truth;
  const int w = _intrinsics.width, h = _intrinsics.height;
  auto inFrame = [&](const Eigen::Vector2d& p, double margin) {
    return p.x() >= margin && p.y() >= margin && p.x() <= w - 1 - margin && p.y() <= h - 1 - margin;
  };
  auto project = [&](const Eigen::Vector2d& cardM, Eigen::Vector2d* pixel) {
    const Eigen::Vector3d camera = plan.pose.toCamera(Eigen::Vector3d(cardM.x(), cardM.y(), 0.0));
    if (camera.z() <= 0.0) return false;
    *pixel = _intrinsics.project(camera);
    return true;
  };

  // A tag is visible when its whole border is in the frame, at least 12 px on a side,
  // untouched by the hand, not washed out by the highlight, in a frame without heavy
  // motion blur.
  for (const common::MarkerTag& tag : _card.tags()) {
    if (plan.heavyBlur) break;
    bool visible = true;
    Eigen::Vector2d corners[4];
    for (int c = 0; c < 4 && visible; ++c) {
      visible = project(tag.corners[c], &corners[c]) && inFrame(corners[c], 2.0);
    }
    for (int c = 0; c < 4 && visible; ++c)
      visible = (corners[(c + 1) % 4] - corners[c]).norm() >= 12.0;
    // Hand: sampled over the tag and its one-module quiet zone.
    const Eigen::Vector2d lo = tag.corners[0], hi = tag.corners[2];
    const double quiet = tag.size / 8.0;
    for (int i = 0; i <= 12 && visible; ++i) {
      for (int j = 0; j <= 12 && visible; ++j) {
        const Eigen::Vector2d m(lo.x() - quiet + (hi.x() - lo.x() + 2 * quiet) * i / 12.0,
                                lo.y() - quiet + (hi.y() - lo.y() + 2 * quiet) * j / 12.0);
        Eigen::Vector2d p;
        if (project(m, &p) && hand.coverage(p) > 0.0) visible = false;
        if (plan.highlight.at(m) > kTagHighlight) visible = false;
      }
    }
    if (visible) truth.visibleTags.push_back(tag.id);
  }
  truth.markerVisible =
      _card.tags().empty() ? targetVisible(plan, hand) : !truth.visibleTags.empty();

  // Mean linear radiance of the sample window at the pixel nearest to p.
  auto windowMean = [&](const std::vector<float>& linear, const Eigen::Vector2d& p) {
    const int cu = static_cast<int>(std::lround(p.x())), cv = static_cast<int>(std::lround(p.y()));
    const int half = _card.sampleWindow() / 2;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int v = cv - half; v <= cv + half; ++v) {
      for (int u = cu - half; u <= cu + half; ++u) {
        const float* px = &linear[(static_cast<std::size_t>(v) * w + u) * 3];
        sum += Eigen::Vector3d(px[0], px[1], px[2]);
      }
    }
    return Eigen::Vector3d(sum / double(_card.sampleWindow() * _card.sampleWindow()));
  };
  auto trueDeltaE = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return deltaE76(srgbToLab(_model.processPixel(a, plan.settings, nullptr)),
                    srgbToLab(_model.processPixel(b, plan.settings, nullptr)));
  };

  // Samples: occluded when the hand moves the window's true color by > kCorruptDeltaE
  // (touched when it reaches the window at all); highlighted when the highlight moves the
  // sample's true camera color by more than kCorruptDeltaE.
  for (const common::CardSample& sample : _card.samples()) {
    Eigen::Vector2d p;
    if (!project(sample.position, &p) || !inFrame(p, _card.sampleWindow() / 2)) continue;
    if (hand.touchesWindow(p, _card.sampleWindow())) {
      truth.handTouchedSamples.push_back(sample.id);
      if (trueDeltaE(windowMean(withoutHand, p), windowMean(withHand, p)) > kCorruptDeltaE) {
        truth.occludedSamples.push_back(sample.id);
      }
    }
    const double added = plan.highlight.at(sample.position);
    if (added > 0.0) {
      const Eigen::Vector3d linear = _illumination * srgbToLinear(sample.srgb / 255.0);
      if (trueDeltaE(linear, linear + Eigen::Vector3d::Constant(_illumination * added)) >
          kCorruptDeltaE) {
        truth.highlightedSamples.push_back(sample.id);
      }
    }
  }
  return truth;
}

void TruthCsv::writeHeader(std::ostream& out, const std::string& description) const {
  out << "# camctl-make-sample-video ground truth (thesis ch. 5 §5): " << description << "\n"
      << "# " << (_card.tags().empty() ? "target: " + _card.imagePath() : "card: " + _card.path())
      << " (" << _card.tags().size() << " tags, " << _card.samples().size()
      << " samples, sample window " << _card.sampleWindow() << " px)\n";
  const char* const lines[] = {
      "geometry: card frame z = 0 (origin card centre, x right, y up, metres); R (R00..R22,",
      "  row-major) and t map card to camera, OpenCV camera x right, y down, z forward;",
      "  pixel (u, v) = (fx X/Z + cx, fy Y/Z + cy), pixel centres at integers (libapriltag",
      "  corners are 0.5 px larger: its pixel i spans [i, i + 1]). Pose at mid-exposure.",
      "color: the scene's linear radiance L = illumination * srgbToLinear(digital sRGB);",
      "  the frame is camctl::CameraColorModel on L (per pixel: 2^exposure * L, shot + read",
      "  noise, gain 10^(gain_db/20), clip, white balance wb_r wb_g wb_b, clip, saturation,",
      "  tone curve (tone_shoulder, tone_gamma 0 = sRGB, tone_contrast, tone_pivot),",
      "  brightness, 8 bit, JPEG quantization at jpeg_quality), then H.264 (x264 crf 8).",
      "  True noiseless transfer of a digital sRGB c in [0, 1]: CameraColorModel().transferSrgb(",
      "  c, CameraSettings::fromCsv(header, row, source), illumination).",
      "white balance: wb = start^(1 - wb_blend) * end^wb_blend (darktable presets).",
      "marker_visible: some tag wholly in the frame, >= 12 px, untouched by the hand, not",
      "  washed out by the highlight, no heavy motion blur; visible_tags lists them. For a",
      "  planar target (no tags): >= 50 % of its surface in the frame and not under the",
      "  hand, no heavy motion blur. c0x..c3y: the card's (target image's) corners top-left,",
      "  top-right, bottom-right, bottom-left in frame pixels (true pose, mid-exposure).",
      "occluded_samples: the hand changes the true (noiseless) color of the mean over the",
      "  sample window by > 5 dE76; hand_touched_samples: the hand reaches the window (grown",
      "  by 1 px) at all. The hand is digital sRGB (224, 172, 140) under the same light,",
      "  shaded by 0.55 ... 1.",
      "highlighted_samples: the specular highlight changes the sample's true color by > 5 dE76.",
  };
  for (const char* line : lines) out << "# " << line << "\n";
  out << "frame,time_s,marker_visible,visible_tags,c0x,c0y,c1x,c1y,c2x,c2y,c3x,c3y,fx,fy,cx,cy,"
         "R00,R01,R02,R10,R11,R12,R20,R21,R22,t0,t1,t2,illumination";
  for (const std::string& column : CameraSettings::csvColumns()) out << ',' << column;
  out << ",wb_blend,heavy_blur,motion_blur_px,hand_visible,highlight_visible,occluded_samples,"
         "highlighted_samples,hand_touched_samples\n";
}

void TruthCsv::writeRow(std::ostream& out, const FramePlan& plan, const FrameTruth& truth,
                        double fps) const {
  out << plan.index << ',' << number(plan.index / fps) << ',' << (truth.markerVisible ? 1 : 0)
      << ',' << idList(truth.visibleTags);
  for (const auto& corner : cardCorners(_card, _intrinsics, plan.pose))
    out << ',' << (corner ? number(corner->x()) : "") << ',' << (corner ? number(corner->y()) : "");
  out << ',' << number(_intrinsics.fx) << ',' << number(_intrinsics.fy) << ','
      << number(_intrinsics.cx) << ',' << number(_intrinsics.cy);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out << ',' << number(plan.pose.rotation(i, j));
  }
  for (int i = 0; i < 3; ++i) out << ',' << number(plan.pose.translation[i]);
  out << ',' << number(_illumination);
  for (const std::string& field : plan.settings.csvFields()) out << ',' << field;
  out << ',' << number(plan.whiteBalanceBlend) << ',' << (plan.heavyBlur ? 1 : 0) << ','
      << number(plan.blurPx) << ',' << (plan.hand.active ? 1 : 0) << ','
      << (plan.highlight.active ? 1 : 0) << ',' << idList(truth.occludedSamples) << ','
      << idList(truth.highlightedSamples) << ',' << idList(truth.handTouchedSamples) << '\n';
}

}  // namespace camctl::samplevideo
