#include "common/ViewArguments.h"

#include <array>
#include <limits>
#include <string>

#include "camctl/Error.h"
#include "common/ValueParsers.h"

namespace camctl::cli {

camctl::view::ImageSize parseSize(std::string_view option, std::string_view text) {
  const auto x = text.find('x');
  const auto side = [&](std::string_view part) {
    try {
      return parseInteger(option, part, std::numeric_limits<long long>::min(),
                          std::numeric_limits<long long>::max());
    } catch (const camctl::Error&) {
      badValue(option, text, "expected WIDTHxHEIGHT, e.g. 1280x720");
    }
  };
  if (x == std::string_view::npos) badValue(option, text, "expected WIDTHxHEIGHT, e.g. 1280x720");
  const long long width = side(text.substr(0, x)), height = side(text.substr(x + 1));
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide)
    badValue(option, text, std::string("each side must be 1..").append(std::to_string(kMaxSide)));
  return {static_cast<int>(width), static_cast<int>(height)};
}

int parseFrames(std::string_view option, std::string_view text) {
  return static_cast<int>(parseInteger(option, text, 1, kMaxFrames));
}

osg::Vec3d parseVector(std::string_view option, std::string_view text) {
  const std::array<double, 3> v = parseNumbers<3>(option, text);
  return {v[0], v[1], v[2]};
}

}  // namespace camctl::cli
