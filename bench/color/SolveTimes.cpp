// Section 2 of bench_color: solve time vs the number of references n = 4 … 200 (ch. 5
// Fig. 9): clustering, Φ and the solve of the field for each kernel, and the affine fit.
#include <cstdio>
#include <vector>

#include "BenchTiming.h"
#include "ColorBenchSections.h"
#include "SyntheticColors.h"
#include "camctl/color/AffineColorMap.h"
#include "camctl/color/ColorField.h"

namespace camctl::bench {

void printSolveTimes(ColorBenchRun& run) {
  std::printf("## Solve time vs number of references (Fig. 9): clustering + Φ + solve, ms\n\n");
  std::printf("| n | shepard | gaussian | invquadric | affine |\n|---:|---:|---:|---:|---:|\n");
  const int runs = run.quick ? 1 : 21;
  for (std::size_t n : {4u, 8u, 16u, 25u, 50u, 100u, 150u, 200u}) {
    const std::vector<ColorCorrespondence> pairs = references(n, 200 + static_cast<unsigned>(n));
    std::printf("| %zu |", n);
    for (RbfKernel::Shape shape : {RbfKernel::Shape::Shepard, RbfKernel::Shape::Gaussian,
                                   RbfKernel::Shape::InverseQuadric}) {
      ColorFieldSettings settings;
      settings.kernel = RbfKernel::withDefaultEpsilon(shape);
      const double seconds = medianSeconds(runs, [&] { ColorField field(pairs, settings); });
      std::printf(" %.4f |", 1e3 * seconds);
      if (n == 100 && shape == RbfKernel::Shape::Shepard) {
        run.checks.push_back({"solve for n = 100 ≤ 1 ms (Shepard)", seconds <= 1e-3,
                              format("%.3f ms", 1e3 * seconds)});
      }
    }
    const double affineSeconds = medianSeconds(runs, [&] { AffineColorMap::fit(pairs); });
    std::printf(" %.4f |\n", 1e3 * affineSeconds);
  }
  std::printf("\n");
}

}  // namespace camctl::bench
