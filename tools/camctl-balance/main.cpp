// camctl-balance: color balancing of an image from sparse correspondences (see
// BalanceOptions::usage()).
#include <fcntl.h>
#include <unistd.h>

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <osg/Notify>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "BalanceOptions.h"
#include "Balancer.h"
#include "camctl/Error.h"
#include "camctl/color/AffineColorMap.h"
#include "camctl/color/ColorField.h"
#include "camctl/color/ColorLut3d.h"
#include "camctl/color/CubeFile.h"
#include "common/CorrespondenceFiles.h"
#include "common/FrameWriter.h"
#include "common/ImageIO.h"
#include "common/ProgressBar.h"
#include "common/RunTool.h"

namespace fs = std::filesystem;
using namespace camctl::balance;
using namespace camctl::common;

namespace {

// OSG's notices and OpenCV's info logs would bury the one-line error; their warnings and
// errors stay. The usual environment variables still override this.
void quietLibraries() {
  if (!std::getenv("OSG_NOTIFY_LEVEL")) osg::setNotifyLevel(osg::WARN);
  if (!std::getenv("OPENCV_LOG_LEVEL"))
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
}

[[noreturn]] void failOn(const std::string& what, const std::string& name, const std::string& why) {
  std::string message("cannot read ");
  message += what;
  message += " '";
  message += name;
  message += "': ";
  message += why;
  throw camctl::Error(message);
}

// libpng prints warnings such as "iCCP: known incorrect sRGB profile" (the skimage photos
// have one) straight to stderr, which would break the one-line error convention: stderr
// goes to /dev/null while OpenCV decodes. Errors are reported by us afterwards.
class QuietStderr {
 public:
  QuietStderr() : _saved(::dup(2)) {
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (_saved >= 0 && null >= 0) ::dup2(null, 2);
    if (null >= 0) ::close(null);
  }
  ~QuietStderr() {
    if (_saved < 0) return;
    ::dup2(_saved, 2);
    ::close(_saved);
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int _saved;
};

cv::Mat readImage(const std::string& name, const std::string& what, int flags) {
  std::error_code error;
  if (!fs::exists(name, error)) failOn(what, name, "no such file");
  if (!fs::is_regular_file(name, error)) failOn(what, name, "not a regular file");
  cv::Mat image;
  std::string decodeError;
  {
    const QuietStderr quiet;
    try {
      image = cv::imread(name, flags);
    } catch (const cv::Exception& e) {
      decodeError = e.what();
    }
  }
  if (!decodeError.empty()) failOn(what, name, decodeError);
  if (image.empty()) failOn(what, name, "not an image OpenCV can decode (or unreadable)");
  return image;
}

// The output must be one image: camctl-view's FrameWriter also knows patterns and videos.
void checkOutputName(const std::string& output) {
  std::string extension = fs::path(output).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (output.find('%') != std::string::npos || extension == ".mp4" || extension == ".avi") {
    std::string message("cannot write output '");
    message += output;
    message += "': the output must be one image (.png, .jpg, ...)";
    throw camctl::Error(message);
  }
}

// An unwritable .cube is reported before any work (writeCubeFile is atomic by itself).
void checkCubeName(const std::string& cube) {
  std::error_code error;
  const fs::path path(cube);
  const fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::string why;
  if (fs::is_directory(path, error))
    why = "is a directory";
  else if (!fs::is_directory(folder, error))
    why = std::string("folder '") + folder.string() + "' does not exist";
  if (!why.empty()) {
    std::string message("cannot write LUT '");
    message += cube;
    message += "': ";
    message += why;
    throw camctl::Error(message);
  }
}

std::string sizeText(const cv::Mat& image) {
  return std::to_string(image.cols).append("x").append(std::to_string(image.rows));
}

std::vector<camctl::ColorCorrespondence> readCorrespondences(const BalanceOptions& options,
                                                             const cv::Mat& input) {
  if (!options.colorsFile.empty()) return readColorsFile(options.colorsFile);
  if (options.usesPositions()) {
    const std::vector<PixelPair> pairs = readPixelPairsFile(options.pairsFile);
    const cv::Mat target = readImage(options.targetFile, "target image", cv::IMREAD_COLOR);
    return samplePixelPairs(input, target, pairs, options.window, options.pairsFile);
  }
  const cv::Mat reference = readImage(options.referenceFile, "reference image", cv::IMREAD_COLOR);
  if (reference.size() != input.size()) {
    std::string message("reference image '");
    message.append(options.referenceFile).append("' is ").append(sizeText(reference));
    message.append(", the source ").append(sizeText(input));
    message.append(" (they must show the same scene)");
    throw camctl::Error(message);
  }
  cv::Mat mask;
  if (!options.maskFile.empty()) {
    mask = readImage(options.maskFile, "mask", cv::IMREAD_GRAYSCALE);
    if (mask.size() != input.size())
      throw camctl::Error(
          std::string("mask '").append(options.maskFile).append("' is not of the source's size"));
  }
  return sampleReference(input, reference, mask, options.samples);
}

int run(const BalanceOptions& options) {
  const cv::Mat input = readImage(options.input, "source image", cv::IMREAD_COLOR);
  // Cheap checks first: an unwritable output is reported before the field is solved.
  checkOutputName(options.output);
  camctl::view::FrameWriter writer(options.output, {input.cols, input.rows}, 1);
  for (const std::string& file : {options.input, options.targetFile, options.pairsFile,
                                  options.colorsFile, options.referenceFile, options.maskFile})
    writer.refuseInput(file);
  if (!options.lutFile.empty()) checkCubeName(options.lutFile);

  // Stages on a terminal: a 10⁶-line CSV takes a while to read, merge and solve.
  camctl::common::ProgressBar progress;
  progress.update("reading", 0.0f);
  const std::vector<camctl::ColorCorrespondence> correspondences =
      readCorrespondences(options, input);
  progress.update("reading", 1.0f);
  progress.update("solving", 0.0f);

  // The LUT of --lut / --apply-lut: least-squares nodes (ColorLut3d::fit), the more
  // accurate table for the same size (ffmpeg's tetrahedral lut3d interpolates it as we do).
  std::optional<camctl::ColorLut3d> lut;
  cv::Mat result;
  if (options.affine) {
    // Appendix A: at least 4 correspondences whose sources are not coplanar.
    camctl::AffineColorMap map;
    try {
      map = camctl::AffineColorMap::fit(correspondences);
    } catch (const camctl::Error& error) {
      throw camctl::Error(std::string("--kernel affine: ").append(error.what()));
    }
    if (options.wantsLut())
      lut = camctl::ColorLut3d::fit(blendedTransform(map, options.blend), options.lutSize);
    result = balanceOnCpu(input, map, options.blend, options.applyLut ? &*lut : nullptr);
  } else {
    camctl::ColorFieldSettings settings;
    settings.kernel = options.kernel;
    settings.clusterRadius = options.clusterRadius;
    const camctl::ColorField field(correspondences, settings);
    progress.update("solving", 1.0f);
    progress.finish();
    if (field.clusterRadius() > settings.clusterRadius)  // ColorFieldSettings::maxReferences
      std::fprintf(stderr,
                   "camctl-balance: %zu correspondences merged into %zu references (cluster "
                   "radius %g DE instead of %g; at most %zu references are solved)\n",
                   correspondences.size(), field.references().size(), field.clusterRadius(),
                   settings.clusterRadius, settings.maxReferences);
    if (options.wantsLut()) lut = camctl::ColorLut3d::fit(field, options.lutSize, options.blend);
    result =
        options.gpu
            ? balanceOnGpu(input, field, options.blend,
                           options.applyLut ? std::optional<int>(options.lutSize) : std::nullopt)
            : balanceOnCpu(input, field, options.blend, options.applyLut ? &*lut : nullptr);
  }
  progress.clear();
  writer.write(0, *osgCamCtl::ImageIO::toImage(result));
  if (!options.lutFile.empty()) {
    std::string title("camctl-balance ");
    title += fs::path(options.input).filename().string();
    camctl::writeCubeFile(options.lutFile, *lut, title);
  }
  try {
    writer.commit();
  } catch (...) {
    std::error_code error;
    if (!options.lutFile.empty()) fs::remove(options.lutFile, error);  // all or nothing
    throw;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  quietLibraries();
  return camctl::cli::runTool("camctl-balance", [&] {
    const BalanceOptions options = BalanceOptions::parse(argc, argv);
    if (options.help) {
      std::fputs(BalanceOptions::usage().c_str(), stdout);
      return 0;
    }
    return run(options);
  });
}
