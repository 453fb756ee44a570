#pragma once
// The AR marker card of thesis ch. 5 §5 ("a known marker in the scene, like the cover of a
// book", §5.3): an A5-landscape card (210 × 148 mm at 5000 px/m, 1050 × 740 px) holding
//
//   - two tag36h11 AprilTags (ids 0 and 1, 40 mm black border) drawn module by module from
//     libapriltag's own apriltag_to_image(), top left and bottom right;
//   - a patch grid of known colors: the 8 saturated and 24 classic patches of the X-Rite
//     ColorChecker Passport (argyll-ref's ColorCheckerPassport.cie, D65 via Bradford),
//     8 × 4 on a dark surround, and its 8-step neutral ramp, 2 × 4;
//   - a photographic region: a 600 × 315 px crop of scikit-image's CC0 coffee.png, at one
//     image pixel per card pixel (no resampling);
//
// and the equidistant color sampling positions with their digital reference colors
// (SamplePlacement.h; §5.2 step 1 and §5.4). Its description is media/marker/card.json in
// the format of the shared contract (README.md of media/marker).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace camctl::card {

struct CardTag {
  int id = 0;
  double sizeM = 0.0;  // outer edge of the black border
  // Card-frame (x, y) of the outer black-border corners in libapriltag's detection order
  // det->p[0..3]: bottom-left, bottom-right, top-right, top-left as seen on the card.
  std::array<Eigen::Vector2d, 4> cornersM;
};

enum class SampleRegion { Patch, Photo };

struct CardSample {
  int id = 0;
  Eigen::Vector2d positionM;  // card frame, metres
  Eigen::Vector2i pixel;      // card image column, row
  Eigen::Vector3d srgb;       // digital reference, 0-255
  SampleRegion region = SampleRegion::Patch;
};

// An axis-aligned rectangle of card pixels [x, x + width) × [y, y + height).
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
  bool contains(int u, int v, int margin = 0) const {
    return u >= x + margin && u < x + width - margin && v >= y + margin && v < y + height - margin;
  }
};

struct CardSources {
  std::string chart = "/usr/share/color/argyll/ref/ColorCheckerPassport.cie";
  std::string photo = "/usr/lib/python3/dist-packages/skimage/data/coffee.png";
};

class MarkerCard {
 public:
  static constexpr int kWidthPx = 1050;
  static constexpr int kHeightPx = 740;
  static constexpr double kPixelsPerMetre = 5000.0;
  static constexpr int kSampleWindow = 7;

  // Renders the card; throws camctl::Error naming an unreadable or unsuitable source.
  static MarkerCard build(const CardSources& sources);

  const cv::Mat& image() const { return _rgb; }  // CV_8UC3, R G B, top row first
  const std::vector<CardTag>& tags() const { return _tags; }
  const std::vector<CardSample>& samples() const { return _samples; }
  const std::vector<PixelRect>& patchRects() const { return _patchRects; }
  const PixelRect& photoRect() const { return _photoRect; }

  static double widthM() { return kWidthPx / kPixelsPerMetre; }
  static double heightM() { return kHeightPx / kPixelsPerMetre; }
  // Contract: the centre of pixel (u, v) in the card frame, and a pixel-boundary point.
  static Eigen::Vector2d pixelCentreToCard(int u, int v);
  static Eigen::Vector2d pixelEdgeToCard(double u, double v);

  // card.json text (format "camctl-marker-card", version 1); `imageName` relative to it.
  std::string toJson(const std::string& imageName) const;

 private:
  cv::Mat _rgb;
  std::vector<CardTag> _tags;
  std::vector<CardSample> _samples;
  std::vector<PixelRect> _patchRects;
  PixelRect _photoRect;
};

}  // namespace camctl::card
