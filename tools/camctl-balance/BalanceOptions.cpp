#include "BalanceOptions.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <string_view>

#include "common/CommandLine.h"
#include "camctl/Error.h"
#include "camctl/color/ColorLut3d.h"

namespace camctl::balance {

namespace {

bool endsWithCube(std::string_view name) {
  if (name.size() <= 5) return false;
  std::string extension(name.substr(name.size() - 5));
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".cube";
}

}  // namespace

BalanceOptions BalanceOptions::parse(int argc, const char* const* argv) {
  BalanceOptions options;
  std::optional<double> epsilon;
  std::string kernelName = "shepard";
  bool samplesGiven = false, windowGiven = false, clusterGiven = false, lutSizeGiven = false;
  cli::CommandLine line(argc, argv);
  while (line.next()) {
    if (line.positional()) {
      if (!options.input.empty()) {
        std::string message("more than one source image ('");
        message.append(options.input).append("' and '").append(line.argument());
        message.append("'); camctl-balance balances one image");
        throw camctl::Error(message);
      }
      options.input = line.argument();
    } else if (line.is("-o") || line.is("--output")) {
      options.output = line.text();
    } else if (line.is("--target")) {
      options.targetFile = line.text();
    } else if (line.is("--pairs")) {
      options.pairsFile = line.text();
    } else if (line.is("--colors")) {
      options.colorsFile = line.text();
    } else if (line.is("--reference")) {
      options.referenceFile = line.text();
    } else if (line.is("--mask")) {
      options.maskFile = line.text();
    } else if (line.is("--samples")) {
      options.samples =
          static_cast<int>(cli::parseInteger(line.name(), line.value(), 1, kMaxSamples));
      samplesGiven = true;
    } else if (line.is("--window")) {
      const std::string_view text = line.value();
      const long long window = cli::parseInteger(line.name(), text, 1, kMaxWindow);
      if (window % 2 == 0)
        cli::badValue(line.name(), text, "expected an odd number of pixels, 1..99 (e.g. 7)");
      options.window = static_cast<int>(window);
      windowGiven = true;
    } else if (line.is("--kernel")) {
      kernelName = cli::parseChoice(line.name(), line.value(),
                                    {"shepard", "gaussian", "invquadric", "affine"});
    } else if (line.is("--epsilon")) {
      const std::string_view text = line.value();
      const double e = cli::parseNumber(line.name(), text);
      if (!(e > 0.0)) cli::badValue(line.name(), text, "expected a finite number > 0");
      epsilon = e;
    } else if (line.is("--cluster")) {
      options.clusterRadius = cli::parseNumber(line.name(), line.value(), 0.0, 100.0);
      clusterGiven = true;
    } else if (line.is("--blend")) {
      options.blend = cli::parseNumber(line.name(), line.value(), 0.0, 1.0);
    } else if (line.is("--gpu")) {
      options.gpu = line.flag();
    } else if (line.is("--lut") || line.is("--cube")) {
      const std::string name = line.text();
      if (!endsWithCube(name))
        cli::badValue(line.name(), name,
                      "expected the name of the .cube file to write, e.g. look.cube (the LUT "
                      "size is '--lut-size N')");
      options.lutFile = name;
    } else if (line.is("--lut-size")) {
      options.lutSize = static_cast<int>(cli::parseInteger(line.name(), line.value(),
                                                           camctl::ColorLut3d::kMinimumSize,
                                                           camctl::ColorLut3d::kMaximumSize));
      lutSizeGiven = true;
    } else if (line.is("--apply-lut")) {
      options.applyLut = line.flag();
    } else if (line.is("--help") || line.is("-h")) {
      options.help = line.flag();
    } else {
      line.unknown();
    }
  }
  if (options.help) return options;

  if (kernelName == "affine") {
    options.affine = true;
    if (epsilon)
      throw camctl::Error("option '--epsilon' applies to the RBF kernels, not to affine");
    if (clusterGiven)
      throw camctl::Error("option '--cluster' applies to the RBF kernels, not to affine");
    if (options.gpu)
      throw camctl::Error(
          "option '--gpu' needs an RBF kernel (ColorBalancePass evaluates the RBF field)");
  } else {
    const camctl::RbfKernel::Shape shape = camctl::RbfKernel::parseShape(kernelName);
    options.kernel =
        epsilon ? camctl::RbfKernel(shape, *epsilon) : camctl::RbfKernel::withDefaultEpsilon(shape);
  }

  if (options.input.empty())
    throw camctl::Error(
        "no source image given (usage: camctl-balance SOURCE -o OUT (--target TARGET --pairs "
        "PAIRS.csv | --colors COLORS.csv); see --help)");
  if (options.output.empty()) throw camctl::Error("no output image given (option '-o OUT.png')");
  if (!options.pairsFile.empty() && options.targetFile.empty())
    throw camctl::Error(
        "option '--pairs' (pixel positions) needs '--target TARGET'; explicit color pairs go in "
        "'--colors COLORS.csv'");
  if (!options.targetFile.empty() && options.pairsFile.empty())
    throw camctl::Error("option '--target' needs '--pairs PAIRS.csv' (the pixel positions)");
  const int sources = static_cast<int>(!options.pairsFile.empty()) +
                      static_cast<int>(!options.colorsFile.empty()) +
                      static_cast<int>(!options.referenceFile.empty());
  if (sources != 1)
    throw camctl::Error(
        "give exactly one of '--target TARGET --pairs PAIRS.csv', '--colors COLORS.csv' and "
        "'--reference REF'");
  if (!options.maskFile.empty() && options.referenceFile.empty())
    throw camctl::Error("option '--mask' needs '--reference'");
  if (samplesGiven && options.referenceFile.empty())
    throw camctl::Error("option '--samples' needs '--reference'");
  if (windowGiven && options.pairsFile.empty())
    throw camctl::Error("option '--window' needs '--target TARGET --pairs PAIRS.csv'");
  if (lutSizeGiven && !options.wantsLut())
    throw camctl::Error("option '--lut-size' needs '--lut OUT.cube' or '--apply-lut'");
  return options;
}

const char* BalanceOptions::usage() {
  return R"(usage: camctl-balance SOURCE -o OUT (--target TARGET --pairs PAIRS.csv | --colors COLORS.csv
                      | --reference REF [--mask MASK] [--samples K])
                      [--kernel shepard|gaussian|invquadric|affine] [--epsilon E] [--cluster R]
                      [--blend B] [--window 7] [--lut OUT.cube] [--lut-size N] [--apply-lut] [--gpu]
Balances the colors of an image toward sparse color correspondences with the normalized-RBF
vector field of thesis ch. 5 (CIE Lab, eqs. 2-8), or the affine regression of Appendix A.

correspondences (one of):
  --target TARGET --pairs PAIRS.csv
                      lines "sx,sy,tx,ty": a pixel of SOURCE (column, row from the top-left,
                      0-based) and the pixel of TARGET that shows the same surface; each color is
                      the mean of the --window neighbourhood around it (clipped at the border)
  --window W          side of that neighbourhood in pixels, odd, 1..99 (default 7)
  --colors COLORS.csv lines "sr,sg,sb,tr,tg,tb" (sRGB 0-255, the default) or, after the header
                      "sL,sa,sb,tL,ta,tb", CIE Lab (D65; L 0..100, a and b -128..128): a source
                      color and the color it should become
  --reference REF     an image of the same size and scene with the wanted colors: the colors of
                      SOURCE are grouped (16 levels per channel) and each group's mean maps to the
                      mean of the same pixels in REF
  --mask MASK         only with --reference: sample only where MASK is not black
  --samples K         only with --reference: the K largest groups (default 64, 1..4096)
  In the CSV files a header line, '#' comments and blank lines are skipped. A line repeated
  exactly, or a source given two different targets, is an error.
method:
  --kernel NAME       shepard (default), gaussian, invquadric (ch. 5 eqs. 9-11) or affine
                      (Appendix A; needs 4 correspondences whose sources are not coplanar)
  --epsilon E         the kernel's shape parameter (default: its optimum of ch. 5 Table 1)
  --cluster R         merge sources within R (DE76) before solving, 0..100 (default 1; 0: off);
                      near-identical sources with different targets get their mean target
  --blend B           move colors by B times the field's vector, 0..1 (default 1)
output:
  --lut OUT.cube      also write the transform as an N^3 3D LUT, an Adobe .cube file (sRGB in,
                      sRGB out; least-squares nodes for tetrahedral interpolation, which is
                      ffmpeg lut3d's default interp, so it reproduces camctl exactly; also for
                      OpenColorIO and editors); --cube is an alias
  --lut-size N        nodes per axis of that LUT, 2..256 (default 33)
  --apply-lut         evaluate the image through that LUT instead of the direct transform
                      (with --gpu: ColorBalancePass's Lut3d mode, which samples its own nodes)
  --gpu               render through osgCamCtl::ColorBalancePass (headless EGL; RBF kernels)

Results outside the sRGB gamut (e.g. Lab targets beyond it) are clamped to 0..255. Output
appears only when everything succeeded. Exit status: 0 success, 2 bad input.
)";
}

}  // namespace camctl::balance
