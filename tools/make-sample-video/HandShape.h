#pragma once
// The occluding hand of the sample video (thesis ch. 5 §5.1 "Occlusions", Fig. 21): the
// union of capsule fingers and a palm disc in frame pixels, with a soft (out-of-focus)
// edge, painted over the scene's linear radiance in a skin color under the scene light,
// with cylinder-like shading. It also answers the ground-truth question "does the hand
// touch this sample window?".
#include <vector>

#include <Eigen/Core>

#include "ClipScript.h"

namespace camctl::samplevideo {

class HandShape {
 public:
  explicit HandShape(const Hand& hand) : _hand(hand) {}

  bool active() const { return _hand.active; }
  // Fraction of the pixel centred at `pixel` that the hand covers, in [0, 1].
  double coverage(const Eigen::Vector2d& pixel) const;
  // True when any pixel of the window × window block of frame pixels centred on the pixel
  // nearest to `centre`, grown by one pixel all round, is touched by the hand.
  bool touchesWindow(const Eigen::Vector2d& centre, int window) const;
  // Composites the hand over `linear` (width × height × 3, top row first).
  void paint(std::vector<float>& linear, int width, int height, double illumination) const;

 private:
  // Signed distance to the hand's outline (negative inside), and the shading there.
  double signedDistance(const Eigen::Vector2d& p, double* shade) const;

  Hand _hand;
};

}  // namespace camctl::samplevideo
