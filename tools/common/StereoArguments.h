#pragma once
// Command-line values of the stereo tools (camctl-stereo, camctl-view --stereo): a display
// (a Table 2 preset or custom viewing conditions) and depth ranges, parsed strictly with
// the shared camctl::cli conventions; every problem is one camctl::Error naming the option.
#include <string_view>

#include "camctl/stereo/DepthRange.h"
#include "camctl/stereo/Display.h"

namespace camctl::cli {

// "tv", "pc", "3ds" (thesis ch. 4 Table 2 viewing conditions, with their target ranges) or
// "w_s,d_v,d_e" in cm (screen width, viewer distance, eye separation; "w_s,d_v" takes the
// average d_e = 6.5 cm). Each length must be positive and finite.
camctl::Display parseDisplay(std::string_view option, std::string_view text);

// "near,far": two finite numbers with near < far. For a perceived range (`perceived`),
// infinity is named as the divergence limit (ch. 4 eq. 2: z = infinity needs a parallax
// equal to the eye separation).
camctl::DepthRange parseDepthRange(std::string_view option, std::string_view text,
                                   bool perceived = true);

// A perceived target range [z1, z2] on `display`: -d_v < z1 (in front of the viewer's
// eyes, eq. 2) and z2 finite. `text` is the option's value, for the message.
void checkTargetRange(std::string_view option, std::string_view text,
                      const camctl::Display& display, const camctl::DepthRange& range);

// A scene depth range [c1, c2]: 0 < c1 < c2 (in front of the cameras).
void checkSceneRange(std::string_view option, std::string_view text,
                     const camctl::DepthRange& range);

// The target range of `option` if given, else the display's comfort range; a custom
// display has none, so then the option is required.
camctl::DepthRange targetRangeOr(std::string_view option, const camctl::Display& display,
                                 bool given, const camctl::DepthRange& range);

}  // namespace camctl::cli
