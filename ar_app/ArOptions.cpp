#include "ArOptions.h"

#include "CommandLine.h"
#include "camctl/Error.h"

namespace camctl::ar {

const char* balanceName(BalanceMode mode) {
  switch (mode) {
    case BalanceMode::Rbf:
      return "rbf";
    case BalanceMode::Affine:
      return "affine";
    case BalanceMode::None:
      return "none";
  }
  return "?";
}

const char* ArOptions::usage() {
  return R"(camctl-ar: composite a rendered object into a video at a tracked marker card, color-balanced
to the video's camera (thesis ch. 5 §5).

usage: camctl-ar --video IN --card CARD.json --model MODEL -o OUT.mp4
                 [--model-scale S] [--model-offset x,y,z] [--intrinsics FILE | --fov DEG]
                 [--balance rbf|affine|none] [--side-by-side] [--diagnostics CSV]

  --video IN            input video (anything OpenCV/FFmpeg decodes)
  --card CARD.json      the marker card (media/marker/card.json): tags, size, color samples
  --model MODEL         the object (anything osgDB reads: .osgt, .osgb, .obj, .3ds, ...)
  --model-scale S       model units to metres (default 1)
  --model-offset x,y,z  where the model's origin sits in the card frame, metres (origin at the
                        card's centre, +x right, +y up, +z out of the card; default 0,0,0)
  --intrinsics FILE     OpenCV YAML/XML with camera_matrix (image_width/height to rescale)
  --fov DEG             vertical field of view instead (default 60, principal point centred)
  -o, --output OUT      output video (.mp4 or .avi, MPEG-4); written to a temporary name and
                        renamed when complete
  --balance MODE        rbf: normalized-RBF field through ColorBalancePass (default);
                        affine: the affine baseline (App. A); none: unbalanced
  --side-by-side        output none | affine | rbf next to each other (each half size)
  --diagnostics CSV     per frame: detection, references, inliers, outliers, comebacks, stage ms
  --frames N            process at most N frames
  --render-size N       object render window, pixels (default 256; larger objects are
                        rendered at reduced resolution and scaled up)
  --lut-size N          rbf: bake the field into an N³ LUT per frame and look it up per pixel
                        (default 17); 0: evaluate the field per pixel over every reference
  --decimate D          AprilTag quad decimation (default 2; 1 = full resolution)
  --hold-frames N       tracking loss: hold the last pose N frames, then hide (default 5)
  --threads N           detector threads (default 2)
  --ransac-threshold DE outlier threshold of the affine RANSAC, ΔE76 (default 10)
  --ransac-adaptive K   extension: lower the threshold to K robust standard deviations of the
                        frame's residuals (at least 3 ΔE; default 3; 0: the fixed threshold)
  --anchor-smoothing A  extension: also reject samples drifting from their anchor color (the
                        color when first trusted, carried by the RANSAC model, pulled toward
                        the sample by A per trusted frame; default 0.3; 0: off)
  --outlier-hysteresis H  extension: an outlier stays one while its residual exceeds H times
                        the threshold (default 0.5; 0: off)
  --no-progress         no progress bar
  -h, --help            this text

Bad input prints one line and exits with status 2; Ctrl-C finalizes the frames written so far.
)";
}

ArOptions ArOptions::parse(int argc, const char* const* argv) {
  ArOptions options;
  cli::CommandLine line(argc, argv);
  while (line.next()) {
    if (line.positional()) {
      throw Error(std::string("unexpected argument '")
                      .append(line.argument())
                      .append("' (inputs are given with --video, --card and --model; see --help)"));
    } else if (line.is("-h") || line.is("--help")) {
      options.help = line.flag();
    } else if (line.is("--video")) {
      options.video = line.text();
    } else if (line.is("--card")) {
      options.card = line.text();
    } else if (line.is("--model")) {
      options.model = line.text();
    } else if (line.is("--model-scale")) {
      const std::string_view text = line.value();
      options.modelScale = cli::parseNumber(line.name(), text);
      if (!(options.modelScale > 0.0)) cli::badValue(line.name(), text, "expected a number > 0");
    } else if (line.is("--model-offset")) {
      const auto xyz = cli::parseNumbers<3>(line.name(), line.value());
      options.modelOffset = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
    } else if (line.is("--intrinsics")) {
      options.intrinsics = line.text();
    } else if (line.is("--fov")) {
      const std::string_view text = line.value();
      const double fov = cli::parseNumber(line.name(), text);
      if (!(fov > 0.0 && fov < 180.0))
        cli::badValue(line.name(), text, "expected degrees in (0, 180)");
      options.fov = fov;
    } else if (line.is("-o") || line.is("--output")) {
      options.output = line.text();
    } else if (line.is("--balance")) {
      const std::string_view mode =
          cli::parseChoice(line.name(), line.value(), {"rbf", "affine", "none"});
      options.balance = mode == "rbf"      ? BalanceMode::Rbf
                        : mode == "affine" ? BalanceMode::Affine
                                           : BalanceMode::None;
    } else if (line.is("--side-by-side")) {
      options.sideBySide = line.flag();
    } else if (line.is("--diagnostics")) {
      options.diagnostics = line.text();
    } else if (line.is("--frames")) {
      options.maxFrames =
          static_cast<int>(cli::parseInteger(line.name(), line.value(), 1, 10000000));
    } else if (line.is("--render-size")) {
      options.renderSize = static_cast<int>(cli::parseInteger(line.name(), line.value(), 16, 4096));
    } else if (line.is("--lut-size")) {
      options.lutSize = static_cast<int>(cli::parseInteger(line.name(), line.value(), 0, 129));
      if (options.lutSize == 1) throw Error("--lut-size: 0 (per-pixel field) or 2 ... 129, not 1");
    } else if (line.is("--decimate")) {
      options.decimate = cli::parseNumber(line.name(), line.value(), 1.0, 8.0);
    } else if (line.is("--hold-frames")) {
      options.holdFrames = static_cast<int>(cli::parseInteger(line.name(), line.value(), 0, 1000));
    } else if (line.is("--threads")) {
      options.threads = static_cast<int>(cli::parseInteger(line.name(), line.value(), 1, 64));
    } else if (line.is("--ransac-threshold")) {
      options.ransacThreshold = cli::parseNumber(line.name(), line.value(), 0.5, 100.0);
    } else if (line.is("--ransac-adaptive")) {
      options.ransacAdaptive = cli::parseNumber(line.name(), line.value(), 0.0, 100.0);
    } else if (line.is("--anchor-smoothing")) {
      options.anchorSmoothing = cli::parseNumber(line.name(), line.value(), 0.0, 1.0);
    } else if (line.is("--outlier-hysteresis")) {
      options.outlierHysteresis = cli::parseNumber(line.name(), line.value(), 0.0, 1.0);
    } else if (line.is("--no-progress")) {
      options.progress = !line.flag();
    } else {
      line.unknown();
    }
  }
  if (options.help) return options;
  if (options.video.empty()) throw Error("missing --video IN (see --help)");
  if (options.card.empty()) throw Error("missing --card CARD.json (see --help)");
  if (options.model.empty()) throw Error("missing --model MODEL (see --help)");
  if (options.output.empty()) throw Error("missing -o OUT (see --help)");
  if (!options.intrinsics.empty() && options.fov)
    throw Error("give either --intrinsics or --fov, not both");
  return options;
}

}  // namespace camctl::ar
