#include "ar_app/ArCommandLine.h"

#include <functional>
#include <string>
#include <string_view>

#include "camctl/Error.h"
#include "common/CliApp.h"
#include "common/ValueParsers.h"

namespace camctl::ar {

namespace {

constexpr const char* kDescription =
    "camctl-ar: composite a rendered object into a video at a tracked marker card, "
    "color-balanced\nto the video's camera (thesis ch. 5 §5). Needs --video, --card (or --target "
    "and --target-width), --model and -o.";
constexpr const char* kFooter =
    "Bad input prints one line and exits with status 2; Ctrl-C finalizes the frames written so "
    "far.";

void addInputs(CLI::App& app, ArOptions& o) {
  app.add_option("--video", o.video,
                 "input video (anything FFmpeg decodes; its timestamps and audio are kept)")
      ->type_name("IN");
  app.add_option("--card", o.card,
                 "the marker card (media/marker/card.json): tags, size, color samples")
      ->type_name("CARD.json");
  app.add_option("--target", o.target,
                 "instead of the card: any textured planar surface (a book cover, a poster) by "
                 "its digital image, tracked by its features; the color references come from "
                 "the image (sRGB)")
      ->type_name("IMAGE");
  cli::CliApp::addValue(
      app, "--target-width",
      [&o](const std::string& option, const std::string& text) {
        o.targetWidth = cli::parseNumber(option, text);
        if (!(o.targetWidth > 0.0 && o.targetWidth < 10.0))
          cli::badValue(option, text, "expected the target's width in metres, > 0 and < 10");
      },
      "the target's printed width, metres (its height follows from the image's aspect)")
      ->type_name("METRES");
  cli::CliApp::addValue(app, "--samples", cli::CliApp::integer(o.targetSamples, 4, 5000),
                        "--target: at most N color sampling positions, chosen on an equidistant "
                        "grid where the image is flat (default 200)")
      ->type_name("N");
  cli::CliApp::addValue(
      app, "--features",
      [&o](const std::string& option, const std::string& text) {
        o.akaze = cli::parseChoice(option, text, {"orb", "akaze"}) == "akaze";
      },
      "--target: the image features matched to the frames (default orb)")
      ->type_name("orb|akaze");
  app.add_option("--model", o.model,
                 "the object (anything osgDB reads: .osgt, .osgb, .obj, .3ds, ...)")
      ->type_name("MODEL");
  cli::CliApp::addValue(
      app, "--model-scale",
      [&o](const std::string& option, const std::string& text) {
        o.modelScale = cli::parseNumber(option, text);
        if (!(o.modelScale > 0.0)) cli::badValue(option, text, "expected a number > 0");
      },
      "model units to metres (default 1)")
      ->type_name("S");
  cli::CliApp::addValue(
      app, "--model-offset",
      [&o](const std::string& option, const std::string& text) {
        const auto xyz = cli::parseNumbers<3>(option, text);
        o.modelOffset = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
      },
      "where the model's origin sits in the card frame, metres (origin at the card's centre, "
      "+x right, +y up, +z out of the card; default 0,0,0)")
      ->type_name("x,y,z");
  app.add_option("--intrinsics", o.intrinsics,
                 "OpenCV YAML/XML with camera_matrix (image_width/height to rescale)")
      ->type_name("FILE");
  cli::CliApp::addValue(
      app, "--fov",
      [&o](const std::string& option, const std::string& text) {
        const double fov = cli::parseNumber(option, text);
        if (!(fov > 0.0 && fov < 180.0))
          cli::badValue(option, text, "expected degrees in (0, 180)");
        o.fov = fov;
      },
      "vertical field of view instead (default 60, principal point centred)")
      ->type_name("DEG");
}

void addVideoEncoding(CLI::App& app, ArOptions& o) {
  cli::CliApp::addValue(
      app, "--codec",
      [&o](const std::string& option, const std::string& text) {
        o.codec = std::string(cli::parseChoice(option, text, {"h264", "mpeg4"}));
      },
      "h264: H.264 through libx264, yuv420p (default); mpeg4: MPEG-4 part 2 for old players")
      ->type_name("CODEC");
  cli::CliApp::addValue(app, "--crf", cli::CliApp::integer(o.crf, 0, 51),
                        "h264: x264's constant rate factor, lower is better (default 20)")
      ->type_name("N");
  cli::CliApp::addValue(
      app, "--preset",
      [&o](const std::string& option, const std::string& text) {
        o.preset = std::string(cli::parseChoice(
            option, text, {"ultrafast", "superfast", "veryfast", "faster", "fast", "medium"}));
      },
      "h264: x264's speed preset (default ultrafast: real time at 1080p on 2 cores; "
      "superfast, veryfast, ...: smaller files, more CPU)")
      ->type_name("P");
  app.add_flag_callback(
      "--no-audio", [&o] { o.audio = false; },
      "drop the input's audio (by default copied unchanged; a container that cannot hold "
      "its codec, e.g. PCM in .mp4, is an error: write .mkv, or use this)");
}

void addOutputs(CLI::App& app, ArOptions& o) {
  app.add_option("-o,--output", o.output,
                 "output video (.mp4, .mkv or .avi); written to a temporary name and renamed "
                 "when complete")
      ->type_name("OUT");
  addVideoEncoding(app, o);
  cli::CliApp::addValue(
      app, "--balance",
      [&o](const std::string& option, const std::string& text) {
        const std::string_view mode = cli::parseChoice(option, text, {"rbf", "affine", "none"});
        o.balance = mode == "rbf"      ? BalanceMode::Rbf
                    : mode == "affine" ? BalanceMode::Affine
                                       : BalanceMode::None;
      },
      "rbf: normalized-RBF field through ColorBalancePass (default); affine: the affine "
      "baseline (App. A); none: unbalanced")
      ->type_name("MODE");
  app.add_flag("--side-by-side", o.sideBySide,
               "output a 2x2 grid of input | none / affine | rbf (each half size: the input's "
               "size and aspect)");
  app.add_option("--diagnostics", o.diagnostics,
                 "per frame: detection, references, inliers, outliers, comebacks, stage ms")
      ->type_name("CSV");
  cli::CliApp::addValue(app, "--frames", cli::CliApp::integer(o.maxFrames, 1, 10000000),
                        "process at most N frames")
      ->type_name("N");
  app.add_flag_callback(
      "--no-progress", [&o] { o.progress = false; }, "no progress bar");
}

void addTuning(CLI::App& app, ArOptions& o) {
  cli::CliApp::addValue(app, "--render-size", cli::CliApp::integer(o.renderSize, 16, 4096),
                        "object render window, pixels (default 256; larger objects are rendered at "
                        "reduced resolution and scaled up)")
      ->type_name("N");
  cli::CliApp::addValue(
      app, "--lut-size",
      [&o](const std::string& option, const std::string& text) {
        o.lutSize = static_cast<int>(cli::parseInteger(option, text, 0, 129));
        if (o.lutSize == 1) throw Error("--lut-size: 0 (per-pixel field) or 2 ... 129, not 1");
      },
      "rbf: bake the field into an N³ LUT per frame and look it up per pixel (default 17); 0: "
      "evaluate the field per pixel over every reference")
      ->type_name("N");
  cli::CliApp::addValue(
      app, "--decimate",
      [&o](const std::string& option, const std::string& text) {
        o.decimate = cli::parseNumber(option, text, 0.0, 8.0);
        if (o.decimate > 0.0 && o.decimate < 1.0)
          throw Error("--decimate: 0 (from the frame width) or 1 ... 8, not " + text);
      },
      "AprilTag quad decimation (default 0: the frame width / 640, i.e. 2 at 720p, 3 at 1080p; "
      "1 = full resolution)")
      ->type_name("D");
  cli::CliApp::addValue(app, "--hold-frames", cli::CliApp::integer(o.holdFrames, 0, 1000),
                        "tracking loss: hold the last pose N frames, then hide (default 5)")
      ->type_name("N");
  cli::CliApp::addValue(app, "--threads", cli::CliApp::integer(o.threads, 1, 64),
                        "detector threads (default 2)")
      ->type_name("N");
  cli::CliApp::addValue(app, "--ransac-threshold",
                        cli::CliApp::number(o.ransacThreshold, 0.5, 100.0),
                        "outlier threshold of the affine RANSAC, ΔE76 (default 10)")
      ->type_name("DE");
  cli::CliApp::addValue(
      app, "--ransac-adaptive", cli::CliApp::number(o.ransacAdaptive, 0.0, 100.0),
      "extension: lower the threshold to K robust standard deviations of the frame's "
      "residuals (at least 3 ΔE; default 3; 0: the fixed threshold)")
      ->type_name("K");
  cli::CliApp::addValue(
      app, "--anchor-smoothing", cli::CliApp::number(o.anchorSmoothing, 0.0, 1.0),
      "extension: also reject samples drifting from their anchor color (the color "
      "when first trusted, carried by the RANSAC model, pulled toward the sample by A "
      "per trusted frame; default 0.3; 0: off)")
      ->type_name("A");
  cli::CliApp::addValue(app, "--outlier-hysteresis",
                        cli::CliApp::number(o.outlierHysteresis, 0.0, 1.0),
                        "extension: an outlier stays one while its residual exceeds H times the "
                        "threshold (default 0.5; 0: off)")
      ->type_name("H");
}

}  // namespace

std::optional<ArOptions> parseCommandLine(int argc, const char* const* argv) {
  ArOptions options;
  camctl::cli::CliApp app("camctl-ar", kDescription);
  app.footer(kFooter);
  addInputs(app, options);
  addOutputs(app, options);
  addTuning(app, options);
  if (!app.parseOrPrintHelp(argc, argv)) return std::nullopt;
  if (options.video.empty()) throw Error("missing --video IN (see --help)");
  if (options.card.empty() && options.target.empty())
    throw Error("missing --card CARD.json or --target IMAGE (see --help)");
  if (!options.card.empty() && !options.target.empty())
    throw Error("give either --card or --target, not both");
  if (options.target.empty() && (options.targetWidth > 0.0 || options.akaze))
    throw Error("--target-width and --features need --target IMAGE");
  if (!options.target.empty() && options.targetWidth <= 0.0)
    throw Error("--target needs --target-width METRES (the target's printed width)");
  if (options.model.empty()) throw Error("missing --model MODEL (see --help)");
  if (options.output.empty()) throw Error("missing -o OUT (see --help)");
  if (!options.intrinsics.empty() && options.fov)
    throw Error("give either --intrinsics or --fov, not both");
  return options;
}

}  // namespace camctl::ar
