// Section 1 of bench_color: held-out CIEDE2000 (mean and 95th percentile) per camera
// effect on the color-checker dataset of bench_color_epsilon (ColorChecker Passport
// through the camera model, 50 % of the patches references per frame) — the normalized RBF
// field with each kernel at its optimum ε (found here, pooled over the six effects), the
// affine regression (Appendix A), OpenCV's ccm 3×3 and 4×3 (with the mcc module), a
// degree-2 root-polynomial correction (ColorPeers.h) and no correction — plus each
// method's error on the referenced colors.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "ColorBenchSections.h"
#include "ColorPeers.h"
#include "camctl/color/AffineColorMap.h"
#include "camctl/color/ColorField.h"
#include "camctl/color/DeltaE.h"
#include "camctl/sim/ColorChart.h"
#include "camctl/sim/ColorCheckerDataset.h"
#include "camctl/sim/EpsilonSearch.h"
#include "camctl/sim/KernelEvaluation.h"
#include "camctl/sim/WhiteBalancePresets.h"

namespace camctl::bench {

namespace {

using Eigen::Vector3d;

struct EffectData {
  std::string name;
  std::vector<EvaluationFrame> frames;
  KernelEvaluation evaluation;
};

// Predicts camera Lab from reference Lab, fitted to one frame's references.
using Model = std::function<Vector3d(const Vector3d&)>;
using Fitter = std::function<Model(std::span<const ColorCorrespondence>)>;

struct PeerMethod {
  std::string name;
  Fitter fit;
  bool rbf = false;
};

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

std::vector<ColorCorrespondence> referencePairs(const EffectData& data, std::size_t f) {
  std::vector<ColorCorrespondence> pairs;
  for (std::size_t i : data.evaluation.referencesOf(f)) {
    pairs.push_back({data.frames[f].referenceLab[i], data.frames[f].cameraLab[i]});
  }
  return pairs;
}

MethodErrors evaluate(const EffectData& data, const Fitter& fit) {
  std::vector<double> heldOut, referenced;
  double seconds = 0.0;
  for (std::size_t f = 0; f < data.evaluation.frameCount(); ++f) {
    const EvaluationFrame& frame = data.frames[f];
    const std::vector<ColorCorrespondence> pairs = referencePairs(data, f);
    const auto start = std::chrono::steady_clock::now();
    const Model model = fit(pairs);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (std::size_t i : data.evaluation.heldOutOf(f)) {
      heldOut.push_back(deltaE2000(model(frame.referenceLab[i]), frame.cameraLab[i]));
    }
    for (std::size_t i : data.evaluation.referencesOf(f)) {
      referenced.push_back(deltaE2000(model(frame.referenceLab[i]), frame.cameraLab[i]));
    }
  }
  return {summarize(std::move(heldOut)), summarize(std::move(referenced)), seconds};
}

// The RBF's "referenced" error is measured after clustering, on the field's own (merged)
// references; a cluster's target is the mean of its patches' camera colors.
double clusteredReferenceError(const EffectData& data, const RbfKernel& kernel) {
  double worst = 0.0;
  for (std::size_t f = 0; f < data.evaluation.frameCount(); ++f) {
    ColorFieldSettings settings;
    settings.kernel = kernel;
    const ColorField field(referencePairs(data, f), settings);
    for (const ColorCorrespondence& reference : field.references()) {
      worst = std::max(worst, deltaE2000(field.apply(reference.source), reference.target));
    }
  }
  return worst;
}

Fitter rbfFitter(const RbfKernel& kernel) {
  return [kernel](std::span<const ColorCorrespondence> pairs) -> Model {
    ColorFieldSettings settings;
    settings.kernel = kernel;
    auto field = std::make_shared<ColorField>(pairs, settings);
    return [field](const Vector3d& lab) { return field->apply(lab); };
  };
}

// One sweep per camera effect of CameraSettingsSequence, each its own data set.
std::vector<EffectData> makeEffects(const ColorBenchRun& run, const ColorChart& chart) {
  const WhiteBalancePresets presets =
      WhiteBalancePresets::read("/usr/share/darktable/wb_presets.json");
  CameraSequenceSettings sequence;
  sequence.frames = run.effectFrames;
  sequence.seed = 1;
  sequence.whiteBalances =
      ColorCheckerDataset::cameraWhiteBalances(presets, "Canon", "EOS 5D Mark II");
  using Sequence = CameraSettingsSequence;
  std::vector<EffectData> effects;
  for (Sequence::Effect effect : Sequence::kEffects) {
    ColorCheckerDataset data(chart);
    data.append(Sequence::effectName(effect), Sequence::effectSweep(effect, sequence), 1);
    std::vector<EvaluationFrame> frames = data.evaluationFrames();
    effects.push_back(
        {std::string(Sequence::effectName(effect)), frames, KernelEvaluation(frames, 0.5, 1)});
  }
  return effects;
}

// Each kernel at its optimum ε, pooled over the effects (mean held-out ΔE2000); prints
// the optima.
std::vector<RbfKernel> optimalKernels(const ColorBenchRun& run,
                                      const std::vector<EffectData>& effects) {
  std::printf(
      "RBF optimum ε (pooled mean held-out ΔE2000 over the six sweeps; Table 1's ε in "
      "parentheses): ");
  std::vector<RbfKernel> kernels;
  for (RbfKernel::Shape shape :
       {RbfKernel::Shape::Shepard, RbfKernel::Shape::Gaussian, RbfKernel::Shape::InverseQuadric}) {
    const auto pooled = [&](double epsilon) {
      double sum = 0.0;
      for (const EffectData& data : effects) {
        sum += data.evaluation
                   .mean([&](std::size_t f) {
                     return data.evaluation.scoreKernel(f, RbfKernel(shape, epsilon));
                   })
                   .deltaE2000;
      }
      return sum / static_cast<double>(effects.size());
    };
    const double table1 = RbfKernel::withDefaultEpsilon(shape).epsilon();
    const std::vector<double> grid = logGrid(table1 / 100.0, table1 * 30.0, run.quick ? 9 : 21);
    std::vector<double> scores;
    for (double e : grid) scores.push_back(pooled(e));
    const EpsilonOptimum optimum = refineNonZeroEpsilon(grid, scores, pooled, 12);
    std::printf("%s %.4g (%.4g)%s", std::string(RbfKernel::shapeName(shape)).c_str(),
                optimum.epsilon, table1, shape == RbfKernel::Shape::InverseQuadric ? "\n\n" : "; ");
    kernels.push_back(RbfKernel(shape, optimum.epsilon));
  }
  return kernels;
}

// The RBF at each optimal kernel, then the peers.
std::vector<PeerMethod> methods(const std::vector<RbfKernel>& kernels) {
  std::vector<PeerMethod> peers;
  for (const RbfKernel& kernel : kernels) {
    char label[96];
    std::snprintf(label, sizeof label, "RBF %s, ε = %.3g",
                  std::string(RbfKernel::shapeName(kernel.shape())).c_str(), kernel.epsilon());
    peers.push_back({label, rbfFitter(kernel), true});
  }
  peers.push_back({"affine, Lab (App. A)", [](std::span<const ColorCorrespondence> pairs) -> Model {
                     const AffineColorMap map = AffineColorMap::fit(pairs);
                     return [map](const Vector3d& lab) { return map.apply(lab); };
                   }});
#ifdef CAMCTL_HAVE_OPENCV_CCM
  for (auto shape : {OpenCvCcm::Linear3x3, OpenCvCcm::Affine4x3}) {
    peers.push_back({shape == OpenCvCcm::Linear3x3 ? "OpenCV ccm 3×3" : "OpenCV ccm 4×3",
                     [shape](std::span<const ColorCorrespondence> pairs) -> Model {
                       const OpenCvCcm ccm(pairs, shape);
                       return [ccm](const Vector3d& lab) { return ccm.apply(lab); };
                     }});
  }
#endif
  peers.push_back({"root-polynomial, degree 2 (Finlayson 2015)",
                   [](std::span<const ColorCorrespondence> pairs) -> Model {
                     const RootPolynomialMap map(pairs);
                     return [map](const Vector3d& lab) { return map.apply(lab); };
                   }});
  peers.push_back({"no correction", [](std::span<const ColorCorrespondence>) -> Model {
                     return [](const Vector3d& lab) { return lab; };
                   }});
  return peers;
}

// The table: per method, each effect's held-out mean / p95, the referenced error and the
// fit time. Returns each method's errors per effect.
std::vector<std::vector<MethodErrors>> printErrorTable(const std::vector<PeerMethod>& peers,
                                                       const std::vector<EffectData>& effects) {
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
  return results;
}

// Best RBF vs each peer, effect by effect.
void printBestRbfWins(ColorBenchRun& run, const std::vector<PeerMethod>& peers,
                      const std::vector<std::vector<MethodErrors>>& results,
                      std::size_t effectCount) {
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
  std::printf("Best RBF kernel (%s) has the lower held-out mean on:", peers[bestRbf].name.c_str());
  for (std::size_t m = 0; m < peers.size(); ++m) {
    if (peers[m].rbf) continue;
    int wins = 0;
    for (std::size_t e = 0; e < effectCount; ++e) {
      if (results[bestRbf][e].heldOut.mean < results[m][e].heldOut.mean) ++wins;
    }
    std::printf(" %d/%zu vs %s;", wins, effectCount, peers[m].name.c_str());
    if (peers[m].name.starts_with("affine")) {
      run.checks.push_back({"best RBF kernel's held-out error below affine's on most effects",
                            2 * wins > static_cast<int>(effectCount),
                            std::to_string(wins) + "/" + std::to_string(effectCount) + " effects"});
    }
  }
}

// The referenced colors after clustering, per kernel.
void printClusteredReferenceErrors(ColorBenchRun& run, const std::vector<RbfKernel>& kernels,
                                   const std::vector<EffectData>& effects) {
  std::printf(
      "\n\nReferenced colors after clustering (the field at its merged references), max "
      "ΔE2000 over all frames:");
  double refWorst = 0.0;
  for (const RbfKernel& kernel : kernels) {
    double worst = 0.0;
    for (const EffectData& data : effects) {
      worst = std::max(worst, clusteredReferenceError(data, kernel));
    }
    std::printf(" %s %.2g;", std::string(RbfKernel::shapeName(kernel.shape())).c_str(), worst);
    refWorst = std::max(refWorst, worst);
  }
  run.checks.push_back(
      {"referenced colors reproduced to ΔE2000 ≤ 0.5 (after clustering, all kernels)",
       refWorst <= 0.5, format("max %.2g", refWorst)});
  std::printf("\n\n");
}

}  // namespace

void printHeldOutErrors(ColorBenchRun& run) {
  const ColorChart chart = ColorChart::read("/usr/share/color/argyll/ref/ColorCheckerPassport.cie");
  const std::vector<EffectData> effects = makeEffects(run, chart);
  std::printf(
      "## Held-out CIEDE2000 per camera effect (%s, %zu patches, %zu frames per effect sweep, "
      "50 %% references per frame, seed 1)\n\n",
      chart.name().c_str(), chart.size(), run.effectFrames);
  const std::vector<RbfKernel> kernels = optimalKernels(run, effects);
  const std::vector<PeerMethod> peers = methods(kernels);
  const std::vector<std::vector<MethodErrors>> results = printErrorTable(peers, effects);
  printBestRbfWins(run, peers, results, effects.size());
  printClusteredReferenceErrors(run, kernels, effects);
#ifndef CAMCTL_HAVE_OPENCV_CCM
  std::printf(
      "(OpenCV ccm: not built — needs OpenCV's mcc module, Debian libopencv-contrib-dev)\n\n");
#endif
}

}  // namespace camctl::bench
