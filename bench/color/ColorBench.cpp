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
// Times are medians of several runs.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/QR>

#include "ColorPeers.h"
#include "camctl/color/AffineColorMap.h"
#include "camctl/color/ColorField.h"
#include "camctl/color/ColorLut3d.h"
#include "camctl/color/ColorSpace.h"
#include "camctl/color/DeltaE.h"
#include "camctl/color/FixedPointLut3d.h"
#include "camctl/color/SrgbPixels.h"
#include "camctl/geometry/ParallelFor.h"
#include "camctl/sim/ColorChart.h"
#include "camctl/sim/ColorCheckerDataset.h"
#include "camctl/sim/EpsilonSearch.h"
#include "camctl/sim/KernelEvaluation.h"
#include "camctl/sim/WhiteBalancePresets.h"
#include "osgCamCtl/ColorBalancePass.h"

namespace {

using camctl::ColorCorrespondence;
using Eigen::Vector3d;

struct Timing {
  double wall = 0.0, cpu = 0.0;  // seconds; cpu: the whole process (all threads)
};

double processCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// Medians of the wall and of the CPU time of `runs` runs, each taken separately.
Timing medianTiming(int runs, const std::function<void()>& body) {
  std::vector<double> wall, cpu;
  for (int run = 0; run < runs; ++run) {
    const double cpuStart = processCpuSeconds();
    const auto start = std::chrono::steady_clock::now();
    body();
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    cpu.push_back(processCpuSeconds() - cpuStart);
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[wall.size() / 2], cpu[cpu.size() / 2]};
}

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

// --- held-out evaluation on the color-checker dataset ---------------------------------

struct EffectData {
  std::string name;
  std::vector<camctl::EvaluationFrame> frames;
  camctl::KernelEvaluation evaluation;
};

// Predicts camera Lab from reference Lab, fitted to one frame's references.
using Model = std::function<Vector3d(const Vector3d&)>;
using Fitter = std::function<Model(std::span<const ColorCorrespondence>)>;

struct ErrorSummary {
  double mean = 0.0, p95 = 0.0, max = 0.0;
  std::size_t count = 0;
};

ErrorSummary summarize(std::vector<double> errors) {
  ErrorSummary s;
  s.count = errors.size();
  if (errors.empty()) return s;
  std::sort(errors.begin(), errors.end());
  for (double e : errors) s.mean += e;
  s.mean /= static_cast<double>(errors.size());
  s.p95 = errors[std::min(errors.size() - 1,
                          static_cast<std::size_t>(std::ceil(0.95 * errors.size())) - 1)];
  s.max = errors.back();
  return s;
}

struct MethodErrors {
  ErrorSummary heldOut, referenced;
  double fitSeconds = 0.0;  // total over the frames
};

MethodErrors evaluate(const EffectData& data, const Fitter& fit) {
  std::vector<double> heldOut, referenced;
  double seconds = 0.0;
  for (std::size_t f = 0; f < data.evaluation.frameCount(); ++f) {
    const camctl::EvaluationFrame& frame = data.frames[f];
    std::vector<ColorCorrespondence> pairs;
    for (std::size_t i : data.evaluation.referencesOf(f)) {
      pairs.push_back({frame.referenceLab[i], frame.cameraLab[i]});
    }
    const auto start = std::chrono::steady_clock::now();
    const Model model = fit(pairs);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (std::size_t i : data.evaluation.heldOutOf(f)) {
      heldOut.push_back(camctl::deltaE2000(model(frame.referenceLab[i]), frame.cameraLab[i]));
    }
    for (std::size_t i : data.evaluation.referencesOf(f)) {
      referenced.push_back(camctl::deltaE2000(model(frame.referenceLab[i]), frame.cameraLab[i]));
    }
  }
  return {summarize(std::move(heldOut)), summarize(std::move(referenced)), seconds};
}

Fitter rbfFitter(const camctl::RbfKernel& kernel) {
  return [kernel](std::span<const ColorCorrespondence> pairs) -> Model {
    camctl::ColorFieldSettings settings;
    settings.kernel = kernel;
    auto field = std::make_shared<camctl::ColorField>(pairs, settings);
    return [field](const Vector3d& lab) { return field->apply(lab); };
  };
}

// The thesis' non-zero optimum (as bench_color_epsilon): the minimum right of the mean
// curve's highest point (left of it lies the flat limit ε → 0).
camctl::EpsilonOptimum nonZeroOptimum(const std::vector<double>& grid,
                                      const std::vector<double>& scores,
                                      const std::function<double(double)>& score) {
  std::size_t peak = 0;
  for (std::size_t i = 1; i < scores.size(); ++i) {
    if (scores[i] > scores[peak]) peak = i;
  }
  if (peak + 3 > grid.size()) peak = 0;
  const std::vector<double> subGrid(grid.begin() + static_cast<long>(peak), grid.end());
  const std::vector<double> subScores(scores.begin() + static_cast<long>(peak), scores.end());
  return camctl::refineEpsilon(subGrid, subScores, score, 12);
}

// Trilinear interpolation of a LUT's nodes (the interpolation ColorLut3d used before the
// tetrahedral one; for the comparison column only).
Vector3d trilinearLookup(const camctl::ColorLut3d& lut, const Vector3d& rgb) {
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

double maxTrilinearError(const camctl::ColorLut3d& lut, const camctl::SrgbTransform& direct,
                         std::size_t samples) {
  std::mt19937 random(20240601u);  // measureLutError's seed and sampling
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0.0;
  for (std::size_t i = 0; i < samples; ++i) {
    const Vector3d x(unit(random), unit(random), unit(random));
    worst = std::max(
        worst,
        camctl::deltaE2000(camctl::srgbToLab(camctl::clampToUnitCube(direct(x))),
                           camctl::srgbToLab(camctl::clampToUnitCube(trilinearLookup(lut, x)))));
  }
  return worst;
}

struct Check {
  std::string what;
  bool pass;
  std::string measured;
};

std::string format(const char* pattern, double a, double b = 0.0) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::size_t effectFrames = 50;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
      effectFrames = 4;
    } else if (std::strcmp(argv[i], "--frames") == 0 && i + 1 < argc) {
      effectFrames = static_cast<std::size_t>(std::max(1L, std::strtol(argv[++i], nullptr, 10)));
    } else {
      std::fprintf(stderr, "usage: bench_color [--quick] [--frames N]\n");
      return 2;
    }
  }
  const int runs = quick ? 1 : 5;
  const std::size_t fieldSide = quick ? 64 : 256;
  const std::size_t frameWidth = quick ? 64 : 1920, frameHeight = quick ? 36 : 1080;
  const std::size_t fieldPixels = fieldSide * fieldSide;
  const unsigned allCores = camctl::resolveThreadCount(0);
  const std::vector<float> fieldImage = testFrame(fieldSide, fieldSide, 1);
  const std::vector<float> frame = testFrame(frameWidth, frameHeight, 2);
  std::vector<float> output(std::max(fieldImage.size(), frame.size()));
  const std::vector<Vector3d> heldOut = randomLab(quick ? 200 : 2000, 3);
  std::vector<Check> checks;

  std::printf("# camctl color benchmark%s\n\n", quick ? " (quick smoke run)" : "");
  std::printf("%u hardware threads; medians of %d runs.\n\n", allCores, runs);

  // --- 1. held-out error per camera effect ------------------------------------------------
  const std::string chartPath = "/usr/share/color/argyll/ref/ColorCheckerPassport.cie";
  const camctl::WhiteBalancePresets presets =
      camctl::WhiteBalancePresets::read("/usr/share/darktable/wb_presets.json");
  camctl::CameraSequenceSettings sequence;
  sequence.frames = effectFrames;
  sequence.seed = 1;
  sequence.whiteBalances =
      camctl::ColorCheckerDataset::cameraWhiteBalances(presets, "Canon", "EOS 5D Mark II");
  const camctl::ColorChart chart = camctl::ColorChart::read(chartPath);
  using Sequence = camctl::CameraSettingsSequence;
  std::vector<EffectData> effects;
  for (Sequence::Effect effect : Sequence::kEffects) {
    camctl::ColorCheckerDataset data(chart);
    data.append(Sequence::effectName(effect), Sequence::effectSweep(effect, sequence), 1);
    std::vector<camctl::EvaluationFrame> frames = data.evaluationFrames();
    effects.push_back({std::string(Sequence::effectName(effect)), frames,
                       camctl::KernelEvaluation(frames, 0.5, 1)});
  }
  std::printf(
      "## Held-out CIEDE2000 per camera effect (%s, %zu patches, %zu frames per effect sweep, "
      "50 %% references per frame, seed 1)\n\n",
      chart.name().c_str(), chart.size(), effectFrames);

  struct PeerMethod {
    std::string name;
    Fitter fit;
    bool rbf = false;
  };
  // The RBF's "referenced" error is measured after clustering, on the field's own
  // (merged) references; a cluster's target is the mean of its patches' camera colors.
  const auto clusteredReferenceError = [&](const EffectData& data,
                                           const camctl::RbfKernel& kernel) {
    double worst = 0.0;
    for (std::size_t f = 0; f < data.evaluation.frameCount(); ++f) {
      std::vector<ColorCorrespondence> pairs;
      for (std::size_t i : data.evaluation.referencesOf(f)) {
        pairs.push_back({data.frames[f].referenceLab[i], data.frames[f].cameraLab[i]});
      }
      camctl::ColorFieldSettings settings;
      settings.kernel = kernel;
      const camctl::ColorField field(pairs, settings);
      for (const ColorCorrespondence& reference : field.references()) {
        worst =
            std::max(worst, camctl::deltaE2000(field.apply(reference.source), reference.target));
      }
    }
    return worst;
  };
  std::vector<camctl::RbfKernel> optimalKernels;
  std::vector<PeerMethod> peers;
  // Each kernel's optimum ε, pooled over the six effects (mean held-out ΔE2000).
  std::printf(
      "RBF optimum ε (pooled mean held-out ΔE2000 over the six sweeps; Table 1's ε in "
      "parentheses): ");
  for (camctl::RbfKernel::Shape shape :
       {camctl::RbfKernel::Shape::Shepard, camctl::RbfKernel::Shape::Gaussian,
        camctl::RbfKernel::Shape::InverseQuadric}) {
    const auto pooled = [&](double epsilon) {
      double sum = 0.0;
      for (const EffectData& data : effects) {
        sum += data.evaluation
                   .mean([&](std::size_t f) {
                     return data.evaluation.scoreKernel(f, camctl::RbfKernel(shape, epsilon));
                   })
                   .deltaE2000;
      }
      return sum / static_cast<double>(effects.size());
    };
    const double table1 = camctl::RbfKernel::withDefaultEpsilon(shape).epsilon();
    const std::vector<double> grid = camctl::logGrid(table1 / 100.0, table1 * 30.0, quick ? 9 : 21);
    std::vector<double> scores;
    for (double e : grid) scores.push_back(pooled(e));
    const camctl::EpsilonOptimum optimum = nonZeroOptimum(grid, scores, pooled);
    const std::string name(camctl::RbfKernel::shapeName(shape));
    std::printf("%s %.4g (%.4g)%s", name.c_str(), optimum.epsilon, table1,
                shape == camctl::RbfKernel::Shape::InverseQuadric ? "\n\n" : "; ");
    char label[96];
    std::snprintf(label, sizeof label, "RBF %s, ε = %.3g", name.c_str(), optimum.epsilon);
    peers.push_back({label, rbfFitter(camctl::RbfKernel(shape, optimum.epsilon)), true});
    optimalKernels.push_back(camctl::RbfKernel(shape, optimum.epsilon));
  }
  peers.push_back({"affine, Lab (App. A)", [](std::span<const ColorCorrespondence> pairs) -> Model {
                     const camctl::AffineColorMap map = camctl::AffineColorMap::fit(pairs);
                     return [map](const Vector3d& lab) { return map.apply(lab); };
                   }});
#ifdef CAMCTL_HAVE_OPENCV_CCM
  for (auto shape : {camctl::bench::OpenCvCcm::Linear3x3, camctl::bench::OpenCvCcm::Affine4x3}) {
    peers.push_back(
        {shape == camctl::bench::OpenCvCcm::Linear3x3 ? "OpenCV ccm 3×3" : "OpenCV ccm 4×3",
         [shape](std::span<const ColorCorrespondence> pairs) -> Model {
           const camctl::bench::OpenCvCcm ccm(pairs, shape);
           return [ccm](const Vector3d& lab) { return ccm.apply(lab); };
         }});
  }
#endif
  peers.push_back({"root-polynomial, degree 2 (Finlayson 2015)",
                   [](std::span<const ColorCorrespondence> pairs) -> Model {
                     const camctl::bench::RootPolynomialMap map(pairs);
                     return [map](const Vector3d& lab) { return map.apply(lab); };
                   }});
  peers.push_back({"no correction", [](std::span<const ColorCorrespondence>) -> Model {
                     return [](const Vector3d& lab) { return lab; };
                   }});

  std::printf("| method |");
  for (const EffectData& data : effects) std::printf(" %s mean / p95 |", data.name.c_str());
  std::printf(" referenced mean / max | fit ms/frame |\n|---|");
  for (std::size_t e = 0; e < effects.size() + 2; ++e) std::printf("---:|");
  std::printf("\n");
  std::vector<std::vector<MethodErrors>> results(peers.size());
  for (std::size_t m = 0; m < peers.size(); ++m) {
    std::printf("| %s |", peers[m].name.c_str());
    std::vector<double> referenced;
    double refMax = 0.0, fitSeconds = 0.0;
    std::size_t fits = 0;
    for (const EffectData& data : effects) {
      const MethodErrors errors = evaluate(data, peers[m].fit);
      results[m].push_back(errors);
      std::printf(" %.2f / %.2f |", errors.heldOut.mean, errors.heldOut.p95);
      referenced.push_back(errors.referenced.mean);
      refMax = std::max(refMax, errors.referenced.max);
      fitSeconds += errors.fitSeconds;
      fits += data.evaluation.frameCount();
    }
    double refMean = 0.0;
    for (double r : referenced) refMean += r / static_cast<double>(referenced.size());
    std::printf(" %.3f / %.3f | %.3f |\n", refMean, refMax,
                1e3 * fitSeconds / static_cast<double>(fits));
  }
  std::printf(
      "\n(ΔE2000 of the predicted to the camera's Lab of the held-out patches, all frames of "
      "a sweep pooled; \"referenced\": the same on the reference patches themselves — for the "
      "RBF the patches merged by the clustering (ΔE76 ≤ 1) get their cluster's mean target, "
      "hence the non-zero maximum)\n\n");
  // Best RBF vs each peer, effect by effect.
  {
    std::size_t bestRbf = 0;
    double bestMean = 1e9;
    for (std::size_t m = 0; m < peers.size(); ++m) {
      if (!peers[m].rbf) continue;
      double mean = 0.0;
      for (const MethodErrors& e : results[m]) mean += e.heldOut.mean;
      if (mean < bestMean) {
        bestMean = mean;
        bestRbf = m;
      }
    }
    std::printf("Best RBF kernel (%s) has the lower held-out mean on:",
                peers[bestRbf].name.c_str());
    for (std::size_t m = 0; m < peers.size(); ++m) {
      if (peers[m].rbf) continue;
      int wins = 0;
      for (std::size_t e = 0; e < effects.size(); ++e) {
        if (results[bestRbf][e].heldOut.mean < results[m][e].heldOut.mean) ++wins;
      }
      std::printf(" %d/%zu vs %s;", wins, effects.size(), peers[m].name.c_str());
      if (peers[m].name.starts_with("affine")) {
        checks.push_back(
            {"best RBF kernel's held-out error below affine's on most effects",
             2 * wins > static_cast<int>(effects.size()),
             std::to_string(wins) + "/" + std::to_string(effects.size()) + " effects"});
      }
    }
    std::printf(
        "\n\nReferenced colors after clustering (the field at its merged references), max "
        "ΔE2000 over all frames:");
    double refWorst = 0.0;
    for (std::size_t k = 0; k < optimalKernels.size(); ++k) {
      double worst = 0.0;
      for (const EffectData& data : effects) {
        worst = std::max(worst, clusteredReferenceError(data, optimalKernels[k]));
      }
      std::printf(" %s %.2g;",
                  std::string(camctl::RbfKernel::shapeName(optimalKernels[k].shape())).c_str(),
                  worst);
      refWorst = std::max(refWorst, worst);
    }
    checks.push_back(
        {"referenced colors reproduced to ΔE2000 ≤ 0.5 (after clustering, all kernels)",
         refWorst <= 0.5, format("max %.2g", refWorst)});
    std::printf("\n\n");
  }
#ifndef CAMCTL_HAVE_OPENCV_CCM
  std::printf(
      "(OpenCV ccm: not built — needs OpenCV's mcc module, Debian libopencv-contrib-dev)\n\n");
#endif

  // --- 2. solve time vs n (Fig. 9) ------------------------------------------------------
  std::printf("## Solve time vs number of references (Fig. 9): clustering + Φ + solve, ms\n\n");
  std::printf("| n | shepard | gaussian | invquadric | affine |\n|---:|---:|---:|---:|---:|\n");
  for (std::size_t n : {4u, 8u, 16u, 25u, 50u, 100u, 150u, 200u}) {
    const std::vector<ColorCorrespondence> pairs = references(n, 200 + static_cast<unsigned>(n));
    std::printf("| %zu |", n);
    for (camctl::RbfKernel::Shape shape :
         {camctl::RbfKernel::Shape::Shepard, camctl::RbfKernel::Shape::Gaussian,
          camctl::RbfKernel::Shape::InverseQuadric}) {
      camctl::ColorFieldSettings settings;
      settings.kernel = camctl::RbfKernel::withDefaultEpsilon(shape);
      const double seconds =
          medianSeconds(quick ? 1 : 21, [&] { camctl::ColorField field(pairs, settings); });
      std::printf(" %.4f |", 1e3 * seconds);
      if (n == 100 && shape == camctl::RbfKernel::Shape::Shepard) {
        checks.push_back({"solve for n = 100 ≤ 1 ms (Shepard)", seconds <= 1e-3,
                          format("%.3f ms", 1e3 * seconds)});
      }
    }
    const double affineSeconds =
        medianSeconds(quick ? 1 : 21, [&] { camctl::AffineColorMap::fit(pairs); });
    std::printf(" %.4f |\n", 1e3 * affineSeconds);
  }
  std::printf("\n");

  // --- 3. build and apply on a synthetic camera change ----------------------------------
  std::printf(
      "## Build and apply on a synthetic smooth camera change (tone curve, hue shear, white "
      "balance), Table 1 kernels\n\n");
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

  std::printf("\n## 3D LUT of a 50-reference field (issue 7 item 3)\n\n");
  std::printf(
      "| N | bake ms (%u threads) | max ΔE00 tetrahedral | mean ΔE00 | max ΔE76 | max ΔE00 "
      "trilinear | least-squares fit ms | fit max ΔE00 | fit mean ΔE00 | 1920×1080 float ms, 1 "
      "thread | float ms, %u threads | 8-bit ms, 1 thread | 8-bit ms, %u threads |\n",
      allCores, allCores, allCores);
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  const camctl::ColorField field(references(50, 150));
  const camctl::SrgbTransform directTransform = camctl::srgbTransform(field);
  const std::size_t lutSamples = quick ? 2000 : 50000;
  // The frame as 8-bit RGB (what video and PNGs are): the float frame rounded.
  std::vector<std::uint8_t> frame8(frame.size()), output8(frame.size());
  for (std::size_t i = 0; i < frame.size(); ++i) {
    frame8[i] = static_cast<std::uint8_t>(std::lround(255.0f * frame[i]));
  }
  const int applyRuns = quick ? 1 : 11;
  double bakeNodeSampled33 = 0.0;
  for (int size : {17, 33, 65}) {
    std::optional<camctl::ColorLut3d> lut;
    const double bake = medianSeconds(
        runs, [&] { lut.emplace(camctl::ColorLut3d::bake(field, size, 1.0, allCores)); });
    const camctl::LutError error = camctl::measureLutError(*lut, directTransform, lutSamples);
    const double trilinear = maxTrilinearError(*lut, directTransform, lutSamples);
    const std::span<float> out(output.data(), frame.size());
    const double one = medianSeconds(applyRuns, [&] { lut->applyToSrgb(frame, out, 3, 1); });
    const double all = medianSeconds(applyRuns, [&] { lut->applyToSrgb(frame, out, 3, allCores); });
    const double one8 = medianSeconds(applyRuns, [&] { lut->applyToSrgb8(frame8, output8, 3, 1); });
    const double all8 =
        medianSeconds(applyRuns, [&] { lut->applyToSrgb8(frame8, output8, 3, allCores); });
    // The least-squares fit (what camctl-balance exports); 65³ is left out (tens of
    // seconds: the fit's conjugate gradients run on one thread).
    camctl::LutError fitError;
    double fitSeconds = 0.0;
    if (size <= 33) {
      std::optional<camctl::ColorLut3d> fitted;
      fitSeconds = medianSeconds(quick ? 1 : 3, [&] {
        fitted.emplace(camctl::ColorLut3d::fit(field, size, 1.0, allCores));
      });
      fitError = camctl::measureLutError(*fitted, directTransform, lutSamples);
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
      bakeNodeSampled33 = error.maxDeltaE2000;
      checks.push_back(
          {"33³ LUT vs direct field: max ΔE2000 ≤ 0.5 (least-squares fit, camctl-balance --lut)",
           fitError.maxDeltaE2000 <= 0.5,
           format("%.3f (node-sampled bake %.3f)", fitError.maxDeltaE2000, error.maxDeltaE2000)});
    }
  }
  {
    // Exactly the LUT ColorBalancePass uploads in Lut3d mode at its default size.
    const int size = osgCamCtl::ColorBalancePass::kDefaultLutSize;
    std::optional<camctl::ColorLut3d> lut;
    const double bake = medianSeconds(
        runs, [&] { lut.emplace(osgCamCtl::ColorBalancePass::bakeLut(field, size)); });
    const camctl::LutError error = camctl::measureLutError(*lut, directTransform, lutSamples);
    std::printf(
        "\nColorBalancePass's LUT (ColorBalancePass::bakeLut at its default %d³, node-sampled, "
        "rebaked on every reference change): bake %.1f ms, max ΔE2000 %.3f, mean %.4f vs the "
        "direct field (CPU lookup; the rendered pass output: bench_color_pass).\n",
        size, 1e3 * bake, error.maxDeltaE2000, error.meanDeltaE2000);
    checks.push_back(
        {"ColorBalancePass LUT (bakeLut, default " + std::to_string(size) +
             "³ node-sampled) vs direct field: max ΔE2000 ≤ 0.5",
         error.maxDeltaE2000 <= 0.5,
         format("%.3f (33³ node-sampled would give %.3f)", error.maxDeltaE2000, bakeNodeSampled33) +
             format(", rebake %.1f ms", 1e3 * bake)});
  }

  // --- 4. direct field vs LUT on a 1920×1080 frame ---------------------------------------
  std::printf(
      "\n## Apply a %zux%zu frame: direct field (50 references) vs 3D LUTs, median ms wall "
      "(process CPU ms)\n\n",
      frameWidth, frameHeight);
  std::printf("| path | 1 thread | %u threads |\n|---|---:|---:|\n", allCores);
  {
    const std::span<float> out(output.data(), frame.size());
    const int directRuns = quick ? 1 : 3;
    const auto row = [&](const std::string& name, int count,
                         const std::function<void(unsigned)>& body) {
      const Timing one = medianTiming(count, [&] { body(1); });
      const Timing all = medianTiming(count, [&] { body(allCores); });
      std::printf("| %s | %.2f (%.2f) | %.2f (%.2f) |\n", name.c_str(), 1e3 * one.wall,
                  1e3 * one.cpu, 1e3 * all.wall, 1e3 * all.cpu);
      return all;
    };
    row("direct field, Shepard (eq. 8 per pixel), float", directRuns,
        [&](unsigned threads) { field.applyToSrgb(frame, out, 3, 1.0, threads); });
    for (int size : {33, 65}) {
      const camctl::ColorLut3d lut = camctl::ColorLut3d::bake(field, size, 1.0, allCores);
      const std::string n = std::to_string(size) + "³";
      const Timing floatAll =
          row(n + " LUT, float (ColorLut3d::applyToSrgb)", applyRuns,
              [&](unsigned threads) { lut.applyToSrgb(frame, out, 3, threads); });
      const Timing bytesAll =
          row(n + " LUT, 8-bit (ColorLut3d::applyToSrgb8, prepares its table per call)", applyRuns,
              [&](unsigned threads) { lut.applyToSrgb8(frame8, output8, 3, threads); });
      const camctl::FixedPointLut3d fixed(lut);
      row(n + " LUT, 8-bit (FixedPointLut3d::apply, table prepared once)", applyRuns,
          [&](unsigned threads) { fixed.apply(frame8, output8, 3, threads); });
      const Timing prepare =
          medianTiming(applyRuns, [&] { const camctl::FixedPointLut3d table(lut); });
      std::printf(
          "| %s 8-bit table preparation (FixedPointLut3d constructor) | %.3f (%.3f) | — |\n",
          n.c_str(), 1e3 * prepare.wall, 1e3 * prepare.cpu);
      if (size == 33) {
        checks.push_back(
            {"33³ LUT apply of 1920×1080 ≤ 10 ms on 2 cores (8-bit frame, "
             "ColorLut3d::applyToSrgb8, " +
                 std::to_string(allCores) + " threads)",
             bytesAll.wall <= 10e-3,
             format("%.2f ms wall, ", 1e3 * bytesAll.wall) +
                 format("%.2f ms CPU over the threads (float path %.2f ms wall)",
                        1e3 * bytesAll.cpu, 1e3 * floatAll.wall)});
      }
    }
  }

  // --- 5. checks ---------------------------------------------------------------------------
  std::printf("\n## Issue 7 must-checks\n\n| check | measured | result |\n|---|---|---|\n");
  for (const Check& check : checks) {
    std::printf("| %s | %s | %s |\n", check.what.c_str(), check.measured.c_str(),
                check.pass ? "pass" : "FAIL");
  }
  return 0;
}
