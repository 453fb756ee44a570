// Color balancing benchmark (thesis ch. 5 §2–3, Fig. 9; issue 7 "Figures"):
//   1. held-out CIEDE2000 (mean and 95th percentile) per camera effect on the color-checker
//      dataset of bench_color_epsilon (ColorChecker Passport through the camera model, 50 %
//      of the patches references per frame): the normalized RBF field with each kernel at
//      its optimum ε (found here, pooled over the six effects), the affine regression
//      (Appendix A), OpenCV's cv::ccm::ColorCorrectionModel 3×3 and 4×3 (when built with
//      the mcc module), a degree-2 root-polynomial correction (Finlayson 2015, ColorPeers.h)
//      and no correction; plus each method's error on the referenced colors;
//   2. solve time vs the number of references n = 4 … 200 (Fig. 9);
//   3. build and apply of the field against the affine baseline and direct, un-normalized
//      RBF interpolation (K w = v with K_ij = φ(‖c_i − c_j‖), v(e) = Σ φ_i(e) w_i, the
//      textbook scheme the thesis normalizes), on a synthetic smooth camera change;
//   4. baking the field into 3D LUTs of 17³, 33³ and 65³ nodes: bake time, error against
//      direct evaluation (tetrahedral interpolation, as applied; trilinear for
//      comparison), the LUT ColorBalancePass uploads (ColorBalancePass::bakeLut at its
//      default size), and the apply time of a 1920×1080 frame, direct field vs LUT, float
//      (ColorLut3d::applyToSrgb) and 8-bit (ColorLut3d::applyToSrgb8, FixedPointLut3d), on 1
//      and all hardware threads, wall and process CPU time;
//   5. the must-checks of issue 7, evaluated on the figures above.
// (ColorBalancePass frame times: bench_color_pass, BalancePassBench.cpp.)
//
//   bench_color [--quick] [--frames N]   (--quick: tiny inputs, the CI smoke run;
//                                         N frames per effect sweep, default 50)
//
// Times are medians of several runs. One function per section (ColorBenchSections.h),
// each in its own file.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "ColorBenchRun.h"
#include "ColorBenchSections.h"
#include "camctl/geometry/ParallelFor.h"
#include "common/CliApp.h"
#include "common/RunTool.h"
#include "common/ValueParsers.h"

namespace camctl::bench {

void printChecks(const ColorBenchRun& run) {
  std::printf("\n## Issue 7 must-checks\n\n| check | measured | result |\n|---|---|---|\n");
  for (const Check& check : run.checks) {
    std::printf("| %s | %s | %s |\n", check.what.c_str(), check.measured.c_str(),
                check.pass ? "pass" : "FAIL");
  }
}

}  // namespace camctl::bench

namespace {

int runBench(int argc, char** argv) {
  camctl::bench::ColorBenchRun run;
  bool quick = false;
  long long frames = 0;
  camctl::cli::CliApp app("bench_color",
                          "Thesis ch. 5: held-out error per camera effect against the peers, "
                          "solve times (Fig. 9), LUT accuracy and frame apply cost.");
  app.add_flag("--quick", quick, "a smoke run: 4 frames per effect, one timing run");
  camctl::cli::CliApp::addValue(
      app, "--frames",
      [&](const std::string& option, const std::string& text) {
        frames = camctl::cli::parseInteger(option, text, 1, 100000);
      },
      "frames per effect sweep (default 50)")
      ->type_name("N");
  if (!app.parseOrPrintHelp(argc, argv)) return 0;
  run.quick = quick;
  if (quick) run.effectFrames = 4;
  if (frames > 0) run.effectFrames = static_cast<std::size_t>(frames);
  run.runs = run.quick ? 1 : 5;
  run.applyRuns = run.quick ? 1 : 11;
  run.allCores = camctl::resolveThreadCount(0);

  std::printf("# camctl color benchmark%s\n\n", run.quick ? " (quick smoke run)" : "");
  std::printf("%u hardware threads; medians of %d runs.\n\n", run.allCores, run.runs);
  camctl::bench::printHeldOutErrors(run);
  camctl::bench::printSolveTimes(run);
  camctl::bench::printBuildAndApply(run);
  const camctl::bench::LutFixture fixture = camctl::bench::LutFixture::make(run);
  camctl::bench::printLutAccuracy(run, fixture);
  camctl::bench::printFrameApply(run, fixture);
  camctl::bench::printChecks(run);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return camctl::cli::runTool("bench_color", [&] { return runBench(argc, argv); });
}
