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
// (SamplePlacement.h; §5.2 step 1 and §5.4). CardArtwork draws the card image; its
// description, media/marker/card.json, is the common/MarkerCard it carries.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "common/MarkerCard.h"

namespace camctl::card {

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

class CardArtwork {
 public:
  static constexpr int kWidthPx = 1050;
  static constexpr int kHeightPx = 740;
  static constexpr double kPixelsPerMetre = 5000.0;
  static constexpr int kSampleWindow = 7;

  // Renders the card; throws camctl::Error naming an unreadable or unsuitable source.
  // `imageName`: the card image's file name, relative to card.json.
  static CardArtwork build(const CardSources& sources, const std::string& imageName);

  const cv::Mat& image() const { return _rgb; }  // CV_8UC3, R G B, top row first
  // Tags (card-frame corners of the outer black border in libapriltag's order det->p[0..3]:
  // bottom-left, bottom-right, top-right, top-left as seen on the card) and samples.
  const common::MarkerCard& card() const { return _card; }
  const std::vector<PixelRect>& patchRects() const { return _patchRects; }
  const PixelRect& photoRect() const { return _photoRect; }

  static double widthM() { return kWidthPx / kPixelsPerMetre; }
  static double heightM() { return kHeightPx / kPixelsPerMetre; }
  // Contract: the centre of pixel (u, v) in the card frame, and a pixel-boundary point.
  static Eigen::Vector2d pixelCentreToCard(int u, int v);
  static Eigen::Vector2d pixelEdgeToCard(double u, double v);

 private:
  cv::Mat _rgb;
  common::MarkerCard _card;
  std::vector<PixelRect> _patchRects;
  PixelRect _photoRect;
};

}  // namespace camctl::card
