#include "camctl/stereo/Display.h"

#include <limits>

#include "StereoChecks.h"

namespace camctl {

using stereo_checks::positiveFinite;
using stereo_checks::requirePositive;

// ch. 4 Table 2 viewing conditions and target ranges (cm).
Display Display::tv() {
  return {.name = "TV",
          .viewerDistance = 300.0,
          .screenWidth = 100.0,
          .pixelWidth = 100.0 / 1920.0,
          .comfortRange = {-51.4, 86.5}};
}

Display Display::pc() {
  return {.name = "PC",
          .viewerDistance = 65.0,
          .screenWidth = 50.0,
          .pixelWidth = 50.0 / 1920.0,
          .comfortRange = {-8.0, 14.0}};
}

Display Display::nintendo3ds() {
  return {.name = "3DS",
          .viewerDistance = 35.0,
          .screenWidth = 7.6,
          .pixelWidth = 7.6 / 400.0,
          .comfortRange = {-1.0, 1.5}};
}

Display Display::custom(double screenWidth, double viewerDistance, double eyeSeparation) {
  Display display{
      .eyeSeparation = eyeSeparation, .viewerDistance = viewerDistance, .screenWidth = screenWidth};
  display.validate();
  return display;
}

bool Display::valid() const {
  return positiveFinite(eyeSeparation) && positiveFinite(viewerDistance) &&
         positiveFinite(screenWidth) && std::isfinite(pixelWidth) && pixelWidth >= 0.0;
}

void Display::validate() const {
  requirePositive("Display", "eye separation d_e", eyeSeparation);
  requirePositive("Display", "viewer distance d_v", viewerDistance);
  requirePositive("Display", "screen width w_s", screenWidth);
  if (!(std::isfinite(pixelWidth) && pixelWidth >= 0.0))
    throw stereo_checks::error("Display: pixel width must be finite and >= 0, 0 for unknown (got ",
                               pixelWidth, ")");
}

double Display::parallaxForDepth(double perceivedDepth) const {
  if (!(perceivedDepth > -viewerDistance)) return std::numeric_limits<double>::quiet_NaN();
  if (perceivedDepth == std::numeric_limits<double>::infinity()) return eyeSeparation;
  return eyeSeparation * perceivedDepth / (viewerDistance + perceivedDepth);
}

double Display::depthForParallax(double parallax) const {
  if (parallax >= eyeSeparation) return std::numeric_limits<double>::infinity();
  return viewerDistance * parallax / (eyeSeparation - parallax);
}

double Display::parallaxInPixels(double parallax) const {
  if (!(pixelWidth > 0.0))
    throw stereo_checks::error("Display '", name,
                               "': pixel width unknown, cannot express parallax in pixels");
  return parallax / pixelWidth;
}

}  // namespace camctl
