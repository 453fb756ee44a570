// Section 4 of bench_color: baking the 50-reference field into 3D LUTs of 17³, 33³ and
// 65³ nodes — bake time, error against direct evaluation (tetrahedral interpolation, as
// applied; trilinear for comparison), the least-squares fit camctl-balance exports, the
// apply time of the test frame (float and 8-bit, 1 and all threads) — and the LUT
// ColorBalancePass uploads (ColorBalancePass::bakeLut at its default size).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "BenchTiming.h"
#include "ColorBenchSections.h"
#include "SyntheticColors.h"
#include "camctl/color/ColorLut3d.h"
#include "camctl/color/ColorSpace.h"
#include "camctl/color/DeltaE.h"
#include "camctl/color/SrgbPixels.h"
#include "osgCamCtl/ColorBalancePass.h"

namespace camctl::bench {

namespace {

using Eigen::Vector3d;

// Trilinear interpolation of a LUT's nodes (the interpolation ColorLut3d used before the
// tetrahedral one; for the comparison column only).
Vector3d trilinearLookup(const ColorLut3d& lut, const Vector3d& rgb) {
  const int n = lut.size();
  int cell[3];
  double f[3];
  for (int c = 0; c < 3; ++c) {
    const double u = std::clamp(rgb[c], 0.0, 1.0) * (n - 1);
    cell[c] = std::min(static_cast<int>(u), n - 2);
    f[c] = u - cell[c];
  }
  Vector3d sum = Vector3d::Zero();
  for (int b = 0; b < 2; ++b) {
    for (int g = 0; g < 2; ++g) {
      for (int r = 0; r < 2; ++r) {
        const double w = (r ? f[0] : 1 - f[0]) * (g ? f[1] : 1 - f[1]) * (b ? f[2] : 1 - f[2]);
        sum += w * lut.node(cell[0] + r, cell[1] + g, cell[2] + b).cast<double>();
      }
    }
  }
  return sum;
}

double maxTrilinearError(const ColorLut3d& lut, const SrgbTransform& direct, std::size_t samples) {
  std::mt19937 random(20240601u);  // measureLutError's seed and sampling
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0.0;
  for (std::size_t i = 0; i < samples; ++i) {
    const Vector3d x(unit(random), unit(random), unit(random));
    worst = std::max(worst, deltaE2000(srgbToLab(clampToUnitCube(direct(x))),
                                       srgbToLab(clampToUnitCube(trilinearLookup(lut, x)))));
  }
  return worst;
}

// One row of the LUT table; returns the node-sampled bake's max ΔE2000.
double printLutRow(ColorBenchRun& run, const LutFixture& fixture, int size,
                   std::size_t lutSamples) {
  const SrgbTransform directTransform = srgbTransform(fixture.field);
  std::vector<float> output(fixture.frame.size());
  std::vector<std::uint8_t> output8(fixture.frame8.size());
  std::optional<ColorLut3d> lut;
  const double bake = medianSeconds(
      run.runs, [&] { lut.emplace(ColorLut3d::bake(fixture.field, size, 1.0, run.allCores)); });
  const LutError error = measureLutError(*lut, directTransform, lutSamples);
  const double trilinear = maxTrilinearError(*lut, directTransform, lutSamples);
  const auto applyTime = [&](auto&& body) { return medianSeconds(run.applyRuns, body); };
  const double one = applyTime([&] { lut->applyToSrgb(fixture.frame, output, 3, 1); });
  const double all = applyTime([&] { lut->applyToSrgb(fixture.frame, output, 3, run.allCores); });
  const double one8 = applyTime([&] { lut->applyToSrgb8(fixture.frame8, output8, 3, 1); });
  const double all8 =
      applyTime([&] { lut->applyToSrgb8(fixture.frame8, output8, 3, run.allCores); });
  // The least-squares fit (what camctl-balance exports); 65³ is left out (tens of
  // seconds: the fit's conjugate gradients run on one thread).
  LutError fitError;
  double fitSeconds = 0.0;
  if (size <= 33) {
    std::optional<ColorLut3d> fitted;
    fitSeconds = medianSeconds(run.quick ? 1 : 3, [&] {
      fitted.emplace(ColorLut3d::fit(fixture.field, size, 1.0, run.allCores));
    });
    fitError = measureLutError(*fitted, directTransform, lutSamples);
  }
  std::printf("| %d | %.1f | %.3f | %.4f | %.3f | %.3f | ", size, 1e3 * bake, error.maxDeltaE2000,
              error.meanDeltaE2000, error.maxDeltaE76, trilinear);
  if (size <= 33) {
    std::printf("%.0f | %.3f | %.4f |", 1e3 * fitSeconds, fitError.maxDeltaE2000,
                fitError.meanDeltaE2000);
  } else {
    std::printf("— | — | — |");
  }
  std::printf(" %.2f | %.2f | %.2f | %.2f |\n", 1e3 * one, 1e3 * all, 1e3 * one8, 1e3 * all8);
  if (size == 33) {
    run.checks.push_back(
        {"33³ LUT vs direct field: max ΔE2000 ≤ 0.5 (least-squares fit, camctl-balance --lut)",
         fitError.maxDeltaE2000 <= 0.5,
         format("%.3f (node-sampled bake %.3f)", fitError.maxDeltaE2000, error.maxDeltaE2000)});
  }
  return error.maxDeltaE2000;
}

// Exactly the LUT ColorBalancePass uploads in Lut3d mode at its default size.
void printBalancePassLut(ColorBenchRun& run, const LutFixture& fixture, std::size_t lutSamples,
                         double bakeNodeSampled33) {
  const int size = osgCamCtl::ColorBalancePass::kDefaultLutSize;
  std::optional<ColorLut3d> lut;
  const double bake = medianSeconds(
      run.runs, [&] { lut.emplace(osgCamCtl::ColorBalancePass::bakeLut(fixture.field, size)); });
  const LutError error = measureLutError(*lut, srgbTransform(fixture.field), lutSamples);
  std::printf(
      "\nColorBalancePass's LUT (ColorBalancePass::bakeLut at its default %d³, node-sampled, "
      "rebaked on every reference change): bake %.1f ms, max ΔE2000 %.3f, mean %.4f vs the "
      "direct field (CPU lookup; the rendered pass output: bench_color_pass).\n",
      size, 1e3 * bake, error.maxDeltaE2000, error.meanDeltaE2000);
  run.checks.push_back(
      {"ColorBalancePass LUT (bakeLut, default " + std::to_string(size) +
           "³ node-sampled) vs direct field: max ΔE2000 ≤ 0.5",
       error.maxDeltaE2000 <= 0.5,
       format("%.3f (33³ node-sampled would give %.3f)", error.maxDeltaE2000, bakeNodeSampled33) +
           format(", rebake %.1f ms", 1e3 * bake)});
}

}  // namespace

LutFixture LutFixture::make(const ColorBenchRun& run) {
  LutFixture fixture{
      ColorField(references(50, 150)), run.quick ? 64u : 1920u, run.quick ? 36u : 1080u, {}, {}};
  fixture.frame = testFrame(fixture.width, fixture.height, 2);
  fixture.frame8.resize(fixture.frame.size());
  for (std::size_t i = 0; i < fixture.frame.size(); ++i) {
    fixture.frame8[i] = static_cast<std::uint8_t>(std::lround(255.0f * fixture.frame[i]));
  }
  return fixture;
}

void printLutAccuracy(ColorBenchRun& run, const LutFixture& fixture) {
  std::printf("\n## 3D LUT of a 50-reference field (issue 7 item 3)\n\n");
  std::printf(
      "| N | bake ms (%u threads) | max ΔE00 tetrahedral | mean ΔE00 | max ΔE76 | max ΔE00 "
      "trilinear | least-squares fit ms | fit max ΔE00 | fit mean ΔE00 | 1920×1080 float ms, 1 "
      "thread | float ms, %u threads | 8-bit ms, 1 thread | 8-bit ms, %u threads |\n",
      run.allCores, run.allCores, run.allCores);
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  const std::size_t lutSamples = run.quick ? 2000 : 50000;
  double bakeNodeSampled33 = 0.0;
  for (int size : {17, 33, 65}) {
    const double bakeError = printLutRow(run, fixture, size, lutSamples);
    if (size == 33) bakeNodeSampled33 = bakeError;
  }
  printBalancePassLut(run, fixture, lutSamples, bakeNodeSampled33);
}

}  // namespace camctl::bench
