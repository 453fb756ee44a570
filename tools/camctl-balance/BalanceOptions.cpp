#include "BalanceOptions.h"

#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>

#include "camctl/Error.h"
#include "camctl/color/ColorLut3d.h"

namespace camctl::balance {

namespace {

std::string quoted(std::string_view text) {
  std::string result("'");
  result += text;
  result += '\'';
  return result;
}

[[noreturn]] void fail(std::string_view option, std::string_view text, std::string_view why) {
  std::string message("option ");
  message += quoted(option);
  message += ": bad value ";
  message += quoted(text);
  message += " (";
  message += why;
  message += ')';
  throw camctl::Error(message);
}

// The whole text must be the number: no locale, no blanks, no trailing characters.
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

BalanceOptions BalanceOptions::parse(int argc, const char* const* argv) {
  BalanceOptions options;
  std::optional<double> epsilon;
  std::string kernelName = "shepard";
  bool samplesGiven = false;
  bool optionsEnded = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (optionsEnded || arg.size() < 2 || arg[0] != '-') {
      if (!options.input.empty()) {
        std::string message("more than one input image (");
        message += quoted(options.input);
        message += " and ";
        message += quoted(arg);
        message += "); camctl-balance balances one image";
        throw camctl::Error(message);
      }
      options.input = arg;
      continue;
    }
    if (arg == "--") {
      optionsEnded = true;
      continue;
    }
    // Both "--blend 0.5" and "--blend=0.5".
    std::string_view name = arg;
    std::optional<std::string_view> inlineValue;
    if (const auto equals = arg.find('='); equals != std::string_view::npos) {
      name = arg.substr(0, equals);
      inlineValue = arg.substr(equals + 1);
    }
    auto value = [&]() -> std::string_view {
      if (inlineValue) return *inlineValue;
      // "--pairs -o x.png" is a forgotten value, not a file called "-o".
      const std::string_view next = i + 1 < argc ? argv[i + 1] : "";
      if (i + 1 >= argc || next.starts_with("--") || next == "-o" || next == "-h") {
        std::string message("option ");
        message += quoted(name);
        message += " needs a value";
        throw camctl::Error(message);
      }
      return argv[++i];
    };
    auto fileName = [&]() -> std::string {
      const std::string_view text = value();
      if (text.empty()) fail(name, text, "needs a file name");
      return std::string(text);
    };
    auto flag = [&]() {
      if (inlineValue) {
        std::string message("option ");
        message += quoted(name);
        message += " takes no value";
        throw camctl::Error(message);
      }
      return true;
    };
    if (name == "-o" || name == "--output") {
      options.output = fileName();
    } else if (name == "--pairs") {
      options.pairsFile = fileName();
    } else if (name == "--reference") {
      options.referenceFile = fileName();
    } else if (name == "--mask") {
      options.maskFile = fileName();
    } else if (name == "--samples") {
      const std::string_view text = value();
      long long samples = 0;
      if (!parseInt(text, samples) || samples < 1 || samples > kMaxSamples)
        fail(name, text, std::string("expected a whole number 1..") + std::to_string(kMaxSamples));
      options.samples = static_cast<int>(samples);
      samplesGiven = true;
    } else if (name == "--kernel") {
      const std::string_view text = value();
      if (text != "shepard" && text != "gaussian" && text != "invquadric")
        fail(name, text, "expected shepard, gaussian or invquadric");
      kernelName = text;
    } else if (name == "--epsilon") {
      const std::string_view text = value();
      double e = 0.0;
      if (!parseDouble(text, e) || !(e > 0.0)) fail(name, text, "expected a finite number > 0");
      epsilon = e;
    } else if (name == "--blend") {
      const std::string_view text = value();
      double b = 0.0;
      if (!parseDouble(text, b) || b < 0.0 || b > 1.0)
        fail(name, text, "expected a number in [0, 1]");
      options.blend = b;
    } else if (name == "--gpu") {
      options.gpu = flag();
    } else if (name == "--lut") {
      const std::string_view text = value();
      long long size = 0;
      if (!parseInt(text, size) || size < camctl::ColorLut3d::kMinimumSize ||
          size > camctl::ColorLut3d::kMaximumSize)
        fail(name, text, "expected a whole number of nodes per axis, 2..256 (e.g. 33)");
      options.lutSize = static_cast<int>(size);
    } else if (name == "--cube") {
      options.cubeFile = fileName();
    } else if (name == "--help" || name == "-h") {
      options.help = flag();
    } else {
      std::string message("unknown option ");
      message += quoted(arg);
      message += " (see --help)";
      throw camctl::Error(message);
    }
  }
  if (options.help) return options;

  const camctl::RbfKernel::Shape shape = camctl::RbfKernel::parseShape(kernelName);
  options.kernel =
      epsilon ? camctl::RbfKernel(shape, *epsilon) : camctl::RbfKernel::withDefaultEpsilon(shape);

  if (options.input.empty())
    throw camctl::Error(
        "no input image given (usage: camctl-balance IN.png -o OUT.png "
        "--pairs PAIRS.csv | --reference REF.png; see --help)");
  if (options.output.empty()) throw camctl::Error("no output image given (option '-o OUT.png')");
  if (options.pairsFile.empty() == options.referenceFile.empty())
    throw camctl::Error("give exactly one of '--pairs PAIRS.csv' and '--reference REF.png'");
  if (!options.maskFile.empty() && options.referenceFile.empty())
    throw camctl::Error("option '--mask' needs '--reference'");
  if (samplesGiven && options.referenceFile.empty())
    throw camctl::Error("option '--samples' needs '--reference'");
  return options;
}

const char* BalanceOptions::usage() {
  return R"(usage: camctl-balance IN.png -o OUT.png (--pairs PAIRS.csv | --reference REF.png [--mask MASK.png]) [options]
Balances the colors of an image toward sparse color references with the normalized-RBF
vector field of thesis ch. 5 (CIE Lab, eqs. 2-8).

correspondences (one of):
  --pairs PAIRS.csv   lines "sr,sg,sb,tr,tg,tb": a source sRGB color (0-255) and the
                      color it should become; an optional header line, '#' comments and
                      blank lines are skipped
  --reference REF.png an image of the same size and scene with the wanted colors: the
                      source colors of IN are grouped (16 levels per channel) and each
                      group's mean maps to the mean of the same pixels in REF
  --mask MASK.png     only with --reference: sample only where MASK is not black
  --samples K         only with --reference: use the K largest groups (default 64, 1..4096)
field:
  --kernel NAME       shepard (default), gaussian or invquadric (ch. 5 eqs. 9-11)
  --epsilon E         the kernel's shape parameter (default: its optimum of ch. 5 Table 1)
  --blend B           move colors by B times the field's vector, 0..1 (default 1)
evaluation:
  --gpu               render through osgCamCtl::ColorBalancePass (headless EGL) instead of
                      evaluating the field on the CPU
  --lut N             evaluate through the field baked into an N^3 3D LUT (2..256)
  --cube OUT.cube     write that LUT (N^3, 33^3 without --lut) as an Adobe .cube file
                      (ffmpeg lut3d, OpenColorIO, editors)

Output appears only when everything succeeded. Exit status: 0 success, 2 bad input.
)";
}

}  // namespace camctl::balance
