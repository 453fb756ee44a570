#include "common/StereoArguments.h"

#include <array>
#include <charconv>
#include <cmath>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "camctl/Error.h"
#include "common/ValueParsers.h"

namespace camctl::cli {

namespace {

std::string number(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

// Names an infinite item of a comma list before parseNumberList rejects it as not finite.
void rejectInfinity(std::string_view option, std::string_view text, std::string_view what) {
  std::string_view rest = text;
  while (true) {
    const auto comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    double value = 0.0;
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), value);
    if (error == std::errc() && end == item.data() + item.size() && std::isinf(value))
      badValue(option, text, what);
    if (comma == std::string_view::npos) return;
    rest = rest.substr(comma + 1);
  }
}

}  // namespace

camctl::Display parseDisplay(std::string_view option, std::string_view text) {
  if (text == "tv") return camctl::Display::tv();
  if (text == "pc") return camctl::Display::pc();
  if (text == "3ds") return camctl::Display::nintendo3ds();
  // Without a comma it can only be a preset name.
  if (text.find(',') == std::string_view::npos)
    badValue(option, text, "expected tv, pc, 3ds or w_s,d_v,d_e in cm");
  const std::vector<double> values = parseNumberList(option, text);
  if (values.size() != 2 && values.size() != 3)
    badValue(option, text, "expected tv, pc, 3ds or w_s,d_v,d_e in cm");
  static constexpr const char* kNames[] = {"screen width w_s", "viewer distance d_v",
                                           "eye separation d_e"};
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!(values[i] > 0.0)) badValue(option, text, std::string(kNames[i]).append(" must be > 0"));
  return camctl::Display::custom(
      values[0], values[1],
      values.size() == 3 ? values[2] : camctl::Display::kAverageEyeSeparation);
}

camctl::DepthRange parseDepthRange(std::string_view option, std::string_view text, bool perceived) {
  if (perceived)
    rejectInfinity(option, text,
                   "infinity is the divergence limit: no parallax below the eye separation "
                   "shows a point there (ch. 4 eq. 2)");
  const std::array<double, 2> values = parseNumbers<2>(option, text);
  if (!(values[0] < values[1])) badValue(option, text, "needs near < far");
  return {values[0], values[1]};
}

void checkTargetRange(std::string_view option, std::string_view text,
                      const camctl::Display& display, const camctl::DepthRange& range) {
  if (!(range.near > -display.viewerDistance))
    badValue(option, text,
             std::string("z1 must lie in front of the viewer's eyes: z1 > -d_v = ")
                 .append(number(-display.viewerDistance))
                 .append(" cm on display '")
                 .append(display.name)
                 .append("'"));
}

void checkSceneRange(std::string_view option, std::string_view text,
                     const camctl::DepthRange& range) {
  if (!(range.near > 0.0))
    badValue(option, text, "scene depths must be > 0 (in front of the cameras)");
}

camctl::DepthRange targetRangeOr(std::string_view option, const camctl::Display& display,
                                 bool given, const camctl::DepthRange& range) {
  if (given) return range;
  if (display.comfortRange.ordered()) return display.comfortRange;
  throw camctl::Error(std::string("option '")
                          .append(option)
                          .append("' is needed with a custom display (no preset target range)"));
}

}  // namespace camctl::cli
