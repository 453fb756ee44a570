#pragma once
// A planar natural-feature target (thesis ch. 5 §5, Fig. 19: "a known surface like the cover
// of a book", whose digital copy gives the reference colors): any image of known physical
// width becomes a MarkerCard without tags, so that CardSampler, the ColorTracker, the sample
// video's CardScene and its TruthCsv work on it unchanged. camctl-ar's TargetTracker finds
// it by its image features instead of AprilTags.
//
// Frame: as the card's (common/MarkerCard.h): z = 0, origin at the image centre, +x right,
// +y up (the image's top row at y = height / 2), metres.
//
// Sampling positions (§5.4, "equidistant sampling of points on the marker surface where the
// colors near features get removed"): the candidates lie on a square grid over the image; a
// candidate is kept when its window × window block is flat — the CIE Lab standard deviation
// inside the block is at most maxStdDev and the block's mean moves by at most maxShiftDeltaE
// (ΔE76) when the block is shifted by ±shift pixels (a small pose error in the video must
// not move the window onto an edge). The kept positions are thinned evenly to maxSamples.
// The reference color of a position is the block's mean sRGB (0–255).
#include <string>

#include "common/MarkerCard.h"

namespace camctl::common {

struct PlanarTargetSettings {
  int maxSamples = 200;
  int window = 7;  // pixels of the target image, as the 7 × 7 video window of §5.2 step 1
  int shift = 3;
  double maxStdDev = 5.0;       // ΔE76 units, over the block
  double maxShiftDeltaE = 6.0;  // ΔE76
  int minSide = 32;             // pixels; a smaller image cannot be tracked
};

class PlanarTarget {
 public:
  // The target as a tag-less MarkerCard: size from `widthMetres` and the image's aspect,
  // pixels_per_metre = image width / widthMetres, samples as above. Throws camctl::Error
  // naming the image for an unreadable or too small image, a width that is not positive,
  // or fewer than 4 flat sampling positions.
  static MarkerCard load(const std::string& imagePath, double widthMetres,
                         const PlanarTargetSettings& settings = {});

  // Card-frame position (metres) of the centre of target-image pixel (u, v).
  static Eigen::Vector2d pixelToTarget(const MarkerCard& target, double u, double v);
};

}  // namespace camctl::common
