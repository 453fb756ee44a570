// Color balancing benchmark (thesis ch. 5 §3 and Fig. 9): building the normalized RBF
// field (clustering + Φ of eq. 6 + the solve of eq. 7) and applying it to an image
// (eq. 8), against two peers measured in the same run: the affine regression baseline
// (Appendix A) and direct, un-normalized RBF interpolation (K w = v with
// K_ij = φ(‖c_i − c_j‖), v(e) = Σ φ_i(e) w_i, the textbook scheme the thesis normalizes).
// Both RBF variants run with the adapted Shepard and the inverse quadric at their Table 1
// ε. Then baking the field into 3D LUTs of 17³, 33³ and 65³ nodes: bake time, error against
// direct evaluation, and LUT apply throughput on a 1920×1080 frame.
//
//   bench_color [--quick]      (--quick: tiny inputs, the CI smoke run)
//
// Times are medians of several runs; the "held-out" column is the mean CIEDE2000 error on
// 2000 colors that are not references, under a synthetic smooth camera change (a tone
// curve, a hue shear and a white-balance shift). It is an indication only: the thesis'
// evaluation on filmed color-checker frames is issue 7 item 2.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/QR>

#include "camctl/color/AffineColorMap.h"
#include "camctl/color/ColorField.h"
#include "camctl/color/ColorLut3d.h"
#include "camctl/color/ColorSpace.h"
#include "camctl/color/DeltaE.h"
#include "camctl/color/SrgbPixels.h"
#include "camctl/geometry/ParallelFor.h"

namespace {

using camctl::ColorCorrespondence;
using Eigen::Vector3d;

double medianSeconds(int runs, const std::function<void()>& body) {
  std::vector<double> seconds;
  for (int run = 0; run < runs; ++run) {
    const auto start = std::chrono::steady_clock::now();
    body();
    seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  return seconds[seconds.size() / 2];
}

// The synthetic camera change (Lab -> Lab).
Vector3d cameraChange(const Vector3d& lab) {
  const double l = std::clamp(lab.x(), 0.0, 100.0);
  return {100.0 * std::pow(l / 100.0, 0.8) + 2.0, 1.1 * lab.y() - 0.15 * lab.z() + 3.0,
          0.15 * lab.y() + 0.9 * lab.z() - 4.0 + 0.002 * lab.y() * lab.y()};
}

std::vector<Vector3d> randomLab(std::size_t count, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vector3d> colors;
  for (std::size_t i = 0; i < count; ++i) {
    colors.push_back(camctl::srgbToLab({unit(random), unit(random), unit(random)}));
  }
  return colors;
}

std::vector<ColorCorrespondence> references(std::size_t count, unsigned seed) {
  std::vector<ColorCorrespondence> pairs;
  for (const Vector3d& source : randomLab(count, seed))
    pairs.push_back({source, cameraChange(source)});
  return pairs;
}

// The un-normalized peer: classic RBF interpolation of the constraint vectors.
class UnnormalizedRbf {
 public:
  UnnormalizedRbf(std::span<const ColorCorrespondence> pairs, const camctl::RbfKernel& kernel)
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
  camctl::RbfKernel _kernel;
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
  for (const Vector3d& lab : heldOut) sum += camctl::deltaE2000(apply(lab), cameraChange(lab));
  return sum / static_cast<double>(heldOut.size());
}

double referenceError(const std::function<Vector3d(const Vector3d&)>& apply,
                      std::span<const ColorCorrespondence> pairs) {
  double worst = 0.0;
  for (const ColorCorrespondence& pair : pairs) {
    worst = std::max(worst, camctl::deltaE2000(apply(pair.source), pair.target));
  }
  return worst;
}

// A photo-like test frame: smooth color gradients (neighbouring pixels have similar
// colors, as in real footage, which is what makes LUT reads cache-friendly) with a little
// per-pixel noise, covering the whole sRGB cube.
std::vector<float> testFrame(std::size_t width, std::size_t height, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<float> noise(0.0f, 0.01f);
  std::vector<float> rgb(3 * width * height);
  for (std::size_t y = 0; y < height; ++y) {
    for (std::size_t x = 0; x < width; ++x) {
      const float u = static_cast<float>(x) / static_cast<float>(width);
      const float v = static_cast<float>(y) / static_cast<float>(height);
      const float value[3] = {u, v, 0.5f + 0.5f * std::sin(6.2831853f * (u + 2.0f * v))};
      for (int c = 0; c < 3; ++c) {
        rgb[3 * (y * width + x) + c] = std::clamp(value[c] + noise(random), 0.0f, 1.0f);
      }
    }
  }
  return rgb;
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const int runs = quick ? 1 : 5;
  const std::size_t fieldSide = quick ? 64 : 256;
  const std::size_t frameWidth = quick ? 64 : 1920, frameHeight = quick ? 36 : 1080;
  const std::size_t fieldPixels = fieldSide * fieldSide;
  const std::size_t framePixels = frameWidth * frameHeight;
  const unsigned allCores = camctl::resolveThreadCount(0);
  const std::vector<float> fieldImage = testFrame(fieldSide, fieldSide, 1);
  const std::vector<float> frame = testFrame(frameWidth, frameHeight, 2);
  std::vector<float> output(std::max(fieldImage.size(), frame.size()));
  const std::vector<Vector3d> heldOut = randomLab(quick ? 200 : 2000, 3);

  std::printf("# camctl color benchmark%s\n\n", quick ? " (quick smoke run)" : "");
  std::printf(
      "%u hardware threads; median of %d runs; field/peer throughput on a %zux%zu sRGB "
      "test image, LUT throughput on a %zux%zu frame (smooth gradients + noise).\n\n",
      allCores, runs, fieldSide, fieldSide, frameWidth, frameHeight);

  std::printf("## Build and apply (ch. 5 Fig. 9), Table 1 kernels\n\n");
  std::printf(
      "| method | refs | build ms | Mpixel/s 1 thread | Mpixel/s %u threads | max ΔE00 at refs | "
      "held-out mean ΔE00 |\n",
      allCores);
  std::printf("|---|---:|---:|---:|---:|---:|---:|\n");
  for (std::size_t n : {10u, 50u, 256u}) {
    const std::vector<ColorCorrespondence> pairs = references(n, 100 + static_cast<unsigned>(n));
    std::vector<Method> methods;
    for (const camctl::RbfKernel& kernel :
         {camctl::RbfKernel::shepard(), camctl::RbfKernel::inverseQuadric()}) {
      const std::string name(camctl::RbfKernel::shapeName(kernel.shape()));
      auto field = std::make_shared<camctl::ColorField>();
      camctl::ColorFieldSettings settings;
      settings.kernel = kernel;
      methods.push_back({"normalized RBF, " + name + " (camctl::ColorField)",
                         [=] { *field = camctl::ColorField(pairs, settings); },
                         [=](const Vector3d& lab) { return field->apply(lab); },
                         [=](std::span<const float> in, std::span<float> out, unsigned threads) {
                           field->applyToSrgb(in, out, 3, 1.0, threads);
                         }});
      auto direct = std::make_shared<std::optional<UnnormalizedRbf>>();
      methods.push_back(
          {"un-normalized RBF, " + name + " (peer)", [=] { direct->emplace(pairs, kernel); },
           [=](const Vector3d& lab) { return (*direct)->apply(lab); },
           [=](std::span<const float> in, std::span<float> out, unsigned threads) {
             camctl::transformSrgbPixels(
                 in, out, 3, threads, [&](const Vector3d& lab) { return (*direct)->apply(lab); });
           }});
    }
    auto affine = std::make_shared<camctl::AffineColorMap>();
    methods.push_back({"affine regression in Lab (App. A)",
                       [=] { *affine = camctl::AffineColorMap::fit(pairs); },
                       [=](const Vector3d& lab) { return affine->apply(lab); },
                       [=](std::span<const float> in, std::span<float> out, unsigned threads) {
                         affine->applyToSrgb(in, out, 3, threads);
                       }});
    for (const Method& method : methods) {
      const double build = medianSeconds(runs, method.build);
      const std::span<float> out(output.data(), fieldImage.size());
      const double one = medianSeconds(runs, [&] { method.applyImage(fieldImage, out, 1); });
      const double all = medianSeconds(runs, [&] { method.applyImage(fieldImage, out, allCores); });
      std::printf("| %s | %zu | %.3f | %.2f | %.2f | %.4f | %.3f |\n", method.name.c_str(), n,
                  1e3 * build, 1e-6 * fieldPixels / one, 1e-6 * fieldPixels / all,
                  referenceError(method.apply, pairs), heldOutError(method.apply, heldOut));
    }
  }

  std::printf("\n## Build time per kernel (clustering + Φ + solve), ms\n\n");
  std::printf("| refs | shepard | gaussian | invquadric |\n|---:|---:|---:|---:|\n");
  for (std::size_t n : {10u, 50u, 100u, 256u}) {
    const std::vector<ColorCorrespondence> pairs = references(n, 200 + static_cast<unsigned>(n));
    std::printf("| %zu |", n);
    for (camctl::RbfKernel::Shape shape :
         {camctl::RbfKernel::Shape::Shepard, camctl::RbfKernel::Shape::Gaussian,
          camctl::RbfKernel::Shape::InverseQuadric}) {
      camctl::ColorFieldSettings settings;
      settings.kernel = camctl::RbfKernel::withDefaultEpsilon(shape);
      const double seconds =
          medianSeconds(runs, [&] { camctl::ColorField field(pairs, settings); });
      std::printf(" %.3f |", 1e3 * seconds);
    }
    std::printf("\n");
  }

  std::printf("\n## 3D LUT of a 50-reference field (issue 7 item 3)\n\n");
  std::printf(
      "| N | bake ms (%u threads) | max ΔE00 | mean ΔE00 | max ΔE76 | LUT Mpixel/s 1 thread | "
      "LUT Mpixel/s %u threads | frame ms %u threads |\n",
      allCores, allCores, allCores);
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  const camctl::ColorField field(references(50, 150));
  const camctl::SrgbTransform directTransform = camctl::srgbTransform(field);
  for (int size : {17, 33, 65}) {
    std::optional<camctl::ColorLut3d> lut;
    const double bake = medianSeconds(
        runs, [&] { lut.emplace(camctl::ColorLut3d::bake(field, size, 1.0, allCores)); });
    const camctl::LutError error =
        camctl::measureLutError(*lut, directTransform, quick ? 2000 : 50000);
    const std::span<float> out(output.data(), frame.size());
    const double one = medianSeconds(runs, [&] { lut->applyToSrgb(frame, out, 3, 1); });
    const double all = medianSeconds(runs, [&] { lut->applyToSrgb(frame, out, 3, allCores); });
    std::printf("| %d | %.1f | %.3f | %.4f | %.3f | %.1f | %.1f | %.2f |\n", size, 1e3 * bake,
                error.maxDeltaE2000, error.meanDeltaE2000, error.maxDeltaE76,
                1e-6 * framePixels / one, 1e-6 * framePixels / all, 1e3 * all);
  }
  return 0;
}
