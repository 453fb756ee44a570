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
#include "Correspondences.h"
#include "FrameWriter.h"
#include "camctl/Error.h"
#include "camctl/color/ColorField.h"
#include "camctl/color/ColorLut3d.h"
#include "camctl/color/CubeFile.h"
#include "osgCamCtl/ImageIO.h"

namespace fs = std::filesystem;
using namespace camctl::balance;

namespace {

// OSG's notices and OpenCV's info logs would bury the one-line error; their warnings and
// errors stay. The usual environment variables still override this.
void quietLibraries() {
  if (!std::getenv("OSG_NOTIFY_LEVEL")) osg::setNotifyLevel(osg::WARN);
  if (!std::getenv("OPENCV_LOG_LEVEL"))
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
}

int fail(std::string message, int status) {
  std::replace(message.begin(), message.end(), '\n', ' ');  // always exactly one line
  std::fprintf(stderr, "camctl-balance: %s\n", message.c_str());
  return status;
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

int run(const BalanceOptions& options) {
  const cv::Mat input = readImage(options.input, "input image", cv::IMREAD_COLOR);
  // Cheap checks first: an unwritable output is reported before the field is solved.
  checkOutputName(options.output);
  camctl::view::FrameWriter writer(options.output, {input.cols, input.rows}, 1);
  const bool wantLut = options.lutSize.has_value() || !options.cubeFile.empty();
  if (!options.cubeFile.empty()) checkCubeName(options.cubeFile);

  std::vector<camctl::ColorCorrespondence> correspondences;
  if (!options.pairsFile.empty()) {
    correspondences = readPairsFile(options.pairsFile);
  } else {
    const cv::Mat reference = readImage(options.referenceFile, "reference image", cv::IMREAD_COLOR);
    if (reference.size() != input.size()) {
      throw camctl::Error(std::string("reference image '") + options.referenceFile + "' is " +
                          std::to_string(reference.cols) + "x" + std::to_string(reference.rows) +
                          ", the input " + std::to_string(input.cols) + "x" +
                          std::to_string(input.rows) + " (they must show the same scene)");
    }
    cv::Mat mask;
    if (!options.maskFile.empty()) {
      mask = readImage(options.maskFile, "mask", cv::IMREAD_GRAYSCALE);
      if (mask.size() != input.size())
        throw camctl::Error(std::string("mask '") + options.maskFile +
                            "' is not of the input's size");
    }
    correspondences = sampleReference(input, reference, mask, options.samples);
  }

  const camctl::ColorField field(correspondences, camctl::ColorFieldSettings{options.kernel});
  std::optional<camctl::ColorLut3d> lut;
  if (wantLut) lut = camctl::ColorLut3d::bake(field, options.effectiveLutSize(), options.blend);

  const cv::Mat result =
      options.gpu ? balanceOnGpu(input, field, options.blend, options.lutSize)
                  : balanceOnCpu(input, field, options.blend, options.lutSize ? &*lut : nullptr);
  writer.write(0, *osgCamCtl::ImageIO::toImage(result));
  if (!options.cubeFile.empty()) {
    std::string title("camctl-balance ");
    title += fs::path(options.input).filename().string();
    camctl::writeCubeFile(options.cubeFile, *lut, title);
  }
  try {
    writer.commit();
  } catch (...) {
    std::error_code error;
    if (!options.cubeFile.empty()) fs::remove(options.cubeFile, error);  // all or nothing
    throw;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  quietLibraries();
  try {
    const BalanceOptions options = BalanceOptions::parse(argc, argv);
    if (options.help) {
      std::fputs(BalanceOptions::usage(), stdout);
      return 0;
    }
    return run(options);
  } catch (const camctl::Error& e) {
    return fail(e.what(), 2);  // bad input: the message names it
  } catch (const std::exception& e) {
    return fail(std::string("internal error: ") + e.what(), 1);
  }
}
