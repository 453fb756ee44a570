#pragma once
// Viewing conditions of a stereoscopic display (thesis ch. 4 §2.1, Fig. 2a): a viewer
// with eye separation d_e sits centred at distance d_v in front of a screen of width
// w_s. Lengths are in one display unit (centimetres in the presets, as in the thesis).
// The presets carry the thesis's comfortable target range for each device (Table 2).
#include <string_view>

#include "camctl/stereo/DepthRange.h"

namespace camctl {

struct Display {
  // Average adult eye separation (ch. 4 §2.1: "about 65 mm").
  static constexpr double kAverageEyeSeparation = 6.5;

  std::string_view name = "custom";  // for messages; must outlive the Display (a literal)
  double eyeSeparation = kAverageEyeSeparation;  // d_e
  double viewerDistance = 0.0;                   // d_v
  double screenWidth = 0.0;                      // w_s
  double pixelWidth = 0.0;                       // width of one pixel; 0 when unknown
  DepthRange comfortRange{};  // recommended perceived target range; {0, 0} when unknown

  // Table 2 viewing conditions and target ranges. The pixel widths are not in the
  // thesis: they assume 1920 pixels across (TV, PC) and 400 per eye (3DS top screen).
  static Display tv();
  static Display pc();
  static Display nintendo3ds();
  // Throws camctl::Error unless all lengths are positive and finite.
  static Display custom(double screenWidth, double viewerDistance,
                        double eyeSeparation = kAverageEyeSeparation);

  bool valid() const;
  // Throws camctl::Error naming the first bad field.
  void validate() const;

  // ch. 4 eq. 14 (eq. 1 solved for p): the screen parallax that makes a point appear
  // at perceived depth z; tends to d_e as z goes to infinity. NaN for z ≤ -d_v (at or
  // behind the viewer's eyes: no parallax shows a point there).
  double parallaxForDepth(double perceivedDepth) const;
  // ch. 4 eq. 2: the perceived depth of a screen parallax p. Parallax at or beyond the
  // eye separation makes the eyes diverge: no depth is perceived, returns +infinity.
  double depthForParallax(double parallax) const;
  // Screen parallax in pixels; throws camctl::Error when the pixel width is unknown.
  double parallaxInPixels(double parallax) const;
};

}  // namespace camctl
