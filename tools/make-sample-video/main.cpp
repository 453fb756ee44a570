// camctl-make-sample-video (--card CARD.json | --target IMAGE [--target-width M] [--samples N])
// -o OUT.mp4 [--frames N] [--size WxH] [--seed S]
// renders the marker card with OSG (headless) into a test video filmed by a simulated
// hand-held camera (ClipScript.h: motion, auto exposure, white-balance change, tone curve,
// noise, JPEG, an occluding hand, a moving specular highlight, tracking loss), and writes
// the per-frame ground truth next to it as OUT.mp4.truth.csv (TruthCsv.h). Thesis ch. 5 §5.
// Output is written to temporary names and renamed on success; bad input is one line on
// stderr and exit status 2.
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <system_error>

#include <opencv2/imgproc.hpp>

#include "CardScene.h"
#include "ClipScript.h"
#include "HandShape.h"
#include "SampleVideoOutput.h"
#include "TruthCsv.h"
#include "camctl/Error.h"
#include "camctl/sim/CameraColorModel.h"
#include "camctl/sim/WhiteBalancePresets.h"
#include "common/CliApp.h"
#include "common/MarkerCard.h"
#include "common/PlanarTarget.h"
#include "common/RunTool.h"
#include "common/ValueParsers.h"

namespace {

struct Options {
  std::string card, target, out;
  double targetWidth = 0.21;  // the card's width: the same scene scale
  int targetSamples = camctl::common::PlanarTargetSettings{}.maxSamples;
  int frames = 90, width = 1280, height = 720, supersample = 2;
  std::uint32_t seed = 1;
  std::string presets = "/usr/share/darktable/wb_presets.json";
  std::string maker = "Canon", model = "EOS 5D Mark II";
};

void parseSize(const std::string& text, Options& o) {
  const std::size_t x = text.find('x');
  if (x == std::string::npos) camctl::cli::badValue("--size", text, "expected WxH, e.g. 1280x720");
  o.width = static_cast<int>(camctl::cli::parseInteger("--size", text.substr(0, x), 64, 3840));
  o.height = static_cast<int>(camctl::cli::parseInteger("--size", text.substr(x + 1), 36, 2160));
  if (o.width % 2 || o.height % 2) {
    camctl::cli::badValue("--size", text, "the video needs an even width and height");
  }
}

}  // namespace

int main(int argc, char** argv) {
  return camctl::cli::runTool("camctl-make-sample-video", [&]() {
    using namespace camctl::samplevideo;
    Options o;
    camctl::cli::CliApp app(
        "camctl-make-sample-video",
        "writes OUT.mp4 (H.264, 30 fps) and its ground truth OUT.mp4.truth.csv");
    app.add_option("--card", o.card, "the marker card (card.json)")->type_name("CARD.json");
    app.add_option("--target", o.target,
                   "instead of the card: any image as the tracked planar surface "
                   "(camctl-ar --target)")
        ->type_name("IMAGE");
    camctl::cli::CliApp::addValue(
        app, "--target-width",
        [&](const std::string& option, const std::string& text) {
          o.targetWidth = camctl::cli::parseNumber(option, text);
          if (!(o.targetWidth > 0.0 && o.targetWidth < 10.0))
            camctl::cli::badValue(option, text, "expected metres, > 0 and < 10");
        },
        "--target: its width in metres (default 0.21, the card's)")
        ->type_name("M");
    camctl::cli::CliApp::addValue(
        app, "--samples",
        [&](const std::string& option, const std::string& text) {
          o.targetSamples = static_cast<int>(camctl::cli::parseInteger(option, text, 4, 5000));
        },
        "--target: its color samples, as camctl-ar --samples (default 200; the truth's sample "
        "ids are these)")
        ->type_name("N");
    app.add_option("-o,--out", o.out, "output video")->type_name("OUT.mp4");
    camctl::cli::CliApp::addValue(
        app, "--frames",
        [&](const std::string& option, const std::string& text) {
          o.frames = static_cast<int>(camctl::cli::parseInteger(option, text, 1, 100000));
        },
        "frames (default 90)")
        ->type_name("N");
    camctl::cli::CliApp::addValue(
        app, "--size", [&](const std::string&, const std::string& text) { parseSize(text, o); },
        "even frame size (default 1280x720)")
        ->type_name("WxH");
    camctl::cli::CliApp::addValue(
        app, "--seed",
        [&](const std::string& option, const std::string& text) {
          o.seed =
              static_cast<std::uint32_t>(camctl::cli::parseInteger(option, text, 0, 4294967295LL));
        },
        "hand-held motion and noise seed (default 1)")
        ->type_name("S");
    camctl::cli::CliApp::addValue(
        app, "--supersample",
        [&](const std::string& option, const std::string& text) {
          o.supersample = static_cast<int>(camctl::cli::parseInteger(option, text, 1, 4));
        },
        "K x K samples per pixel (default 2)")
        ->type_name("K");
    app.add_option("--presets", o.presets,
                   "darktable white-balance presets (default " + o.presets + ")")
        ->type_name("FILE");
    camctl::cli::CliApp::addValue(
        app, "--camera",
        [&](const std::string& option, const std::string& text) {
          const std::size_t slash = text.find('/');
          if (slash == std::string::npos)
            camctl::cli::badValue(option, text, "expected MAKER/MODEL");
          o.maker = text.substr(0, slash);
          o.model = text.substr(slash + 1);
        },
        "the camera whose Cloudy -> Fluorescent change is filmed (default Canon/EOS 5D Mark II)")
        ->type_name("MAKER/MODEL");
    if (!app.parseOrPrintHelp(argc, argv)) return 0;
    if (o.card.empty() && o.target.empty())
      throw camctl::Error("no card given (--card CARD.json or --target IMAGE, see --help)");
    if (!o.card.empty() && !o.target.empty())
      throw camctl::Error("give either --card or --target, not both");
    if (o.out.empty()) throw camctl::Error("no output given (-o OUT.mp4, see --help)");

    // The card (or target) as camctl-ar reads it; its image must exist before any output is
    // made.
    camctl::common::PlanarTargetSettings targetSettings;
    targetSettings.maxSamples = o.targetSamples;
    const camctl::common::MarkerCard card =
        o.target.empty()
            ? camctl::common::MarkerCard::load(o.card)
            : camctl::common::PlanarTarget::load(o.target, o.targetWidth, targetSettings);
    std::error_code missing;
    if (!std::filesystem::is_regular_file(card.imagePath(), missing)) {
      throw camctl::Error(std::string("card '")
                              .append(o.card)
                              .append("': image '")
                              .append(card.imagePath())
                              .append("' does not exist"));
    }
    SampleVideoOutput output(o.out, o.width, o.height);  // unwritable: fail before any work
    const camctl::WhiteBalancePresets presets = camctl::WhiteBalancePresets::read(o.presets);
    const camctl::WhiteBalancePreset& daylight = presets.find(o.maker, o.model, "Daylight");
    ClipSettings clip;
    clip.frames = o.frames;
    clip.width = o.width;
    clip.height = o.height;
    clip.seed = o.seed;
    clip.whiteBalanceStart = presets.find(o.maker, o.model, "Cloudy").relativeTo(daylight);
    clip.whiteBalanceEnd = presets.find(o.maker, o.model, "Fluorescent").relativeTo(daylight);
    const ClipScript script(clip);
    const camctl::common::CameraIntrinsics intrinsics = script.intrinsics();

    CardScene scene(card, intrinsics, clip.illumination, o.supersample, o.seed);
    const camctl::CameraColorModel camera;
    const TruthCsv truth(card, intrinsics, clip.illumination);
    std::ostringstream description;
    description << o.frames << " frames " << o.width << "x" << o.height << ", seed " << o.seed
                << ", " << o.maker << " " << o.model << " Cloudy -> Fluorescent";
    truth.writeHeader(output.truth(), description.str());
    int markerFrames = 0, handFrames = 0, highlightFrames = 0;
    for (int i = 0; i < o.frames; ++i) {
      const FramePlan plan = script.frame(i);
      std::vector<float> linear = scene.render(plan.shutterPoses, plan.highlight);
      const HandShape hand(plan.hand);
      const std::vector<float> withoutHand = hand.active() ? linear : std::vector<float>();
      hand.paint(linear, o.width, o.height, clip.illumination);
      camctl::CameraColorModel::Image image =
          camera.renderImage(linear, o.width, o.height, plan.settings, o.seed * 7919u + i);
      const cv::Mat rgb(o.height, o.width, CV_8UC3, image.rgb.data());
      cv::Mat bgr;
      cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
      output.writeFrame(bgr);
      const FrameTruth frameTruth =
          truth.evaluate(plan, hand, hand.active() ? withoutHand : linear, linear);
      truth.writeRow(output.truth(), plan, frameTruth, SampleVideoOutput::kFps);
      markerFrames += frameTruth.markerVisible;
      handFrames += !frameTruth.occludedSamples.empty();
      highlightFrames += !frameTruth.highlightedSamples.empty();
    }
    output.commit();
    std::cout << output.videoPath().string() << ": " << o.frames << " frames " << o.width << "x"
              << o.height << " (marker visible in " << markerFrames << ", hand over samples in "
              << handFrames << ", highlight on samples in " << highlightFrames << ")\n"
              << output.truthPath().string() << ": ground truth\n";
    return 0;
  });
}
