#pragma once
// Equidistant color sampling positions on the marker card (thesis ch. 5 §5.4: "we employ
// equidistant sampling of points on the marker surface where the colors near features get
// removed"). Candidates lie on a square grid of `pitch` card pixels. A candidate is kept
// when
//   1. it lies in a color region (a patch or the photo) at least `edgeMargin` pixels from
//      the region's border (so a 7 × 7 video window, §5.2 step 1, misplaced by a small
//      pose error still sees only that region), and
//   2. the region is flat around it: the mean color of the `window` × `window` block moved
//      by every offset of up to ±`shift` pixels (in steps of shift / 2) stays within
//      `maxDeltaE` (CIE ΔE*76) of the block at the position itself. This drops positions on
//      or near image features (edges, texture), which §5.2 would reject as outliers anyway.
// The reference color of a kept position is the mean sRGB (0-255) of the card's
// sample_window × sample_window (7 × 7) block there.
#include <vector>

#include <opencv2/core.hpp>

#include "CardArtwork.h"
#include "common/MarkerCard.h"

namespace camctl::card {

enum class SampleRegion { Patch, Photo };

struct SamplePlacementSettings {
  int pitch = 30;
  int origin = 15;  // pixel index of the first grid column and row
  int edgeMargin = 13;
  int window = 11;
  int shift = 8;
  double maxDeltaE = 6.0;
};

class SamplePlacement {
 public:
  explicit SamplePlacement(SamplePlacementSettings settings = {});

  struct Region {
    PixelRect rect;
    SampleRegion kind;
  };
  // Samples in raster order (row by row, top first), ids 0, 1, …
  std::vector<common::CardSample> place(const cv::Mat& rgb,
                                        const std::vector<Region>& regions) const;

 private:
  SamplePlacementSettings _settings;
};

}  // namespace camctl::card
