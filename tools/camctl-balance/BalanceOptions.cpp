#include "BalanceOptions.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <string_view>
#include <vector>

#include "camctl/Error.h"
#include "camctl/color/ColorLut3d.h"
#include "common/CliApp.h"
#include "common/ValueParsers.h"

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

namespace {

// The command line as given: flags and file names land in BalanceOptions, values as text.
struct Definition {
  cli::CliApp app{"camctl-balance",
                  "Balances the colors of an image toward sparse color correspondences with the "
                  "normalized-RBF vector field of thesis ch. 5 (CIE Lab, eqs. 2-8), or the affine "
                  "regression of Appendix A."};
  std::vector<std::string> sources;
  std::string samples, window, kernel, epsilon, cluster, blend, lutSize;

  explicit Definition(BalanceOptions& options);
  void defineCorrespondences(BalanceOptions& options);
  void defineOutput(BalanceOptions& options);
};

Definition::Definition(BalanceOptions& options) {
  app.footer(
      "In the CSV files a header line, '#' comments and blank lines are skipped. A line repeated "
      "exactly, or a source given two different targets, is an error. Results outside the sRGB "
      "gamut (e.g. Lab targets beyond it) are clamped to 0..255. Output appears only when "
      "everything succeeded. Exit status: 0 success, 2 bad input.");
  app.add_option("SOURCE", sources, "the image to balance");
  cli::CliApp::addText(app, "-o,--output", options.output, "the balanced image")->type_name("OUT");
  defineCorrespondences(options);
  const std::string method = "method";
  app.add_option("--kernel", kernel,
                 "shepard (default), gaussian, invquadric (ch. 5 eqs. 9-11) or affine (Appendix "
                 "A; needs 4 correspondences whose sources are not coplanar)")
      ->type_name("NAME")
      ->group(method);
  app.add_option("--epsilon", epsilon,
                 "the kernel's shape parameter (default: its optimum of ch. 5 Table 1)")
      ->type_name("E")
      ->group(method);
  app.add_option("--cluster", cluster,
                 "merge sources within R (DE76) before solving, 0..100 (default 1; 0: off); "
                 "near-identical sources with different targets get their mean target")
      ->type_name("R")
      ->group(method);
  app.add_option("--blend", blend, "move colors by B times the field's vector, 0..1 (default 1)")
      ->type_name("B")
      ->group(method);
  defineOutput(options);
}

void Definition::defineCorrespondences(BalanceOptions& options) {
  const std::string group = "correspondences (one of)";
  cli::CliApp::addText(app, "--target", options.targetFile,
                       "with --pairs: the image that shows the wanted colors")
      ->type_name("TARGET")
      ->group(group);
  cli::CliApp::addText(
      app, "--pairs", options.pairsFile,
      "lines \"sx,sy,tx,ty\": a pixel of SOURCE (column, row from the top-left, "
      "0-based) and the pixel of TARGET that shows the same surface; each color "
      "is the mean of the --window neighbourhood around it (clipped at the border)")
      ->type_name("PAIRS.csv")
      ->group(group);
  app.add_option("--window", window, "side of that neighbourhood in pixels, odd, 1..99 (default 7)")
      ->type_name("W")
      ->group(group);
  cli::CliApp::addText(app, "--colors", options.colorsFile,
                       "lines \"sr,sg,sb,tr,tg,tb\" (sRGB 0-255, the default) or, after the "
                       "header \"sL,sa,sb,tL,ta,tb\", CIE Lab (D65; L 0..100, a and b "
                       "-128..128): a source color and the color it should become")
      ->type_name("COLORS.csv")
      ->group(group);
  cli::CliApp::addText(app, "--reference", options.referenceFile,
                       "an image of the same size and scene with the wanted colors: the colors "
                       "of SOURCE are grouped (16 levels per channel) and each group's mean maps "
                       "to the mean of the same pixels in REF")
      ->type_name("REF")
      ->group(group);
  cli::CliApp::addText(app, "--mask", options.maskFile,
                       "only with --reference: sample only where MASK is not black")
      ->type_name("MASK")
      ->group(group);
  app.add_option("--samples", samples,
                 "only with --reference: the K largest groups (default 64, 1..4096)")
      ->type_name("K")
      ->group(group);
}

void Definition::defineOutput(BalanceOptions& options) {
  const std::string group = "output";
  cli::CliApp::addText(app, "--lut,--cube", options.lutFile,
                       "also write the transform as an N^3 3D LUT, an Adobe .cube file (sRGB in, "
                       "sRGB out; least-squares nodes for tetrahedral interpolation, which is "
                       "ffmpeg lut3d's default interp, so it reproduces camctl exactly; also for "
                       "OpenColorIO and editors)")
      ->type_name("OUT.cube")
      ->group(group);
  app.add_option("--lut-size", lutSize, "nodes per axis of that LUT, 2..256 (default 33)")
      ->type_name("N")
      ->group(group);
  app.add_flag("--apply-lut", options.applyLut,
               "evaluate the image through that LUT instead of the direct transform (with --gpu: "
               "ColorBalancePass's Lut3d mode, which samples its own nodes)")
      ->group(group);
  app.add_flag("--gpu", options.gpu,
               "render through osgCamCtl::ColorBalancePass (headless EGL; RBF kernels)")
      ->group(group);
}

}  // namespace

BalanceOptions BalanceOptions::parse(int argc, const char* const* argv) {
  BalanceOptions options;
  Definition d(options);
  d.app.parseArguments(argc, argv);
  options.help = d.app.helpRequested();
  if (options.help) return options;
  const CLI::App& app = d.app;
  if (d.sources.size() > 1) {
    std::string message("more than one source image ('");
    message.append(d.sources[0]).append("' and '").append(d.sources[1]);
    message.append("'); camctl-balance balances one image");
    throw camctl::Error(message);
  }
  if (!d.sources.empty()) options.input = d.sources.front();
  if (!options.lutFile.empty() && !endsWithCube(options.lutFile))
    cli::badValue("--lut", options.lutFile,
                  "expected the name of the .cube file to write, e.g. look.cube (the LUT size is "
                  "'--lut-size N')");
  const bool samplesGiven = app.count("--samples"), windowGiven = app.count("--window"),
             clusterGiven = app.count("--cluster"), lutSizeGiven = app.count("--lut-size");
  if (samplesGiven)
    options.samples = static_cast<int>(cli::parseInteger("--samples", d.samples, 1, kMaxSamples));
  if (windowGiven) {
    const long long window = cli::parseInteger("--window", d.window, 1, kMaxWindow);
    if (window % 2 == 0)
      cli::badValue("--window", d.window, "expected an odd number of pixels, 1..99 (e.g. 7)");
    options.window = static_cast<int>(window);
  }
  const std::string kernelName =
      app.count("--kernel")
          ? std::string(cli::parseChoice("--kernel", d.kernel,
                                         {"shepard", "gaussian", "invquadric", "affine"}))
          : "shepard";
  std::optional<double> epsilon;
  if (app.count("--epsilon")) {
    const double e = cli::parseNumber("--epsilon", d.epsilon);
    if (!(e > 0.0)) cli::badValue("--epsilon", d.epsilon, "expected a finite number > 0");
    epsilon = e;
  }
  if (clusterGiven) options.clusterRadius = cli::parseNumber("--cluster", d.cluster, 0.0, 100.0);
  if (app.count("--blend")) options.blend = cli::parseNumber("--blend", d.blend, 0.0, 1.0);
  if (lutSizeGiven)
    options.lutSize = static_cast<int>(cli::parseInteger("--lut-size", d.lutSize,
                                                         camctl::ColorLut3d::kMinimumSize,
                                                         camctl::ColorLut3d::kMaximumSize));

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

std::string BalanceOptions::usage() {
  BalanceOptions options;
  return Definition(options).app.help();
}

}  // namespace camctl::balance
