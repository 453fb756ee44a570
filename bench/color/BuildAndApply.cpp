// Section 3 of bench_color: build and apply of the field against the affine baseline and
// direct, un-normalized RBF interpolation (K w = v with K_ij = φ(‖c_i − c_j‖),
// v(e) = Σ φ_i(e) w_i, the textbook scheme the thesis normalizes, ch. 5 §2), on the
// synthetic smooth camera change of SyntheticColors.h.
#include <algorithm>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/QR>

#include "BenchTiming.h"
#include "ColorBenchSections.h"
#include "SyntheticColors.h"
#include "camctl/color/AffineColorMap.h"
#include "camctl/color/ColorField.h"
#include "camctl/color/DeltaE.h"
#include "camctl/color/SrgbPixels.h"
#include "camctl/sim/RandomColors.h"

namespace camctl::bench {

namespace {

using Eigen::Vector3d;

// The un-normalized peer: classic RBF interpolation of the constraint vectors.
class UnnormalizedRbf {
 public:
  UnnormalizedRbf(std::span<const ColorCorrespondence> pairs, const RbfKernel& kernel)
      : _kernel(kernel) {
    const Eigen::Index n = static_cast<Eigen::Index>(pairs.size());
    Eigen::MatrixXd k(n, n);
    Eigen::MatrixX3d v(n, 3);
    for (Eigen::Index i = 0; i < n; ++i) {
      _centers.push_back(pairs[i].source);
      v.row(i) = pairs[i].vector().transpose();
      for (Eigen::Index j = 0; j < n; ++j)
        k(i, j) = kernel((pairs[i].source - pairs[j].source).norm());
    }
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> solver;
    solver.setThreshold(1e-7);
    solver.compute(k);
    const Eigen::MatrixX3d w = solver.solve(v);
    for (Eigen::Index i = 0; i < n; ++i) _weights.emplace_back(w.row(i).transpose());
  }

  Vector3d apply(const Vector3d& lab) const {
    Vector3d sum = Vector3d::Zero();
    for (std::size_t i = 0; i < _centers.size(); ++i) {
      sum += _kernel((_centers[i] - lab).norm()) * _weights[i];
    }
    return lab + sum;
  }

 private:
  RbfKernel _kernel;
  std::vector<Vector3d> _centers, _weights;
};

struct Method {
  std::string name;
  std::function<void()> build;                     // builds a fresh model
  std::function<Vector3d(const Vector3d&)> apply;  // Lab -> Lab of the built model
  std::function<void(std::span<const float>, std::span<float>, unsigned)> applyImage;
};

double heldOutError(const std::function<Vector3d(const Vector3d&)>& apply,
                    const std::vector<Vector3d>& heldOut) {
  double sum = 0.0;
  for (const Vector3d& lab : heldOut) sum += deltaE2000(apply(lab), cameraChange(lab));
  return sum / static_cast<double>(heldOut.size());
}

double referenceError(const std::function<Vector3d(const Vector3d&)>& apply,
                      std::span<const ColorCorrespondence> pairs) {
  double worst = 0.0;
  for (const ColorCorrespondence& pair : pairs) {
    worst = std::max(worst, deltaE2000(apply(pair.source), pair.target));
  }
  return worst;
}

// The field with the Shepard and the inverse quadric kernel, each against its
// un-normalized peer, and the affine map, all fitted to `pairs`.
std::vector<Method> methods(const std::vector<ColorCorrespondence>& pairs) {
  std::vector<Method> methods;
  for (const RbfKernel& kernel : {RbfKernel::shepard(), RbfKernel::inverseQuadric()}) {
    const std::string name(RbfKernel::shapeName(kernel.shape()));
    auto field = std::make_shared<ColorField>();
    ColorFieldSettings settings;
    settings.kernel = kernel;
    methods.push_back({"normalized RBF, " + name + " (camctl::ColorField)",
                       [=] { *field = ColorField(pairs, settings); },
                       [=](const Vector3d& lab) { return field->apply(lab); },
                       [=](std::span<const float> in, std::span<float> out, unsigned threads) {
                         field->applyToSrgb(in, out, 3, 1.0, threads);
                       }});
    auto direct = std::make_shared<std::optional<UnnormalizedRbf>>();
    methods.push_back(
        {"un-normalized RBF, " + name + " (peer)", [=] { direct->emplace(pairs, kernel); },
         [=](const Vector3d& lab) { return (*direct)->apply(lab); },
         [=](std::span<const float> in, std::span<float> out, unsigned threads) {
           transformSrgbPixels(in, out, 3, threads,
                               [&](const Vector3d& lab) { return (*direct)->apply(lab); });
         }});
  }
  auto affine = std::make_shared<AffineColorMap>();
  methods.push_back({"affine regression in Lab (App. A)",
                     [=] { *affine = AffineColorMap::fit(pairs); },
                     [=](const Vector3d& lab) { return affine->apply(lab); },
                     [=](std::span<const float> in, std::span<float> out, unsigned threads) {
                       affine->applyToSrgb(in, out, 3, threads);
                     }});
  return methods;
}

}  // namespace

void printBuildAndApply(ColorBenchRun& run) {
  const std::size_t side = run.quick ? 64 : 256;
  const std::vector<float> image = testFrame(side, side, 1);
  std::vector<float> output(image.size());
  const std::vector<Vector3d> heldOut = randomLabColors(run.quick ? 200 : 2000, 3);
  const std::size_t pixels = side * side;
  std::printf(
      "## Build and apply on a synthetic smooth camera change (tone curve, hue shear, white "
      "balance), Table 1 kernels\n\n");
  std::printf(
      "| method | refs | build ms | Mpixel/s 1 thread | Mpixel/s %u threads | max ΔE00 at refs | "
      "held-out mean ΔE00 |\n",
      run.allCores);
  std::printf("|---|---:|---:|---:|---:|---:|---:|\n");
  for (std::size_t n : {10u, 50u, 256u}) {
    const std::vector<ColorCorrespondence> pairs = references(n, 100 + static_cast<unsigned>(n));
    for (const Method& method : methods(pairs)) {
      const double build = medianSeconds(run.runs, method.build);
      const double one = medianSeconds(run.runs, [&] { method.applyImage(image, output, 1); });
      const double all =
          medianSeconds(run.runs, [&] { method.applyImage(image, output, run.allCores); });
      std::printf("| %s | %zu | %.3f | %.2f | %.2f | %.4f | %.3f |\n", method.name.c_str(), n,
                  1e3 * build, 1e-6 * pixels / one, 1e-6 * pixels / all,
                  referenceError(method.apply, pairs), heldOutError(method.apply, heldOut));
    }
  }
}

}  // namespace camctl::bench
