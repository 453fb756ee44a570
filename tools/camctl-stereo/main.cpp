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

#include "camctl/Error.h"
#include "camctl/stereo/Retarget.h"
#include "camctl/stereo/SolveStereo.h"
#include "camctl/stereo/StereoGeometry.h"
#include "common/CliApp.h"
#include "common/ValueParsers.h"
#include "common/RunTool.h"
#include "common/StereoArguments.h"

using camctl::DepthRange;
using camctl::Display;

namespace {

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

// The camera options shared by solve and map, as given.
struct CameraArguments {
  std::string fov, fovy, aspect, focalLength;

  void define(CLI::App& command) {
    command
        .add_option("--fov", fov,
                    "horizontal opening angle of each camera (eq. 3), degrees "
                    "in (0, 180)")
        ->type_name("DEG");
    command
        .add_option("--fovy", fovy, "vertical opening angle instead (OSG's fovy), with --aspect")
        ->type_name("DEG");
    command.add_option("--aspect", aspect, "width / height, with --fovy")->type_name("A");
    command
        .add_option("--f", focalLength,
                    "focal length in scene units (default 1; b and c_cvg do not depend on it)")
        ->type_name("F");
  }

  camctl::VirtualCamera camera(const CLI::App& command) const {
    constexpr double kRadians = std::numbers::pi / 180.0;
    std::optional<double> h, v, a;
    if (given(command, "--fov")) h = angle("--fov", fov);
    if (given(command, "--fovy")) v = angle("--fovy", fovy);
    if (given(command, "--aspect")) a = positive("--aspect", aspect);
    const double f = given(command, "--f") ? positive("--f", focalLength) : 1.0;
    if (h && v) throw camctl::Error("options '--fov' and '--fovy' exclude each other");
    if (h) {
      if (a) throw camctl::Error("option '--aspect' goes with '--fovy', not '--fov'");
      return camctl::VirtualCamera::horizontal(*h * kRadians, f);
    }
    if (v) {
      if (!a) throw camctl::Error("option '--fovy' needs '--aspect' (width / height)");
      return camctl::VirtualCamera::vertical(*v * kRadians, *a, f);
    }
    throw camctl::Error("option '--fov' (or '--fovy' with '--aspect') is needed");
  }

  static bool given(const CLI::App& command, const std::string& name) {
    return command.count(name) > 0;
  }
  static double angle(std::string_view option, std::string_view text) {
    const double degrees = camctl::cli::parseNumber(option, text);
    if (!(degrees > 0.0 && degrees < 180.0))
      camctl::cli::badValue(option, text, "an opening angle in (0, 180) degrees");
    return degrees;
  }
  static double positive(std::string_view option, std::string_view text) {
    const double value = camctl::cli::parseNumber(option, text);
    if (!(value > 0.0)) camctl::cli::badValue(option, text, "must be > 0");
    return value;
  }
};

// A display option (default pc).
Display displayOf(const CLI::App& command, const std::string& option, const std::string& text) {
  return command.count(option) ? camctl::cli::parseDisplay(option, text) : Display::pc();
}

// --target-range / --range: checked against the display.
DepthRange targetOf(const CLI::App& command, const std::string& option, const std::string& text,
                    const Display& display) {
  const bool given = command.count(option) > 0;
  const DepthRange parsed = given ? camctl::cli::parseDepthRange(option, text) : DepthRange{};
  const DepthRange r = camctl::cli::targetRangeOr(option, display, given, parsed);
  if (given) camctl::cli::checkTargetRange(option, text, display, r);
  return r;
}

[[noreturn]] void missing(std::string_view option, std::string_view command) {
  throw camctl::Error(std::string("option '")
                          .append(option)
                          .append("' is needed by '")
                          .append(command)
                          .append("' (see --help)"));
}

// The three commands' options, as given.
struct Arguments {
  std::string display = "pc", sceneRange, targetRange;  // solve, map
  CameraArguments camera;
  std::string from, to, range;                  // retarget
  std::string interaxial, convergence, depths;  // map
};

int solve(const CLI::App& command, const Arguments& a) {
  const Display display = displayOf(command, "--display", a.display);
  if (!command.count("--scene-range")) missing("--scene-range", "solve");
  const DepthRange scene =
      camctl::cli::parseDepthRange("--scene-range", a.sceneRange, /*perceived*/ false);
  camctl::cli::checkSceneRange("--scene-range", a.sceneRange, scene);
  const DepthRange targetRange = targetOf(command, "--target-range", a.targetRange, display);
  const camctl::StereoGeometry geometry(display, a.camera.camera(command));
  const camctl::StereoSolution solution = camctl::trySolveStereo(geometry, scene, targetRange);
  if (!solution.valid())
    throw camctl::Error(std::string("scene range ")
                            .append(range(scene))
                            .append(" onto target range ")
                            .append(range(targetRange))
                            .append(": ")
                            .append(camctl::describe(solution.validity)));
  const camctl::StereoParameters& p = solution.parameters;
  printDisplay(display);
  std::printf("scene range: %s\n", range(scene).c_str());
  std::printf("target range: %s cm\n", range(targetRange).c_str());
  std::printf("b: %.10g\n", p.interaxial);
  std::printf("c_cvg: %.10g\n", p.convergence);
  std::printf("image shift h: %.10g (eq. 9; %.10g of the image width)\n", p.imageShift,
              p.sensorShift);
  std::printf("perceived range: %s cm (eq. 11)\n",
              range(geometry.perceivedRange(p, scene)).c_str());
  return 0;
}

int retarget(const CLI::App& command, const Arguments& a) {
  if (!command.count("--from")) missing("--from", "retarget");
  if (!command.count("--to")) missing("--to", "retarget");
  const Display from = camctl::cli::parseDisplay("--from", a.from);
  const Display to = camctl::cli::parseDisplay("--to", a.to);
  const DepthRange made = targetOf(command, "--range", a.range, from);
  const DepthRange seen = camctl::retarget(from, to, made);
  std::printf("made for %.*s: %s cm\n", static_cast<int>(from.name.size()), from.name.data(),
              range(made).c_str());
  std::printf("seen on %.*s: %s cm\n", static_cast<int>(to.name.size()), to.name.data(),
              range(seen).c_str());
  if (std::isinf(seen.far))
    std::printf("note: the far end diverges on %.*s (parallax >= eye separation)\n",
                static_cast<int>(to.name.size()), to.name.data());
  return 0;
}

int map(const CLI::App& command, const Arguments& a) {
  const Display display = displayOf(command, "--display", a.display);
  if (!command.count("--b")) missing("--b", "map");
  const double interaxial = CameraArguments::positive("--b", a.interaxial);
  if (!command.count("--cvg")) missing("--cvg", "map");
  const double convergence = CameraArguments::positive("--cvg", a.convergence);
  if (!command.count("--depth")) missing("--depth", "map");
  const std::vector<double> depths = camctl::cli::parseNumberList("--depth", a.depths);
  for (double c : depths)
    if (!(c > 0.0))
      camctl::cli::badValue("--depth", a.depths,
                            "scene depths must be > 0 (in front of the cameras)");
  const camctl::StereoGeometry geometry(display, a.camera.camera(command));
  const camctl::StereoParameters p = geometry.parameters(interaxial, convergence);
  const bool pixels = display.pixelWidth > 0.0;
  printDisplay(display);
  std::printf("b: %.10g\nc_cvg: %.10g\n", p.interaxial, p.convergence);
  std::printf(pixels ? "c\td\tp_cm\tp_px\tz_cm\n" : "c\td\tp_cm\tz_cm\n");
  for (double c : depths) {
    const double d = geometry.disparity(p, c);        // eq. 10
    const double parallax = geometry.parallax(p, c);  // eq. 4
    const double z = geometry.perceivedDepth(p, c);   // eq. 11; inf when the eyes diverge
    if (pixels)
      std::printf("%.10g\t%.10g\t%.10g\t%.10g\t%.10g\n", c, d, parallax,
                  display.parallaxInPixels(parallax), z);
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

// The command line: CLI11 subcommands with the camctl conventions.
struct Definition {
  camctl::cli::CliApp app{"camctl-stereo",
                          "Stereoscopic camera parameters by hand (thesis ch. 4): image-shift "
                          "(off-axis) cameras with interaxial b and convergence distance c_cvg, "
                          "viewed on a display (lengths in cm)."};
  CLI::App *solve, *retarget, *map;
  Arguments a;
  Definition();
};

Definition::Definition() {
  app.footer(
      "D: tv, pc, 3ds (Table 2 presets, with their target ranges) or w_s,d_v,d_e in cm (screen "
      "width, viewer distance, eye separation; w_s,d_v uses d_e = 6.5). z1, z2: perceived depth "
      "around the screen (negative: in front of it); the target range defaults to the preset's "
      "comfort range. c, c1, c2: scene depths (distance from the cameras), scene units. Exit "
      "status: 0 success, 2 bad input.");
  solve = app.add_subcommand("solve",
                             "b and c_cvg that map scene depths [c1, c2] exactly onto perceived "
                             "depths [z1, z2] (eq. 22, 29), the image shift h (eq. 9) and the "
                             "resulting perceived range (eq. 11)");
  retarget = app.add_subcommand(
      "retarget",
      "perceived range on display --to of content made for --from at [z1, z2] (Table 2)");
  map = app.add_subcommand("map",
                           "per scene depth c: disparity d (eq. 10), screen parallax p (eq. 4, cm "
                           "and pixels where the display has a pixel width) and perceived depth "
                           "z (eq. 11)");
  for (CLI::App* command : {solve, retarget, map}) {
    camctl::cli::CliApp::applyConventions(*command);
    command->fallthrough();  // -h/--help
  }
  for (CLI::App* command : {solve, map}) {
    command->add_option("--display", a.display, "the display (default pc)")->type_name("D");
    a.camera.define(*command);
  }
  solve->add_option("--scene-range", a.sceneRange, "scene depths to show (needed)")
      ->type_name("c1,c2");
  solve->add_option("--target-range", a.targetRange, "perceived depths to show them at")
      ->type_name("z1,z2");
  retarget->add_option("--from", a.from, "the display the content was made for")->type_name("D");
  retarget->add_option("--to", a.to, "the display it is seen on")->type_name("D");
  retarget->add_option("--range", a.range, "the perceived range it was made for")
      ->type_name("z1,z2");
  map->add_option("--b", a.interaxial, "interaxial b")->type_name("B");
  map->add_option("--cvg", a.convergence, "convergence distance c_cvg")->type_name("C");
  map->add_option("--depth", a.depths, "scene depths")->type_name("c[,c...]");
}

}  // namespace

int main(int argc, char** argv) {
  return camctl::cli::runTool("camctl-stereo", [&]() -> int {
    Definition d;
    d.app.parseOnly(argc, argv);
    if (d.app.helpRequested()) {
      std::fputs(d.app.help().c_str(), stdout);
      return 0;
    }
    const std::vector<CLI::App*> commands = d.app.get_subcommands();
    if (commands.empty()) {
      for (const std::string& argument : d.app.remaining())
        if (!argument.starts_with("-"))
          throw camctl::Error(std::string("unknown command '")
                                  .append(argument)
                                  .append("' (solve, retarget or map; see --help)"));
      d.app.rejectExtras();
      throw camctl::Error("no command given (solve, retarget or map; see --help)");
    }
    d.app.rejectExtras();
    const CLI::App& command = *commands.front();
    if (&command == d.solve) return solve(command, d.a);
    if (&command == d.retarget) return retarget(command, d.a);
    return map(command, d.a);
  });
}
