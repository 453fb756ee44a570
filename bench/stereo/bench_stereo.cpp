// Stereo benchmark (thesis ch. 4): prints the Table 2 content-scaling matrix as the
// equations give it next to the printed values, and the per-frame cost of the stereo
// solvers (closed form eq. 22/29, Gauss–Newton eq. 23, the Algorithm 1 controller).
//
//   bench_stereo [--runs R] [--calls N]   (median over R runs of N calls; defaults 15, 20000)
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "camctl/stereo/Display.h"
#include "camctl/stereo/Retarget.h"
#include "camctl/stereo/SolveStereo.h"
#include "camctl/stereo/StereoConstraintSolver.h"
#include "camctl/stereo/StereoController.h"
#include "common/CliApp.h"
#include "common/RunTool.h"
#include "common/ValueParsers.h"

using camctl::DepthRange;
using camctl::Display;

namespace {

// ch. 4 Table 2 as printed; rows: produced for, columns: viewed on (TV, PC, 3DS).
constexpr DepthRange kPrinted[3][3] = {
    {{-51.4, 86.5}, {-6.1, 8.2}, {-0.5, 0.6}},
    {{-65.8, 164.7}, {-8.0, 14.0}, {-0.7, 1.0}},
    {{-837.1, 3532.2}, {-105.4, 240.9}, {-1.0, 1.5}},
};

bool matchesPrinted(const DepthRange& computed, const DepthRange& printed) {
  return std::abs(computed.near - printed.near) <= 0.05 &&
         std::abs(computed.far - printed.far) <= 0.05;
}

void printTable2() {
  const std::array<Display, 3> displays = {Display::tv(), Display::pc(), Display::nintendo3ds()};
  std::printf("## Table 2: content scaling matrix (cm)\n\n");
  std::printf(
      "Entry (i, j): perceived range of content made for i (at i's target range) "
      "viewed on j. Each cell: computed / printed; ok = equal to the printed "
      "precision (±0.05).\n\n");
  std::printf("| made for \\ viewed on | TV | PC | 3DS |\n|---|---|---|---|\n");
  for (int from = 0; from < 3; ++from) {
    std::printf("| %.*s |", static_cast<int>(displays[from].name.size()),
                displays[from].name.data());
    for (int to = 0; to < 3; ++to) {
      const DepthRange c =
          camctl::retarget(displays[from], displays[to], displays[from].comfortRange);
      const DepthRange& p = kPrinted[from][to];
      std::printf(" [%.2f, %.2f] / [%.1f, %.1f] %s |", c.near, c.far, p.near, p.far,
                  matchesPrinted(c, p) ? "ok" : "**differs**");
    }
    std::printf("\n");
  }
  std::printf(
      "\nViewing conditions (cm): TV w_s = 100, d_v = 300; PC w_s = 50, d_v = 65; "
      "3DS w_s = 7.6, d_v = 35; d_e = 6.5. See core/src/stereo/TABLE2.md.\n\n");
}

// Median over `runs` of the mean time per call (ns) of `calls` calls of `body(i)`.
double medianNanoseconds(int runs, int calls, const std::function<double(int)>& body) {
  std::vector<double> perCall;
  double sink = 0.0;
  for (int run = 0; run < runs; ++run) {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i) sink += body(i);
    const auto stop = std::chrono::steady_clock::now();
    perCall.push_back(std::chrono::duration<double, std::nano>(stop - start).count() / calls);
  }
  if (sink == 42.4242) std::printf(" ");  // keeps the calls from being optimised away
  std::sort(perCall.begin(), perCall.end());
  return perCall[perCall.size() / 2];
}

void printSolveTimes(int runs, int calls) {
  const camctl::StereoGeometry geometry(Display::pc(),
                                        camctl::VirtualCamera::vertical(0.8, 16.0 / 9.0));
  const DepthRange target = Display::pc().comfortRange;
  // A fly-through's worth of smoothly changing scene depth ranges (near 0.3–5, far 50–2000).
  std::vector<DepthRange> scenes(4096);
  for (std::size_t i = 0; i < scenes.size(); ++i)
    scenes[i] = {2.65 + 2.35 * std::sin(i / 50.0), 1025.0 + 975.0 * std::sin(i / 77.0)};
  const auto scene = [&](int i) { return scenes[static_cast<std::size_t>(i) % scenes.size()]; };

  const double closedForm = medianNanoseconds(runs, calls, [&](int i) {
    return camctl::trySolveStereo(geometry, scene(i), target).parameters.interaxial;
  });
  // One solver reused per frame, as an application would (clear() keeps the storage).
  camctl::StereoConstraintSolver solver(geometry);
  const double gaussNewtonOne = medianNanoseconds(runs, calls, [&](int i) {
    solver.clear();
    solver.addRange(scene(i), target);
    return solver.solve().parameters.interaxial;
  });
  camctl::StereoParameters previous = camctl::solveStereo(geometry, scene(0), target);
  const double gaussNewtonWarm = medianNanoseconds(runs, calls, [&](int i) {
    solver.clear();
    solver.addRange(scene(i), target);
    const camctl::StereoConstraintResult fit = solver.solve(previous);
    previous = fit.parameters;
    return fit.parameters.interaxial;
  });
  int iterationsFig15 = 0;
  const auto addFig15 = [&](int i) {
    // Fig. 15: environment -> [-8, 14], a labelled car at 1.5–2.5 × the near depth -> [-7.5, 0].
    const DepthRange environment = scene(i);
    solver.clear();
    solver.addRange(environment, target);
    solver.addRange({1.5 * environment.near, 2.5 * environment.near}, {-7.5, 0.0});
  };
  const double gaussNewtonFig15 = medianNanoseconds(runs, calls, [&](int i) {
    addFig15(i);
    const camctl::StereoConstraintResult fit = solver.solve();
    iterationsFig15 = std::max(iterationsFig15, fit.iterations);
    return fit.parameters.interaxial;
  });
  previous = solver.solve().parameters;
  const double gaussNewtonFig15Warm = medianNanoseconds(runs, calls, [&](int i) {
    addFig15(i);
    const camctl::StereoConstraintResult fit = solver.solve(previous);
    previous = fit.parameters;
    return fit.parameters.interaxial;
  });
  camctl::StereoController controller(geometry, {.targetRange = target, .velocity = 20.0});
  const double controllerUpdate = medianNanoseconds(
      runs, calls, [&](int i) { return controller.update(scene(i), 1.0 / 60.0).interaxial; });

  std::printf("## Solve time per frame (median of %d runs of %d calls)\n\n", runs, calls);
  std::printf("| solver | time per frame |\n|---|---|\n");
  std::printf("| closed form, eq. 22 + 29 (trySolveStereo) | %.0f ns |\n", closedForm);
  std::printf("| Gauss–Newton, one range (eq. 23, linear start) | %.0f ns |\n", gaussNewtonOne);
  std::printf("| Gauss–Newton, one range, warm start from previous frame | %.0f ns |\n",
              gaussNewtonWarm);
  std::printf("| Gauss–Newton, car + environment (Fig. 15), max %d iterations | %.0f ns |\n",
              iterationsFig15, gaussNewtonFig15);
  std::printf("| Gauss–Newton, car + environment, warm start from previous frame | %.0f ns |\n",
              gaussNewtonFig15Warm);
  std::printf("| StereoController::update (Algorithm 1) | %.0f ns |\n", controllerUpdate);
  std::printf("\nGauss–Newton / closed form, one range: %.1f×\n", gaussNewtonOne / closedForm);
}

}  // namespace

int main(int argc, char** argv) {
  return camctl::cli::runTool("bench_stereo", [&] {
    int runs = 15, calls = 20000;
    camctl::cli::CliApp app("bench_stereo",
                            "Thesis ch. 4 Table 2 content scaling and the stereo solvers' cost.");
    camctl::cli::CliApp::addValue(app, "--runs", camctl::cli::CliApp::integer(runs, 1, 100000000),
                                  "timing runs (default 15)")
        ->type_name("R");
    camctl::cli::CliApp::addValue(app, "--calls", camctl::cli::CliApp::integer(calls, 1, 100000000),
                                  "calls per run (default 20000)")
        ->type_name("N");
    if (!app.parseOrPrintHelp(argc, argv)) return 0;
    printTable2();
    printSolveTimes(runs, calls);
    return 0;
  });
}
