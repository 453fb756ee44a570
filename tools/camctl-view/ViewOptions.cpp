#include "ViewOptions.h"

#include <charconv>
#include <cmath>
#include <system_error>

#include "camctl/Error.h"

namespace camctl::view {

namespace {

[[noreturn]] void fail(std::string_view option, std::string_view text, std::string_view why) {
  throw camctl::Error("option '" + std::string(option) + "': bad value '" + std::string(text) +
                      "' (" + std::string(why) + ")");
}

// std::from_chars instead of stoi/stod: no locale, no leading blanks or '+', and we can
// insist that the whole text is the number ("12abc" and "1.5" are not frame counts).
bool parseInt(std::string_view text, long long& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && !text.empty();
}

bool parseDouble(std::string_view text, double& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && !text.empty() &&
         std::isfinite(value);
}

}  // namespace

ImageSize ViewOptions::parseSize(std::string_view option, std::string_view text) {
  const auto x = text.find('x');
  long long width = 0, height = 0;
  if (x == std::string_view::npos || !parseInt(text.substr(0, x), width) ||
      !parseInt(text.substr(x + 1), height))
    fail(option, text, "expected WIDTHxHEIGHT, e.g. 1280x720");
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide)
    fail(option, text, "each side must be 1.." + std::to_string(kMaxSide));
  return {static_cast<int>(width), static_cast<int>(height)};
}

int ViewOptions::parseFrames(std::string_view option, std::string_view text) {
  long long frames = 0;
  if (!parseInt(text, frames)) fail(option, text, "expected a whole number of frames");
  if (frames < 1 || frames > kMaxFrames)
    fail(option, text, "must be 1.." + std::to_string(kMaxFrames));
  return static_cast<int>(frames);
}

osg::Vec3d ViewOptions::parseVector(std::string_view option, std::string_view text) {
  osg::Vec3d v;
  std::string_view rest = text;
  for (int i = 0; i < 3; ++i) {
    const auto comma = rest.find(',');
    const bool last = i == 2;
    if (last != (comma == std::string_view::npos) || !parseDouble(rest.substr(0, comma), v[i]))
      fail(option, text, "expected three finite numbers x,y,z");
    if (!last) rest = rest.substr(comma + 1);
  }
  return v;
}

ViewOptions ViewOptions::parse(int argc, const char* const* argv) {
  ViewOptions options;
  bool optionsEnded = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (optionsEnded || arg.size() < 2 || arg[0] != '-') {
      options.models.emplace_back(arg);
      continue;
    }
    if (arg == "--") {
      optionsEnded = true;
      continue;
    }
    // Both "--size 64x48" and "--size=64x48".
    std::string_view name = arg;
    std::optional<std::string_view> inlineValue;
    if (const auto equals = arg.find('='); equals != std::string_view::npos) {
      name = arg.substr(0, equals);
      inlineValue = arg.substr(equals + 1);
    }
    auto value = [&]() -> std::string_view {
      if (inlineValue) return *inlineValue;
      // "--size --out x.png" is a forgotten value, not a size called "--out"; values
      // with one dash ("--eye -5,0,0") are fine.
      if (i + 1 >= argc || std::string_view(argv[i + 1]).starts_with("--"))
        throw camctl::Error("option '" + std::string(name) + "' needs a value");
      return argv[++i];
    };
    auto flag = [&]() {
      if (inlineValue) throw camctl::Error("option '" + std::string(name) + "' takes no value");
      return true;
    };
    if (name == "--size") {
      options.size = parseSize(name, value());
    } else if (name == "--frames") {
      options.frames = parseFrames(name, value());
    } else if (name == "--eye") {
      options.eye = parseVector(name, value());
    } else if (name == "--center") {
      options.center = parseVector(name, value());
    } else if (name == "--up") {
      options.up = parseVector(name, value());
    } else if (name == "--path") {
      options.pathFile = value();
      if (options.pathFile.empty()) throw camctl::Error("option '--path' needs a file name");
    } else if (name == "--orbit") {
      options.orbit = flag();
    } else if (name == "--out") {
      options.output = value();
      if (options.output.empty()) throw camctl::Error("option '--out' needs a file name");
    } else if (name == "--stats") {
      options.stats = flag();
    } else if (name == "--help" || name == "-h") {
      options.help = flag();
    } else {
      throw camctl::Error("unknown option '" + std::string(arg) + "' (see --help)");
    }
  }
  if (options.help) return options;

  const bool fixed = options.eye || options.center || options.up;
  if (int(fixed) + int(!options.pathFile.empty()) + int(options.orbit) > 1)
    throw camctl::Error("options '--eye/--center/--up', '--path' and '--orbit' exclude each other");
  if (options.models.empty())
    throw camctl::Error("no model given (usage: camctl-view MODEL... [options], see --help)");
  return options;
}

const char* ViewOptions::usage() {
  return R"(usage: camctl-view MODEL... [options]
Renders the models (any format osgDB reads) headless, osgviewer-style, and writes images or a video.

  --size WxH          frame size in pixels (default 1280x720, each side 1..8192)
  --frames N          number of frames to render (default 1)
camera (one of; default: osgviewer's home position, looking along +y at the bounding sphere, z up):
  --eye x,y,z --center x,y,z --up x,y,z
                      fixed look-at; parts left out come from the home position
  --path FILE         an osg::AnimationPath text file (lines "time x y z qx qy qz qw"),
                      sampled evenly over its duration
  --orbit             orbit the bounding sphere once over the N frames
output:
  --out out.png       one image; with N > 1 frames it holds the last frame (default out.png)
  --out out_%04d.png  one image per frame, numbered from 0
  --out out.mp4       a video (.mp4 or .avi, MPEG-4 at 30 fps)
  --stats             print frame time statistics (mean, median, min ms and fps) on stdout

Output appears only when everything succeeded. Exit status: 0 success, 2 bad input.
)";
}

}  // namespace camctl::view
