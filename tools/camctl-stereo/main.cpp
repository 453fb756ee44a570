// camctl-stereo: stereoscopic camera parameters by hand (thesis ch. 4).
//   camctl-stereo solve    --display D --fov DEG [--f F] --scene-range c1,c2 [--target-range z1,z2]
//   camctl-stereo retarget --from D --to D [--range z1,z2]
//   camctl-stereo map      --display D --fov DEG [--f F] --b B --cvg C --depth c[,c...]
// Bad input: one line on stderr naming it, exit status 2 (camctl::cli::runTool).
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "CommandLine.h"
#include "StereoArguments.h"
#include "camctl/Error.h"
#include "camctl/stereo/Retarget.h"
#include "camctl/stereo/SolveStereo.h"
#include "camctl/stereo/StereoGeometry.h"

using camctl::DepthRange;
using camctl::Display;
using camctl::cli::CommandLine;

namespace {

constexpr const char* kUsage =
    R"(usage: camctl-stereo COMMAND [options]   (lengths of the display in cm)
Stereoscopic camera parameters by hand (thesis ch. 4): image-shift (off-axis) cameras with
interaxial b and convergence distance c_cvg, viewed on a display.

  camctl-stereo solve --display D (--fov DEG | --fovy DEG --aspect A) [--f F]
                      --scene-range c1,c2 [--target-range z1,z2]
      b and c_cvg that map scene depths [c1, c2] exactly onto perceived depths [z1, z2]
      (eq. 22, 29), the image shift h (eq. 9) and the resulting perceived range (eq. 11)
  camctl-stereo retarget --from D --to D [--range z1,z2]
      perceived range on display --to of content made for --from at [z1, z2] (Table 2)
  camctl-stereo map --display D (--fov DEG | --fovy DEG --aspect A) [--f F]
                    --b B --cvg C --depth c[,c...]
      per scene depth c: disparity d (eq. 10), screen parallax p (eq. 4, cm and pixels
      where the display has a pixel width) and perceived depth z (eq. 11)

  D: tv, pc, 3ds (Table 2 presets, with their target ranges) or w_s,d_v,d_e in cm
     (screen width, viewer distance, eye separation; w_s,d_v uses d_e = 6.5)
  --fov DEG     horizontal opening angle of each camera (eq. 3), degrees in (0, 180)
  --fovy DEG    vertical opening angle instead (OSG's fovy), with --aspect width/height
  --f F         focal length in scene units (default 1; b and c_cvg do not depend on it)
  z1, z2        perceived depth around the screen (negative: in front of it); the
                target range defaults to the preset's comfort range
  c, c1, c2     scene depths (distance from the cameras), scene units

Exit status: 0 success, 2 bad input.
)";

std::string range(const DepthRange& r) {
  char text[96];
  std::snprintf(text, sizeof text, "[%.10g, %.10g]", r.near, r.far);
  return text;
}

void printDisplay(const Display& display) {
  std::printf("display: %.*s (w_s %.10g cm, d_v %.10g cm, d_e %.10g cm)\n",
              static_cast<int>(display.name.size()), display.name.data(), display.screenWidth,
              display.viewerDistance, display.eyeSeparation);
}

// The camera options shared by solve and map.
struct CameraArguments {
  std::optional<double> fov, fovy, aspect;
  double focalLength = 1.0;

  bool parse(CommandLine& line) {
    if (line.is("--fov"))
      fov = angle(line);
    else if (line.is("--fovy"))
      fovy = angle(line);
    else if (line.is("--aspect"))
      aspect = positive(line);
    else if (line.is("--f"))
      focalLength = positive(line);
    else
      return false;
    return true;
  }

  camctl::VirtualCamera camera() const {
    constexpr double kRadians = std::numbers::pi / 180.0;
    if (fov && fovy) throw camctl::Error("options '--fov' and '--fovy' exclude each other");
    if (fov) {
      if (aspect) throw camctl::Error("option '--aspect' goes with '--fovy', not '--fov'");
      return camctl::VirtualCamera::horizontal(*fov * kRadians, focalLength);
    }
    if (fovy) {
      if (!aspect) throw camctl::Error("option '--fovy' needs '--aspect' (width / height)");
      return camctl::VirtualCamera::vertical(*fovy * kRadians, *aspect, focalLength);
    }
    throw camctl::Error("option '--fov' (or '--fovy' with '--aspect') is needed");
  }

  static double angle(CommandLine& line) {
    const std::string_view text = line.value();
    const double degrees = camctl::cli::parseNumber(line.name(), text);
    if (!(degrees > 0.0 && degrees < 180.0))
      camctl::cli::badValue(line.name(), text, "an opening angle in (0, 180) degrees");
    return degrees;
  }
  static double positive(CommandLine& line) {
    const std::string_view text = line.value();
    const double value = camctl::cli::parseNumber(line.name(), text);
    if (!(value > 0.0)) camctl::cli::badValue(line.name(), text, "must be > 0");
    return value;
  }
};

// --display (default pc); remembers its text for messages.
struct DisplayArgument {
  Display display = Display::pc();
  std::string text = "pc";
  void parse(CommandLine& line) {
    text = line.value();
    display = camctl::cli::parseDisplay(line.name(), text);
  }
};

// --target-range / --range: parsed now, checked against the display at the end.
struct RangeArgument {
  std::optional<DepthRange> range;
  std::string text, option;
  void parse(CommandLine& line) {
    option = line.name();
    text = line.value();
    range = camctl::cli::parseDepthRange(option, text);
  }
  DepthRange target(std::string_view name, const Display& display) const {
    const DepthRange r =
        camctl::cli::targetRangeOr(name, display, range.has_value(), range.value_or(DepthRange{}));
    if (range) camctl::cli::checkTargetRange(option, text, display, r);
    return r;
  }
};

[[noreturn]] void missing(std::string_view option, std::string_view command) {
  throw camctl::Error(std::string("option '")
                          .append(option)
                          .append("' is needed by '")
                          .append(command)
                          .append("' (see --help)"));
}

int solve(CommandLine& line) {
  DisplayArgument display;
  CameraArguments camera;
  RangeArgument target;
  std::optional<DepthRange> scene;
  while (line.next()) {
    if (line.positional())
      throw camctl::Error(std::string("unexpected argument '").append(line.argument()).append("'"));
    if (line.is("--display")) {
      display.parse(line);
    } else if (line.is("--scene-range")) {
      const std::string_view text = line.value();
      scene = camctl::cli::parseDepthRange(line.name(), text, /*perceived*/ false);
      camctl::cli::checkSceneRange(line.name(), text, *scene);
    } else if (line.is("--target-range")) {
      target.parse(line);
    } else if (!camera.parse(line)) {
      line.unknown();
    }
  }
  if (!scene) missing("--scene-range", "solve");
  const DepthRange targetRange = target.target("--target-range", display.display);
  const camctl::StereoGeometry geometry(display.display, camera.camera());
  const camctl::StereoSolution solution = camctl::trySolveStereo(geometry, *scene, targetRange);
  if (!solution.valid())
    throw camctl::Error(std::string("scene range ")
                            .append(range(*scene))
                            .append(" onto target range ")
                            .append(range(targetRange))
                            .append(": ")
                            .append(camctl::describe(solution.validity)));
  const camctl::StereoParameters& p = solution.parameters;
  printDisplay(display.display);
  std::printf("scene range: %s\n", range(*scene).c_str());
  std::printf("target range: %s cm\n", range(targetRange).c_str());
  std::printf("b: %.10g\n", p.interaxial);
  std::printf("c_cvg: %.10g\n", p.convergence);
  std::printf("image shift h: %.10g (eq. 9; %.10g of the image width)\n", p.imageShift,
              p.sensorShift);
  std::printf("perceived range: %s cm (eq. 11)\n",
              range(geometry.perceivedRange(p, *scene)).c_str());
  return 0;
}

int retarget(CommandLine& line) {
  std::optional<DisplayArgument> from, to;
  RangeArgument source;
  while (line.next()) {
    if (line.positional())
      throw camctl::Error(std::string("unexpected argument '").append(line.argument()).append("'"));
    if (line.is("--from")) {
      from.emplace();
      from->parse(line);
    } else if (line.is("--to")) {
      to.emplace();
      to->parse(line);
    } else if (line.is("--range")) {
      source.parse(line);
    } else {
      line.unknown();
    }
  }
  if (!from) missing("--from", "retarget");
  if (!to) missing("--to", "retarget");
  const DepthRange made = source.target("--range", from->display);
  const DepthRange seen = camctl::retarget(from->display, to->display, made);
  std::printf("made for %.*s: %s cm\n", static_cast<int>(from->display.name.size()),
              from->display.name.data(), range(made).c_str());
  std::printf("seen on %.*s: %s cm\n", static_cast<int>(to->display.name.size()),
              to->display.name.data(), range(seen).c_str());
  if (std::isinf(seen.far))
    std::printf("note: the far end diverges on %.*s (parallax >= eye separation)\n",
                static_cast<int>(to->display.name.size()), to->display.name.data());
  return 0;
}

int map(CommandLine& line) {
  DisplayArgument display;
  CameraArguments camera;
  std::optional<double> interaxial, convergence;
  std::vector<double> depths;
  while (line.next()) {
    if (line.positional())
      throw camctl::Error(std::string("unexpected argument '").append(line.argument()).append("'"));
    if (line.is("--display")) {
      display.parse(line);
    } else if (line.is("--b")) {
      interaxial = CameraArguments::positive(line);
    } else if (line.is("--cvg")) {
      convergence = CameraArguments::positive(line);
    } else if (line.is("--depth")) {
      const std::string_view text = line.value();
      depths = camctl::cli::parseNumberList(line.name(), text);
      for (double c : depths)
        if (!(c > 0.0))
          camctl::cli::badValue(line.name(), text,
                                "scene depths must be > 0 (in front of the cameras)");
    } else if (!camera.parse(line)) {
      line.unknown();
    }
  }
  if (!interaxial) missing("--b", "map");
  if (!convergence) missing("--cvg", "map");
  if (depths.empty()) missing("--depth", "map");
  const camctl::StereoGeometry geometry(display.display, camera.camera());
  const camctl::StereoParameters p = geometry.parameters(*interaxial, *convergence);
  const bool pixels = display.display.pixelWidth > 0.0;
  printDisplay(display.display);
  std::printf("b: %.10g\nc_cvg: %.10g\n", p.interaxial, p.convergence);
  std::printf(pixels ? "c\td\tp_cm\tp_px\tz_cm\n" : "c\td\tp_cm\tz_cm\n");
  for (double c : depths) {
    const double d = geometry.disparity(p, c);        // eq. 10
    const double parallax = geometry.parallax(p, c);  // eq. 4
    const double z = geometry.perceivedDepth(p, c);   // eq. 11; inf when the eyes diverge
    if (pixels)
      std::printf("%.10g\t%.10g\t%.10g\t%.10g\t%.10g\n", c, d, parallax,
                  display.display.parallaxInPixels(parallax), z);
    else
      std::printf("%.10g\t%.10g\t%.10g\t%.10g\n", c, d, parallax, z);
  }
  if (geometry.diverges(p)) {
    // eq. 10 = divergence disparity d_e w_i / w_s: from there on no depth is perceived.
    const double fb = geometry.camera().focalLength * p.interaxial;
    std::printf("note: the eyes diverge for scene depths beyond c = %.10g (parallax >= d_e)\n",
                fb / (fb / p.convergence - geometry.divergenceDisparity()));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return camctl::cli::runTool("camctl-stereo", [&]() -> int {
    CommandLine line(argc, argv);
    if (!line.next()) throw camctl::Error("no command given (solve, retarget or map; see --help)");
    if (line.is("--help") || line.is("-h")) {
      line.flag();
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (!line.positional()) line.unknown();
    const std::string_view command = line.argument();
    if (command == "solve") return solve(line);
    if (command == "retarget") return retarget(line);
    if (command == "map") return map(line);
    throw camctl::Error(std::string("unknown command '")
                            .append(command)
                            .append("' (solve, retarget or map; see --help)"));
  });
}
