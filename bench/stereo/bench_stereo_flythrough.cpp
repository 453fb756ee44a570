// Stereo fly-through benchmark (thesis ch. 4 §6, Fig. 11, 14, 16): renders a fly-through
// of the town and of an OpenArena map (FlyThrough: at walls and away again, then a cut)
// through camctl-view's stereo path (StereoView: osgCamCtl::StereoRig, CPU controller
// driven by the DepthRangePass), and per frame measures the perceived depth range from
// the rendered depth buffer with eq. 11, for the controller and for fixed stereo with the
// same first-frame calibration (what --fixed-stereo renders with osg::DisplaySettings:
// constant b and c_cvg). Also: the linearity of the temporal transform after the cut
// (Fig. 11b, against interpolating b and c_cvg directly, Fig. 11a), the controller update
// cost, the min-max reduction cost at 1280x720 and 1920x1080, and the cost of each
// controller mode's pipeline per frame (depth pre-pass + reduction + controller + eyes).
//
//   bench_stereo_flythrough --out DIR [--size WxH] [--scene FILE]... [--map NAME | --no-map]
//                           [--cache DIR] [--walls N] [--hold S] [--velocity V]
//                           [--readback same-frame|previous-frame]
//                           [--reduction-sizes WxH,...] [--reduction-frames N] [--no-plot]
//
// --readback: same-frame (default, StereoRig::CpuReadback: the controller runs between
// the pre-pass/reduction and the eyes of the same frame) or previous-frame
// (StereoRig::CpuPreviousFrame: the parameters come from the previous frame's depth).
//
// Writes DIR/<scene>.csv (one row per frame), DIR/fig16_<scene>.png and fig11_<scene>.png
// (gnuplot), DIR/flythrough.md (the tables printed on stdout).
#include <sys/resource.h>
#include <osg/Notify>
#include <osg/Texture2D>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "FlyThrough.h"
#include "camctl/Error.h"
#include "camctl/stereo/SolveStereo.h"
#include "camctl/stereo/StereoController.h"
#include "common/CliApp.h"
#include "common/ValueParsers.h"
#include "common/FrameRenderer.h"
#include "common/SceneLoader.h"
#include "common/StereoView.h"
#include "common/ViewArguments.h"
#include "osgCamCtl/DepthRangePass.h"
#include "osgCamCtl/HeadlessContext.h"
#include "osgCamCtl/levels/OpenArenaLevel.h"

namespace fs = std::filesystem;
using camctl::DepthRange;
using camctl::StereoParameters;
using camctl::view::ImageSize;

namespace {

constexpr double kOutsideTolerance = 0.01;  // cm: a frame counts as outside beyond this
constexpr double kInfinityInCsv = 1e30;     // eq. 11 diverges: written as this

struct Options {
  fs::path out;
  ImageSize size{1280, 720};
  std::vector<std::string> scenes;
  std::string map = "oa_dm1";
  std::string cache;
  int walls = 4;
  double hold = 3.0;
  double velocity = 40.0;
  std::vector<ImageSize> reductionSizes{{1280, 720}, {1920, 1080}};
  int reductionFrames = 30;
  bool plot = true;
  bool previousFrame = false;  // --readback previous-frame
};

// Returns nullopt for --help (printed).
std::optional<Options> parse(int argc, char** argv) {
  Options o;
  std::string out, size, walls, hold, velocity, reductionSizes, reductionFrames, readback;
  camctl::cli::CliApp app("bench_stereo_flythrough",
                          "Stereo fly-through benchmark (thesis ch. 4 §6, Fig. 11, 14, 16); see "
                          "the comment at the top of bench/stereo/bench_stereo_flythrough.cpp.");
  camctl::cli::CliApp::addText(app, "--out", out, "output folder (needed)")->type_name("DIR");
  CLI::Option* sizeOption =
      app.add_option("--size", size, "frame size (default 1280x720)")->type_name("WxH");
  CLI::Option* sceneOption =
      app.add_option("--scene", o.scenes, "a scene to fly through (repeatable; default the town)")
          ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
          ->type_name("FILE");
  CLI::Option* mapOption =
      app.add_option("--map", o.map, "OpenArena map (default oa_dm1)")->type_name("NAME");
  bool noMap = false, noPlot = false;
  app.add_flag("--no-map", noMap, "no OpenArena map")->excludes(mapOption);
  app.add_option("--cache", o.cache, "OpenArena cache folder")->type_name("DIR");
  CLI::Option* wallsOption =
      app.add_option("--walls", walls, "walls approached (default 4)")->type_name("N");
  CLI::Option* holdOption =
      app.add_option("--hold", hold, "seconds at each wall (default 3)")->type_name("S");
  CLI::Option* velocityOption =
      app.add_option("--velocity", velocity, "controller velocity v, cm/s (default 40)")
          ->type_name("V");
  CLI::Option* readbackOption =
      app.add_option("--readback", readback, "same-frame (default) or previous-frame")
          ->type_name("same-frame|previous-frame");
  CLI::Option* reductionSizesOption =
      app.add_option("--reduction-sizes", reductionSizes,
                     "min-max reduction sizes (default 1280x720,1920x1080)")
          ->type_name("WxH,...");
  CLI::Option* reductionFramesOption =
      app.add_option("--reduction-frames", reductionFrames, "frames per cost (default 30)")
          ->type_name("N");
  app.add_flag("--no-plot", noPlot, "no gnuplot figures");
  if (!app.parseOrPrintHelp(argc, argv)) return std::nullopt;
  if (noMap) o.map.clear();
  o.out = out;
  if (*sizeOption) o.size = camctl::cli::parseSize("--size", size);
  if (*wallsOption) o.walls = camctl::cli::parseFrames("--walls", walls);
  if (*holdOption) o.hold = camctl::cli::parseNumber("--hold", hold);
  if (*velocityOption) o.velocity = camctl::cli::parseNumber("--velocity", velocity);
  if (*reductionSizesOption) {
    o.reductionSizes.clear();
    std::stringstream list(reductionSizes);
    for (std::string item; std::getline(list, item, ',');)
      o.reductionSizes.push_back(camctl::cli::parseSize("--reduction-sizes", item));
  }
  if (*reductionFramesOption)
    o.reductionFrames = camctl::cli::parseFrames("--reduction-frames", reductionFrames);
  if (*readbackOption)
    o.previousFrame =
        camctl::cli::parseChoice("--readback", readback, {"same-frame", "previous-frame"}) ==
        "previous-frame";
  o.plot = !noPlot;
  if (o.out.empty()) throw camctl::Error("--out DIR is needed");
  if (!*sceneOption) o.scenes = {std::string(CAMCTL_SOURCE_DIR) + "/media/scenes/town.osgt"};
  if (!(o.hold > 0.0 && o.velocity > 0.0)) throw camctl::Error("--hold and --velocity must be > 0");
  return o;
}

double csvNumber(double value) {
  return std::isinf(value) ? (value > 0 ? kInfinityInCsv : -kInfinityInCsv) : value;
}

// How far `range` lies outside `target` (0 inside).
double excess(const DepthRange& range, const DepthRange& target) {
  if (!(std::isfinite(range.near) && std::isfinite(range.far)))
    return std::numeric_limits<double>::infinity();
  return std::max({0.0, target.near - range.near, range.far - target.far});
}

struct Frame {
  double time = 0.0;
  std::string phase;
  std::optional<DepthRange> scene;           // measured [c1, c2] of the rendered depth buffer
  StereoParameters controlled;               // used in this frame
  DepthRange perceived{}, perceivedFixed{};  // eq. 11 on `scene`
  DepthRange aim{};                          // the controller's own range for this frame
  bool settled = false;                      // the controller's range for this frame is the target
  camctl::StereoController::Step step = camctl::StereoController::Step::None;
};

const char* stepName(camctl::StereoController::Step step) {
  switch (step) {
    case camctl::StereoController::Step::None:
      return "none";
    case camctl::StereoController::Step::Snapped:
      return "snapped";
    case camctl::StereoController::Step::Interpolated:
      return "interpolated";
    case camctl::StereoController::Step::Held:
      return "held";
    case camctl::StereoController::Step::KeptPrevious:
      return "kept";
  }
  return "?";
}

// Largest distance of the boundaries of ranges[first..last] from the straight lines
// between ranges[first] and ranges[last] (Fig. 11b's lines), and the boundaries' travel.
struct Linearity {
  double deviation = 0.0, travel = 0.0;
  int frames = 0;
};

Linearity linearity(const std::vector<DepthRange>& ranges) {
  Linearity result;
  result.frames = static_cast<int>(ranges.size());
  if (ranges.size() < 3) return result;
  const DepthRange& a = ranges.front();
  const DepthRange& b = ranges.back();
  result.travel = a.boundaryDistance(b);
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const double t = double(i) / double(ranges.size() - 1);
    const DepthRange line{a.near + t * (b.near - a.near), a.far + t * (b.far - a.far)};
    result.deviation = std::max(result.deviation, ranges[i].boundaryDistance(line));
  }
  return result;
}

struct SceneResult {
  std::string name;
  int frames = 0, measured = 0;
  int outsideControlled = 0, outsideFixed = 0;
  double maxExcessControlled = 0.0, maxExcessFixed = 0.0;
  int settled = 0, settledBeyondStep = 0, settledBeyondStepAtJumps = 0;
  double maxSettledExcess = 0.0, step = 0.0;
  Linearity algorithm1, parameterLerp;
  int snaps = 0;            // Snapped steps after the first frame (unmappable interpolation)
  bool cutSnapped = false;  // the recovery after the cut included a snap
  bool cutSettled = false;  // the controller reached the target before the shot ended
  double updateNanoseconds = 0.0;
  double frameMilliseconds = 0.0;
  double minNear = 0.0, maxFar = 0.0;
  std::optional<DepthRange> firstSceneRange;  // frame 0's measured range
};

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

// Algorithm 1 update cost: the recorded scene ranges replayed through a fresh controller.
double controllerUpdateNanoseconds(const camctl::StereoGeometry& geometry,
                                   const camctl::StereoController::Settings& settings,
                                   const StereoParameters& initial,
                                   const std::vector<DepthRange>& scenes, double timeStep) {
  std::vector<double> perCall;
  double sink = 0.0;
  const int calls = std::max<int>(20000, static_cast<int>(scenes.size()));
  for (int run = 0; run < 9; ++run) {
    camctl::StereoController controller(geometry, settings, initial);
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i)
      sink += controller.update(scenes[static_cast<std::size_t>(i) % scenes.size()], timeStep)
                  .interaxial;
    const auto stop = std::chrono::steady_clock::now();
    perCall.push_back(std::chrono::duration<double, std::nano>(stop - start).count() / calls);
  }
  if (sink == 42.4242) std::printf(" ");  // keeps the calls from being optimised away
  return median(perCall);
}

void writePlots(const fs::path& dir, const std::string& name, const DepthRange& target,
                int cutFrame, int cutEnd, double frameTime, bool plot) {
  const std::string csv = name + ".csv";
  std::string title = name;  // gnuplot's enhanced text reads '_' as a subscript
  for (std::size_t at = title.find('_'); at != std::string::npos; at = title.find('_', at + 2))
    title.replace(at, 1, "\\_");
  const fs::path script = dir / ("plots_" + name + ".gp");
  std::ofstream gp(script);
  const double cutStart = std::max(0, cutFrame - 10) * frameTime;
  const double cutStop = (cutEnd + 10) * frameTime;
  gp << "# Fig. 16 and Fig. 11 analogs for " << name << " (thesis ch. 4); data: " << csv << "\n"
     << "set datafile separator ','\nset datafile missing 'nan'\n"
     << "set terminal pngcairo size 1200,1100 font ',10'\nset key outside right\n"
     << "set output 'fig16_" << name << ".png'\n"
     << "set multiplot layout 3,1 title '" << title
     << ": controlled (StereoRig, Algorithm 1) vs fixed stereo, same first-frame "
        "calibration'\n"
     << "set xlabel 'time [s]'\n"
     << "set ylabel 'c [scene units]'\nset logscale y\nset title 'a) scene depth range "
        "measured from the depth buffer'\n"
     << "plot '" << csv << "' using 2:4 with lines lc rgb 'black' title 'c_1 (min)', '' using "
     << "2:5 with lines lc rgb 'gray' title 'c_2 (max)'\nunset logscale y\n"
     << "set ylabel 'z [cm]'\nset yrange [" << std::max(-70.0, target.near - 40.0) << ":"
     << target.far + 30.0 << "]\n"
     << "set title 'b) perceived depth range, eq. 11 on the measured range'\n"
     << "plot '" << csv << "' using 2:10 with lines lc rgb 'red' title 'fixed z_1', '' using "
     << "2:11 with lines lc rgb 'orange' title 'fixed z_2', '' using 2:8 with lines lw 2 lc "
     << "rgb 'dark-green' title 'controlled z_1', '' using 2:9 with lines lw 2 lc rgb 'green' "
     << "title 'controlled z_2', " << target.near << " dt 2 lc rgb 'black' title 'target', "
     << target.far << " dt 2 lc rgb 'black' notitle\nset autoscale y\n"
     << "set title 'c) stereo parameters of the controller'\nset ylabel 'b'\nset y2label "
        "'c_{cvg}'\nset y2tics\n"
     << "plot '" << csv << "' using 2:6 with lines lc rgb 'blue' title 'b', '' using 2:7 axes "
     << "x1y2 with lines lc rgb 'purple' title 'c_{cvg}'\nunset y2tics\nunset y2label\n"
     << "unset multiplot\n"
     << "set output 'fig11_" << name << ".png'\nset xrange [" << cutStart << ":" << cutStop
     << "]\nset multiplot layout 3,1 title '" << title
     << ": after the cut (static view), Fig. 11 analog'\n"
     << "set ylabel 'z [cm]'\nset title 'a) interpolating b and c_{cvg} linearly over the "
        "same frames'\n"
     << "plot '" << csv << "' using 2:16 with lines lc rgb 'red' title 'z_1', '' using 2:17 "
     << "with lines lc rgb 'orange' title 'z_2'\n"
     << "set title 'b) Algorithm 1 (eq. 30-31), measured from the depth buffer'\n"
     << "plot '" << csv << "' using 2:8 with linespoints pt 7 ps 0.4 lc rgb 'dark-green' title "
     << "'z_1', '' using 2:9 with linespoints pt 7 ps 0.4 lc rgb 'green' title 'z_2'\n"
     << "set title 'c) b and c_{cvg} of Algorithm 1'\nset ylabel 'b'\nset y2label "
        "'c_{cvg}'\nset y2tics\n"
     << "plot '" << csv << "' using 2:6 with lines lc rgb 'blue' title 'b', '' using 2:7 axes "
     << "x1y2 with lines lc rgb 'purple' title 'c_{cvg}'\n"
     << "unset multiplot\n";
  gp.close();
  if (plot) {
    const std::string command =
        "cd '" + dir.string() + "' && gnuplot '" + script.filename().string() + "'";
    if (std::system(command.c_str()) != 0)
      std::cerr << "bench_stereo_flythrough: gnuplot failed for " << name << "\n";
  }
}

SceneResult runScene(const Options& options, const std::string& name, osg::Node* scene,
                     const camctl_bench::FlyThrough::Settings& settings) {
  const camctl_bench::FlyThrough flight(*scene, settings);
  camctl::view::FrameRenderer renderer(options.size, scene);
  camctl::view::StereoOptions stereo;  // anaglyph on the PC preset, Table 2 target
  stereo.velocity = options.velocity;
  const DepthRange target = stereo.targetRange;
  camctl::view::StereoView view(renderer, scene, stereo, flight.viewMatrix(0));
  if (!view.calibration() || !view.geometry())
    throw camctl::Error(name + ": the first frame of the fly-through shows nothing");
  const StereoParameters fixed = *view.calibration();
  const camctl::StereoGeometry geometry = *view.geometry();
  osgCamCtl::StereoRig& rig = *view.rig();
  rig.setComputation(options.previousFrame ? osgCamCtl::StereoRig::CpuPreviousFrame
                                           : osgCamCtl::StereoRig::CpuReadback);

  SceneResult result;
  result.name = name;
  result.frames = flight.frameCount();
  result.step = options.velocity * flight.frameTime();  // one interpolation step (eq. 30)
  result.minNear = std::numeric_limits<double>::infinity();
  std::vector<Frame> frames;
  std::vector<double> milliseconds;
  std::vector<DepthRange> measuredScenes;
  for (int f = 0; f < flight.frameCount(); ++f) {
    milliseconds.push_back(view.render(flight.viewMatrix(f), f));
    Frame frame;
    frame.time = f * flight.frameTime();
    frame.phase = flight.phase(f);
    frame.scene = rig.getDepthRangePass()->sceneRange();  // this frame's depth buffer
    frame.controlled = rig.getParameters();               // what this frame's eyes used
    if (const camctl::StereoController* controller = rig.getController()) {
      frame.aim = controller->perceivedRange();
      frame.settled = frame.aim.boundaryDistance(target) < 1e-6;
      frame.step = controller->lastStep();
    }
    if (frame.scene) {
      measuredScenes.push_back(*frame.scene);
      frame.perceived = geometry.perceivedRange(frame.controlled, *frame.scene);  // eq. 11
      frame.perceivedFixed = geometry.perceivedRange(fixed, *frame.scene);
      result.minNear = std::min(result.minNear, frame.scene->near);
      result.maxFar = std::max(result.maxFar, frame.scene->far);
    }
    frames.push_back(frame);
  }
  result.frameMilliseconds = median(milliseconds);
  if (!frames.empty()) result.firstSceneRange = frames.front().scene;

  for (std::size_t f = 1; f < frames.size(); ++f)
    result.snaps += frames[f].step == camctl::StereoController::Step::Snapped;
  // Frames outside the target by more than one interpolation step (eq. 30: v Δt), and
  // settled frames beyond it; with --readback previous-frame those coincide with depth
  // discontinuities (c1 or c2 changing by more than 10 % in one frame) that the controller
  // sees one frame late.
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const Frame& frame = frames[f];
    if (!frame.scene) continue;
    ++result.measured;
    const double controlled = excess(frame.perceived, target);
    const double constant = excess(frame.perceivedFixed, target);
    result.outsideControlled += controlled > result.step;
    result.outsideFixed += constant > result.step;
    result.maxExcessControlled = std::max(result.maxExcessControlled, controlled);
    result.maxExcessFixed = std::max(result.maxExcessFixed, constant);
    if (frame.settled) {
      ++result.settled;
      if (controlled > result.step) {
        ++result.settledBeyondStep;
        const std::optional<DepthRange>& before = f > 0 ? frames[f - 1].scene : frame.scene;
        const bool jump = before && (std::abs(frame.scene->near / before->near - 1.0) > 0.1 ||
                                     std::abs(frame.scene->far / before->far - 1.0) > 0.1);
        result.settledBeyondStepAtJumps += jump;
      }
      result.maxSettledExcess = std::max(result.maxSettledExcess, controlled);
    }
  }

  // Linearity after the cut: the static view's measured range from the first frame after
  // the cut until the controller has settled (Fig. 11b), against interpolating b and c_cvg
  // linearly between the same end points over the same frames (Fig. 11a).
  const int cut = flight.cutFrame();
  int settledAt = cut + 1;
  while (settledAt < result.frames && !frames[settledAt].settled) ++settledAt;
  result.cutSettled = settledAt < result.frames;
  settledAt = std::min(settledAt, result.frames - 1);  // not settled: up to the last frame
  std::vector<DepthRange> algorithm1, lerp(frames.size(), DepthRange{NAN, NAN});
  std::vector<DepthRange> lerped;
  if (settledAt > cut && frames[cut].scene) {
    const DepthRange cutScene = *frames[cut].scene;
    const StereoParameters from = frames[cut].controlled;
    const StereoParameters to = camctl::solveStereo(geometry, cutScene, target);
    for (int f = cut; f <= settledAt; ++f) {
      if (frames[f].scene) algorithm1.push_back(frames[f].perceived);
      result.cutSnapped |= frames[f].step == camctl::StereoController::Step::Snapped;
      const double t = double(f - cut) / double(settledAt - cut);
      const StereoParameters p =
          geometry.parameters((1 - t) * from.interaxial + t * to.interaxial,
                              (1 - t) * from.convergence + t * to.convergence);
      lerp[f] = geometry.perceivedRange(p, cutScene);
      lerped.push_back(lerp[f]);
    }
  }
  result.algorithm1 = linearity(algorithm1);
  result.parameterLerp = linearity(lerped);

  result.updateNanoseconds =
      controllerUpdateNanoseconds(geometry, {.targetRange = target, .velocity = options.velocity},
                                  fixed, measuredScenes, flight.frameTime());

  // One row per frame.
  const fs::path csv = options.out / (name + ".csv");
  std::ofstream out(csv);
  out << "# " << name << ": per-frame stereo of the fly-through (thesis ch. 4); depths c in "
      << "scene units, perceived z in cm on the PC display (eq. 11), target [" << target.near
      << ", " << target.far << "], v = " << options.velocity << " cm/s; " << kInfinityInCsv
      << " = diverging\n"
      << "frame,time,phase,c1,c2,b,c_cvg,z1,z2,z1_fixed,z2_fixed,aim_z1,aim_z2,settled,"
         "b_fixed,lerp_z1,lerp_z2,frame_ms,step\n";
  out.precision(9);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const Frame& k = frames[f];
    out << f << ',' << k.time << ',' << k.phase << ',';
    if (k.scene)
      out << k.scene->near << ',' << k.scene->far << ',' << k.controlled.interaxial << ','
          << k.controlled.convergence << ',' << csvNumber(k.perceived.near) << ','
          << csvNumber(k.perceived.far) << ',' << csvNumber(k.perceivedFixed.near) << ','
          << csvNumber(k.perceivedFixed.far) << ',';
    else
      out << "nan,nan," << k.controlled.interaxial << ',' << k.controlled.convergence
          << ",nan,nan,nan,nan,";
    out << k.aim.near << ',' << k.aim.far << ',' << (k.settled ? 1 : 0) << ',' << fixed.interaxial
        << ',';
    if (std::isnan(lerp[f].near))
      out << "nan,nan,";
    else
      out << csvNumber(lerp[f].near) << ',' << csvNumber(lerp[f].far) << ',';
    out << milliseconds[f] << ',' << stepName(k.step) << '\n';
  }
  out.close();
  writePlots(options.out, name, target, cut, settledAt, flight.frameTime(), options.plot);
  return result;
}

// Min-max reduction cost (ch. 4 §5, Fig. 12) at `size`: frames that render the scene's
// depth into a texture, with and without a DepthRangePass reducing that texture to 1x1
// (and reading the 1x1 back); the median difference is the reduction.
struct ReductionCost {
  double milliseconds = 0.0, baseline = 0.0;
  int passes = 0;
  bool measuredSomething = false;
};

ReductionCost reductionCost(ImageSize size, osg::Node* scene, const osg::Matrixd& view,
                            int frames) {
  osgCamCtl::HeadlessContext context({64, 64, 24, /*readDepth*/ false});
  const osg::Matrixd projection = osg::Matrixd::perspective(
      camctl::view::FrameRenderer::kFovy, double(size.width) / size.height, 0.05, 500.0);
  context.camera()->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  context.camera()->setProjectionMatrix(projection);
  context.camera()->setViewMatrix(view);

  osg::ref_ptr<osg::Texture2D> depth = new osg::Texture2D;
  depth->setTextureSize(size.width, size.height);
  depth->setInternalFormat(GL_DEPTH_COMPONENT24);
  depth->setSourceFormat(GL_DEPTH_COMPONENT);
  depth->setSourceType(GL_FLOAT);
  depth->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
  depth->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
  depth->setResizeNonPowerOfTwoHint(false);
  osg::ref_ptr<osg::Camera> depthCamera = new osg::Camera;
  depthCamera->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
  depthCamera->setRenderOrder(osg::Camera::PRE_RENDER, -20000);
  depthCamera->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
  depthCamera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  depthCamera->setViewport(0, 0, size.width, size.height);
  depthCamera->setProjectionMatrix(projection);
  depthCamera->setViewMatrix(view);
  depthCamera->attach(osg::Camera::COLOR_BUFFER, GL_RGBA8);
  depthCamera->attach(osg::Camera::DEPTH_BUFFER, depth.get());
  depthCamera->addChild(scene);

  osg::ref_ptr<osgCamCtl::DepthRangePass> pass = new osgCamCtl::DepthRangePass;
  pass->setDrawChildren(false);
  pass->setReadBack(true);
  pass->setInputDepthTexture(depth.get(), projection);
  osg::ref_ptr<osg::Group> baseline = new osg::Group, reduced = new osg::Group;
  baseline->addChild(depthCamera.get());
  reduced->addChild(depthCamera.get());
  reduced->addChild(pass.get());

  const auto timeFrame = [&](osg::Group* root) {
    context.setSceneData(root);
    const auto start = std::chrono::steady_clock::now();
    context.frame();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
  };
  for (int i = 0; i < 5; ++i) {
    timeFrame(baseline.get());
    timeFrame(reduced.get());
  }
  std::vector<double> with, without;
  for (int i = 0; i < frames; ++i) {
    without.push_back(timeFrame(baseline.get()));
    with.push_back(timeFrame(reduced.get()));
  }
  ReductionCost cost;
  cost.baseline = median(without);
  cost.milliseconds = median(with) - cost.baseline;
  cost.passes = static_cast<int>(pass->reductionSizes().size()) - 1;
  cost.measuredSomething = pass->sceneRange().has_value();
  return cost;
}

// Cost of each controller mode's whole stereo pipeline at `size` (one fixed view of the
// scene): median wall time and process CPU time (all threads: llvmpipe's rasterizer threads
// included) per frame, the modes interleaved frame by frame so that the load of a shared
// machine hits them alike. "no pre-pass" is the rig with an explicit scene range (eyes and
// composite only): the difference to it is what measuring the depth costs.
struct PipelineCost {
  std::string mode;
  double wallMilliseconds = 0.0, cpuMilliseconds = 0.0;
};

double processCpuMilliseconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return (usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) * 1e3 +
         (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-3;
}

std::vector<PipelineCost> pipelineCosts(ImageSize size, osg::Node* scene, const osg::Matrixd& view,
                                        const DepthRange& sceneRange, int frames) {
  osgCamCtl::HeadlessContext context({size.width, size.height, 24, /*readDepth*/ false});
  context.camera()->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  context.camera()->setProjectionMatrixAsPerspective(
      camctl::view::FrameRenderer::kFovy, double(size.width) / size.height, 1.0, 10000.0);
  context.camera()->setViewMatrix(view);
  struct Mode {
    std::string name;
    osg::ref_ptr<osgCamCtl::StereoRig> rig;
    std::vector<double> wall, cpu;
  };
  std::vector<Mode> modes;
  const auto add = [&](const std::string& name, osgCamCtl::StereoRig::Computation computation,
                       bool explicitRange) {
    osg::ref_ptr<osgCamCtl::StereoRig> rig =
        new osgCamCtl::StereoRig(camctl::Display::pc(), camctl::Display::pc().comfortRange);
    rig->setComputation(computation);
    if (explicitRange) rig->setSceneRange(sceneRange);
    rig->addChild(scene);
    modes.push_back({name, rig, {}, {}});
  };
  add("no pre-pass (explicit scene range)", osgCamCtl::StereoRig::CpuReadback, true);
  add("CpuPreviousFrame", osgCamCtl::StereoRig::CpuPreviousFrame, false);
  add("CpuReadback (same frame)", osgCamCtl::StereoRig::CpuReadback, false);
  add("GpuResident", osgCamCtl::StereoRig::GpuResident, false);
  for (int i = -3; i < frames; ++i) {  // three warm-up rounds
    for (Mode& mode : modes) {
      context.setSceneData(mode.rig.get());
      const double cpu = processCpuMilliseconds();
      const auto start = std::chrono::steady_clock::now();
      context.frame();
      const double wall =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      if (i < 0) continue;
      mode.wall.push_back(wall);
      mode.cpu.push_back(processCpuMilliseconds() - cpu);
    }
  }
  std::vector<PipelineCost> costs;
  for (const Mode& mode : modes) costs.push_back({mode.name, median(mode.wall), median(mode.cpu)});
  return costs;
}

std::string fixed2(double value) {
  char text[64];
  if (std::isinf(value)) return "∞";
  std::snprintf(text, sizeof text, "%.2f", value);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  if (!std::getenv("OSG_NOTIFY_LEVEL")) osg::setNotifyLevel(osg::WARN);
  try {
    const std::optional<Options> parsed = parse(argc, argv);
    if (!parsed) return 0;
    const Options& options = *parsed;
    fs::create_directories(options.out);
    struct Level {
      std::string name;
      osg::ref_ptr<osg::Node> node;
      camctl_bench::FlyThrough::Settings flight;
    };
    std::vector<Level> levels;
    for (const std::string& file : options.scenes) {
      Level level{fs::path(file).stem().string(), camctl::view::SceneLoader::loadOne(file), {}};
      level.flight.eyeHeight = 1.7;
      level.flight.closeDistance = 0.5;
      levels.push_back(level);
    }
    if (!options.map.empty()) {
      osgCamCtl::OpenArenaLevel arena(options.cache);
      Level level{options.map, arena.load(options.map), {}};
      level.flight.eyeHeight = 1.4;  // Quake's 56-unit player, in metres
      level.flight.closeDistance = 0.3;
      levels.push_back(level);
    }
    for (Level& level : levels) {
      level.flight.walls = options.walls;
      level.flight.holdSeconds = options.hold;
    }

    std::ostringstream md;
    md << "Fly-through at " << options.size.width << "x" << options.size.height
       << ", PC display, target [-8, 14] cm, v = " << options.velocity
       << " cm/s, 30 fps, controller "
       << (options.previousFrame
               ? "StereoRig::CpuPreviousFrame (parameters from the previous frame's depth)"
               : "StereoRig::CpuReadback (parameters from the same frame's depth: pre-pass, "
                 "reduction, controller, then the eyes)")
       << "; perceived range from each frame's depth buffer (DepthRangePass) with "
          "eq. 11; fixed = constant b, c_cvg of the first frame (--fixed-stereo).\n\n"
       << "Outside = more than one interpolation step v Δt = " << fixed2(options.velocity / 30.0)
       << " cm beyond the target; settled = the controller's own range for the frame is the "
          "target; jumps = c1 or c2 changed by > 10 % since the previous frame.\n\n"
       << "| scene | frames | c1 min / c2 max | frames outside: controller / fixed | "
          "max excess cm: controller / fixed | settled frames outside (at jumps) | "
          "linearity after the cut: Algorithm 1 / "
          "lerp(b, c_cvg), cm (travel) | snaps | controller update | frame ms |\n"
       << "|---|---:|---|---|---|---|---|---:|---:|---:|\n";
    std::vector<SceneResult> results;
    std::optional<DepthRange> firstSceneRange;
    for (Level& level : levels) {
      const SceneResult r = runScene(options, level.name, level.node.get(), level.flight);
      if (!firstSceneRange) firstSceneRange = r.firstSceneRange;
      md << "| " << r.name << " | " << r.frames << " | " << fixed2(r.minNear) << " / "
         << fixed2(r.maxFar) << " | " << r.outsideControlled << " / " << r.outsideFixed << " | "
         << fixed2(r.maxExcessControlled) << " / " << fixed2(r.maxExcessFixed) << " | "
         << r.settledBeyondStep << " of " << r.settled << " (" << r.settledBeyondStepAtJumps
         << "; max excess " << fixed2(r.maxSettledExcess) << ") | "
         << fixed2(r.algorithm1.deviation) << " / " << fixed2(r.parameterLerp.deviation) << " ("
         << fixed2(r.algorithm1.travel) << ", " << r.algorithm1.frames << " frames"
         << (r.cutSnapped ? ", snapped" : "") << (r.cutSettled ? "" : ", not settled") << ") | "
         << r.snaps << " | " << fixed2(r.updateNanoseconds / 1000.0) << " µs | "
         << fixed2(r.frameMilliseconds) << " |\n";
      std::cout << "." << std::flush;
      results.push_back(r);
    }
    md << "\nMin-max reduction (ch. 4 §5, Fig. 12; reducing a rendered depth texture to 1x1 and "
          "reading it back, median frame time with minus without; thesis: 0.09 / 0.18 ms on a "
          "GTX 580):\n\n| size | passes | reduction ms | frame without ms "
          "|\n|---|---:|---:|---:|\n";
    if (!levels.empty()) {
      camctl_bench::FlyThrough::Settings settings = levels.front().flight;
      const camctl_bench::FlyThrough flight(*levels.front().node, settings);
      for (const ImageSize& size : options.reductionSizes) {
        const ReductionCost cost = reductionCost(size, levels.front().node.get(),
                                                 flight.viewMatrix(0), options.reductionFrames);
        if (!cost.measuredSomething)
          throw camctl::Error("reduction benchmark: the pass measured no depth range");
        md << "| " << size.width << "x" << size.height << " | " << cost.passes << " | "
           << fixed2(cost.milliseconds) << " | " << fixed2(cost.baseline) << " |\n";
      }
      md << "\nStereo pipeline per frame at " << options.size.width << "x" << options.size.height
         << " (first view of " << levels.front().name << "; anaglyph; median of "
         << options.reductionFrames
         << " frames, modes interleaved; CPU = process CPU time, all threads):\n\n"
            "| mode | wall ms | CPU ms |\n|---|---:|---:|\n";
      if (!firstSceneRange)
        throw camctl::Error("pipeline benchmark: the first frame measured no depth range");
      for (const PipelineCost& cost :
           pipelineCosts(options.size, levels.front().node.get(), flight.viewMatrix(0),
                         *firstSceneRange, options.reductionFrames))
        md << "| " << cost.mode << " | " << fixed2(cost.wallMilliseconds) << " | "
           << fixed2(cost.cpuMilliseconds) << " |\n";
    }
    std::cout << "\n" << md.str();
    std::ofstream(options.out / "flythrough.md") << md.str();
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "bench_stereo_flythrough: " << error.what() << '\n';
    return 2;
  }
}
