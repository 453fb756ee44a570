#pragma once
// The tables of bench_color, one function each, in the order main() prints them.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ColorBenchRun.h"
#include "camctl/color/ColorField.h"

namespace camctl::bench {

// 1. Held-out CIEDE2000 per camera effect on the color-checker dataset: RBF kernels at
//    their optimum ε, affine, OpenCV ccm, root-polynomial, no correction.
void printHeldOutErrors(ColorBenchRun& run);
// 2. Solve time vs the number of references (Fig. 9).
void printSolveTimes(ColorBenchRun& run);
// 3. Build and apply on a synthetic camera change: the field vs the un-normalized RBF
//    and the affine map.
void printBuildAndApply(ColorBenchRun& run);

// The 50-reference field and the test frame (float and 8-bit) of the LUT sections.
struct LutFixture {
  ColorField field;
  std::size_t width = 0, height = 0;
  std::vector<float> frame;
  std::vector<std::uint8_t> frame8;  // the float frame rounded, as video and PNGs hold it

  static LutFixture make(const ColorBenchRun& run);
};

// 4. Baking the field into 3D LUTs: bake time, error against the field, apply times, and
//    the LUT ColorBalancePass uploads.
void printLutAccuracy(ColorBenchRun& run, const LutFixture& fixture);
// 4. (second table) Applying a frame: the direct field against 3D LUTs, float and 8-bit.
void printFrameApply(ColorBenchRun& run, const LutFixture& fixture);
// 5. The must-checks the sections collected.
void printChecks(const ColorBenchRun& run);

}  // namespace camctl::bench
