// Section 4 of bench_color, second table: applying the test frame (1920×1080 unless --quick) with
// the direct 50-reference field against 3D LUTs, float and 8-bit, on 1 and all threads: median wall
// and process CPU time.
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "BenchTiming.h"
#include "ColorBenchSections.h"
#include "camctl/color/ColorLut3d.h"
#include "camctl/color/FixedPointLut3d.h"

namespace camctl::bench {

void printFrameApply(ColorBenchRun& run, const LutFixture& fixture) {
  std::printf(
      "\n## Apply a %zux%zu frame: direct field (50 references) vs 3D LUTs, median ms wall "
      "(process CPU ms)\n\n",
      fixture.width, fixture.height);
  std::printf("| path | 1 thread | %u threads |\n|---|---:|---:|\n", run.allCores);
  std::vector<float> out(fixture.frame.size());
  std::vector<std::uint8_t> out8(fixture.frame8.size());
  const auto& frame = fixture.frame;
  const auto& frame8 = fixture.frame8;
  const auto row = [&](const std::string& name, int count,
                       const std::function<void(unsigned)>& body) {
    const Timing one = medianTiming(count, [&] { body(1); });
    const Timing all = medianTiming(count, [&] { body(run.allCores); });
    std::printf("| %s | %.2f (%.2f) | %.2f (%.2f) |\n", name.c_str(), 1e3 * one.wall, 1e3 * one.cpu,
                1e3 * all.wall, 1e3 * all.cpu);
    return all;
  };
  row("direct field, Shepard (eq. 8 per pixel), float", run.quick ? 1 : 3,
      [&](unsigned threads) { fixture.field.applyToSrgb(frame, out, 3, 1.0, threads); });
  for (int size : {33, 65}) {
    const ColorLut3d lut = ColorLut3d::bake(fixture.field, size, 1.0, run.allCores);
    const std::string n = std::to_string(size) + "³";
    const Timing floatAll = row(n + " LUT, float (ColorLut3d::applyToSrgb)", run.applyRuns,
                                [&](unsigned threads) { lut.applyToSrgb(frame, out, 3, threads); });
    const Timing bytesAll =
        row(n + " LUT, 8-bit (ColorLut3d::applyToSrgb8, prepares its table per call)",
            run.applyRuns, [&](unsigned threads) { lut.applyToSrgb8(frame8, out8, 3, threads); });
    const FixedPointLut3d fixed(lut);
    row(n + " LUT, 8-bit (FixedPointLut3d::apply, table prepared once)", run.applyRuns,
        [&](unsigned threads) { fixed.apply(frame8, out8, 3, threads); });
    const Timing prepare = medianTiming(run.applyRuns, [&] { const FixedPointLut3d table(lut); });
    std::printf("| %s 8-bit table preparation (FixedPointLut3d constructor) | %.3f (%.3f) | — |\n",
                n.c_str(), 1e3 * prepare.wall, 1e3 * prepare.cpu);
    if (size == 33) {
      run.checks.push_back(
          {"33³ LUT apply of 1920×1080 ≤ 10 ms on 2 cores (8-bit frame, "
           "ColorLut3d::applyToSrgb8, " +
               std::to_string(run.allCores) + " threads)",
           bytesAll.wall <= 10e-3,
           format("%.2f ms wall, ", 1e3 * bytesAll.wall) +
               format("%.2f ms CPU over the threads (float path %.2f ms wall)", 1e3 * bytesAll.cpu,
                      1e3 * floatAll.wall)});
    }
  }
}

}  // namespace camctl::bench
