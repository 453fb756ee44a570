// bench_color_epsilon: the kernel and ε optimisation of thesis ch. 5 §2.2 ("Evaluation",
// "Test Results", Fig. 5, Table 1) on synthetic color-checker frames (camctl's camera
// model on the real ColorChecker Passport values and Canon EOS 5D Mark II white-balance
// presets; see tools/make-colorchecker-dataset/README.md).
//
//   bench_color_epsilon [--frames N] [--out DIR] [--chart FILE] [--camera MAKER/MODEL]
//                       [--seed S] [--no-plot] [--condition-limit K]
//
// Datasets: the six single-effect sweeps of Fig. 5 (N frames each) and one random walk of
// all parameters (N frames). In every frame 50 % of the patches (fixed seed) are references
// (reference Lab → camera Lab); the others are predicted and scored by mean ΔE2000 and
// ΔE76. ε is swept per kernel on a log grid and refined (golden section) around the
// optimum, for every frame (Table 1: mean and σ of the per-frame optima) and for every
// dataset's mean curve (Fig. 5). The Gaussian is also run in the other readings of the
// printed eq. 10: exp(−ε r²) and exp(−ε r). --condition-limit K solves ill-conditioned Φ
// with the ridge regularization of ColorFieldSettings::conditionLimit (default 0: exact).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "camctl/sim/ColorCheckerDataset.h"
#include "camctl/sim/EpsilonSearch.h"
#include "camctl/sim/KernelEvaluation.h"
#include "common/CliApp.h"
#include "common/RunTool.h"

namespace {

using camctl::EvaluationScore;
using camctl::KernelEvaluation;
using camctl::RbfKernel;

// One kernel form under test: a name, its Table 1 value (0: none printed), its grid.
struct KernelForm {
  std::string name;
  std::string formula;
  double thesisEpsilon;
  double thesisSigma;
  double lo, hi;
  // φ as ColorField's kernel (preferred), or as a free radial function.
  bool useRbfKernel;
  RbfKernel::Shape shape;
  double (*radial)(double epsilon, double r);
};

double laplacian(double epsilon, double r) {
  return std::exp(-epsilon * r);
}

const std::vector<KernelForm>& forms() {
  static const std::vector<KernelForm> list = {
      {"shepard", "(1+r)^-e", 3.7975, 0.5912, 0.1, 40.0, true, RbfKernel::Shape::Shepard, nullptr},
      {"gaussian", "exp(-(e r)^2)", 0.0846, 0.0187, 1e-3, 1.0, true, RbfKernel::Shape::Gaussian,
       nullptr},
      {"invquadric", "(1-a)/(1+(e r)^2)+a", 0.0690, 0.0289, 1e-3, 2.0, true,
       RbfKernel::Shape::InverseQuadric, nullptr},
      // exp(−ε r²) = exp(−(√ε r)²): the Gaussian kernel at √ε, squared back for the report.
      {"gaussian-eps-r2", "exp(-e r^2)", 0.0846, 0.0187, 1e-6, 1.0, true,
       RbfKernel::Shape::Gaussian, nullptr},
      {"gaussian-eps-r", "exp(-e r)", 0.0846, 0.0187, 1e-3, 10.0, false, RbfKernel::Shape::Gaussian,
       laplacian},
  };
  return list;
}

EvaluationScore frameScore(const KernelEvaluation& evaluation, const KernelForm& form,
                           std::size_t frame, double epsilon) {
  if (!form.useRbfKernel) {
    return evaluation.scoreRadial(frame, [&](double r) { return form.radial(epsilon, r); });
  }
  const double kernelEpsilon = form.name == "gaussian-eps-r2" ? std::sqrt(epsilon) : epsilon;
  return evaluation.scoreKernel(frame, RbfKernel(form.shape, kernelEpsilon));
}

struct Dataset {
  std::string name;
  KernelEvaluation evaluation;
};

struct Stats {
  double mean = 0.0, sigma = 0.0;
  std::size_t edge = 0;  // optima on the grid's edge
};

Stats stats(const std::vector<camctl::EpsilonOptimum>& optima) {
  Stats s;
  for (const auto& o : optima) {
    s.mean += o.epsilon;
    if (!o.interior) ++s.edge;
  }
  s.mean /= static_cast<double>(optima.size());
  for (const auto& o : optima) s.sigma += (o.epsilon - s.mean) * (o.epsilon - s.mean);
  s.sigma = optima.size() > 1 ? std::sqrt(s.sigma / static_cast<double>(optima.size() - 1)) : 0.0;
  return s;
}

std::string fixed(double value, int digits = 4) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

struct Options {
  std::size_t frames = 200;
  std::filesystem::path outDir = "bench-color-epsilon";
  std::string chartPath = "/usr/share/color/argyll/ref/ColorCheckerPassport.cie";
  std::string maker = "Canon", model = "EOS 5D Mark II";
  std::uint32_t seed = 1;
  bool plot = true;
  double conditionLimit = 0.0;
};

// The options; -h prints the generated help and parse() returns nothing (exit 0).
std::optional<Options> parse(int argc, char** argv) {
  using camctl::cli::CliApp;
  Options o;
  CliApp app("bench_color_epsilon",
             "Thesis ch. 5 §2.2 kernel and ε optimisation (Fig. 5, Table 1) on synthetic "
             "color-checker frames.");
  CliApp::addValue(app, "--frames", CliApp::integer(o.frames, 1, 1000000),
                   "frames per dataset (default 200)")
      ->type_name("N");
  std::string outDir = o.outDir.string();
  CliApp::addText(app, "--out", outDir, "output folder (default bench-color-epsilon)")
      ->type_name("DIR");
  CliApp::addText(app, "--chart", o.chartPath,
                  "CGATS chart reference (default: ColorChecker Passport)")
      ->type_name("FILE");
  CliApp::addValue(app, "--camera", CliApp::makerModel(o.maker, o.model),
                   "white-balance presets of this camera (default Canon/EOS 5D Mark II)")
      ->type_name("MAKER/MODEL");
  CliApp::addValue(app, "--seed", CliApp::integer(o.seed, 0, 0xffffffffLL),
                   "random seed (default 1)")
      ->type_name("S");
  CliApp::addValue(
      app, "--condition-limit",
      [&o](const std::string& option, const std::string& text) {
        o.conditionLimit = camctl::cli::parseNumber(option, text);
        if (!(o.conditionLimit == 0.0 || o.conditionLimit >= 1.0))
          camctl::cli::badValue(option, text, "expected 0 or a number >= 1");
      },
      "ridge-regularize Φ above this condition number (default 0: exact)")
      ->type_name("K");
  bool noPlot = false;
  app.add_flag("--no-plot", noPlot, "no gnuplot figure");
  if (!app.parseOrPrintHelp(argc, argv)) return std::nullopt;
  o.outDir = outDir;
  o.plot = !noPlot;
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  return camctl::cli::runTool("bench_color_epsilon", [&] {
    const std::optional<Options> options = parse(argc, argv);
    if (!options) return 0;
    const std::size_t frames = options->frames;
    const std::filesystem::path& outDir = options->outDir;
    const std::string& chartPath = options->chartPath;
    const std::string &maker = options->maker, &model = options->model;
    const std::uint32_t seed = options->seed;
    const bool plot = options->plot;
    const double conditionLimit = options->conditionLimit;
    std::filesystem::create_directories(outDir);

    // --- the datasets -------------------------------------------------------------------
    const camctl::WhiteBalancePresets presets =
        camctl::WhiteBalancePresets::read("/usr/share/darktable/wb_presets.json");
    camctl::CameraSequenceSettings sequence;
    sequence.frames = frames;
    sequence.seed = seed;
    sequence.whiteBalances =
        camctl::ColorCheckerDataset::cameraWhiteBalances(presets, maker, model);
    const camctl::ColorChart chart = camctl::ColorChart::read(chartPath);
    using Sequence = camctl::CameraSettingsSequence;
    std::vector<Dataset> datasets;
    for (Sequence::Effect effect : Sequence::kEffects) {
      camctl::ColorCheckerDataset data(chart);
      data.append(Sequence::effectName(effect), Sequence::effectSweep(effect, sequence), seed);
      datasets.push_back({std::string(Sequence::effectName(effect)),
                          KernelEvaluation(data.evaluationFrames(), 0.5, seed)});
    }
    {
      camctl::ColorCheckerDataset data(chart);
      data.append("walk", Sequence::randomWalk(sequence), seed);
      datasets.push_back({"walk", KernelEvaluation(data.evaluationFrames(), 0.5, seed)});
    }
    const std::size_t effectCount = datasets.size() - 1;
    for (Dataset& dataset : datasets) dataset.evaluation.setConditionLimit(conditionLimit);

    std::cout << "# ch. 5 §2.2 kernel and ε optimisation (Fig. 5, Table 1)\n\n"
              << "chart: " << chart.name() << " (" << chart.size() << " patches, " << chartPath
              << "), camera white balances: " << maker << " " << model << " ("
              << sequence.whiteBalances.size() << " presets), " << frames
              << " frames per dataset, 6 effect sweeps + 1 random walk, 50 % references per"
                 " frame (seed "
              << seed << "), noise shot " << sequence.shotNoise << " read " << sequence.readNoise
              << ", JPEG q" << sequence.jpegQuality << ", Φ solve: "
              << (conditionLimit > 0.0 ? "ridge above condition " + std::to_string(conditionLimit)
                                       : std::string("exact"))
              << "\n\n";

    // --- Fig. 5 curves and per-frame optima ---------------------------------------------
    std::ofstream curves(outDir / "fig5_curves.csv");
    curves << "dataset,kernel,epsilon,epsilon_over_table1,mean_de2000,mean_de76\n";
    std::ofstream optimaCsv(outDir / "fig5_optima.csv");
    optimaCsv << "dataset,kernel,epsilon,epsilon_over_table1,mean_de2000,mean_de76,metric\n";
    std::ofstream baselines(outDir / "fig5_baselines.csv");
    baselines << "dataset,method,mean_de2000,mean_de76\n";

    constexpr int kGrid = 33;
    constexpr int kRefine = 18;
    // perFrame[form][metric]: the optima of all frames (effect datasets; the walk separately)
    const std::size_t formCount = forms().size();
    std::vector<std::vector<camctl::EpsilonOptimum>> perFrame76(formCount), perFrame2000(formCount),
        walk76(formCount), walk2000(formCount);
    // curveOptimum[form][dataset]: optimum of the dataset's mean curve (ΔE76, ΔE2000)
    std::vector<std::vector<camctl::EpsilonOptimum>> curve76(formCount), curve2000(formCount);
    std::vector<std::vector<EvaluationScore>> curveScoreAtOptimum(formCount);
    // The lowest mean ΔE2000 anywhere on the grid, the flat limit ε → 0 included.
    std::vector<std::vector<double>> flatLimit2000(formCount);
    std::vector<EvaluationScore> affine(datasets.size()), identity(datasets.size());

    for (std::size_t d = 0; d < datasets.size(); ++d) {
      const KernelEvaluation& evaluation = datasets[d].evaluation;
      affine[d] = evaluation.mean([&](std::size_t f) { return evaluation.scoreAffine(f); });
      identity[d] = evaluation.mean([&](std::size_t f) { return evaluation.scoreIdentity(f); });
      baselines << datasets[d].name << ",affine," << affine[d].deltaE2000 << ','
                << affine[d].deltaE76 << '\n';
      baselines << datasets[d].name << ",identity," << identity[d].deltaE2000 << ','
                << identity[d].deltaE76 << '\n';
      for (std::size_t k = 0; k < formCount; ++k) {
        const KernelForm& form = forms()[k];
        const std::vector<double> grid = camctl::logGrid(form.lo, form.hi, kGrid);
        // Per-frame scores on the grid (kept to derive the mean curve too).
        std::vector<std::vector<EvaluationScore>> scores(evaluation.frameCount());
        for (std::size_t f = 0; f < evaluation.frameCount(); ++f) {
          for (double e : grid) scores[f].push_back(frameScore(evaluation, form, f, e));
          std::vector<double> s76, s2000;
          for (const auto& s : scores[f]) {
            s76.push_back(s.deltaE76);
            s2000.push_back(s.deltaE2000);
          }
          const auto o76 = camctl::refineNonZeroEpsilon(
              grid, s76, [&](double e) { return frameScore(evaluation, form, f, e).deltaE76; },
              kRefine);
          const auto o2000 = camctl::refineNonZeroEpsilon(
              grid, s2000, [&](double e) { return frameScore(evaluation, form, f, e).deltaE2000; },
              kRefine);
          (d < effectCount ? perFrame76 : walk76)[k].push_back(o76);
          (d < effectCount ? perFrame2000 : walk2000)[k].push_back(o2000);
        }
        std::vector<double> mean76(grid.size(), 0.0), mean2000(grid.size(), 0.0);
        for (std::size_t g = 0; g < grid.size(); ++g) {
          for (std::size_t f = 0; f < scores.size(); ++f) {
            mean76[g] += scores[f][g].deltaE76 / static_cast<double>(scores.size());
            mean2000[g] += scores[f][g].deltaE2000 / static_cast<double>(scores.size());
          }
          curves << datasets[d].name << ',' << form.name << ',' << grid[g] << ','
                 << grid[g] / form.thesisEpsilon << ',' << mean2000[g] << ',' << mean76[g] << '\n';
        }
        const auto meanScore = [&](double e) {
          return evaluation.mean([&](std::size_t f) { return frameScore(evaluation, form, f, e); });
        };
        const auto c76 = camctl::refineNonZeroEpsilon(
            grid, mean76, [&](double e) { return meanScore(e).deltaE76; }, kRefine);
        const auto c2000 = camctl::refineNonZeroEpsilon(
            grid, mean2000, [&](double e) { return meanScore(e).deltaE2000; }, kRefine);
        flatLimit2000[k].push_back(*std::min_element(mean2000.begin(), mean2000.end()));
        curve76[k].push_back(c76);
        curve2000[k].push_back(c2000);
        const EvaluationScore at = meanScore(c76.epsilon);
        curveScoreAtOptimum[k].push_back(at);
        optimaCsv << datasets[d].name << ',' << form.name << ',' << c76.epsilon << ','
                  << c76.epsilon / form.thesisEpsilon << ',' << at.deltaE2000 << ',' << at.deltaE76
                  << ",de76\n";
      }
    }
    curves.close();
    optimaCsv.close();
    baselines.close();

    // --- Table 1 ------------------------------------------------------------------------
    std::cout
        << "## Table 1: optimum ε per kernel (effect sweeps; per-frame optima over all "
        << perFrame76[0].size()
        << " frames, and the optima of the 6 datasets' mean "
           "curves)\n\n"
        << "| kernel | φ(r) | thesis ε | thesis σ | ε (frames, ΔE76) | σ | ε (frames, ΔE2000) | σ "
           "| ε (6 curves, ΔE76) | σ | edge optima | mean ΔE2000 / ΔE76 at curve optima |\n"
        << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t k = 0; k < formCount; ++k) {
      const KernelForm& form = forms()[k];
      const Stats s76 = stats(perFrame76[k]);
      const Stats s2000 = stats(perFrame2000[k]);
      std::vector<camctl::EpsilonOptimum> effectCurves(
          curve76[k].begin(), curve76[k].begin() + static_cast<long>(effectCount));
      const Stats sc = stats(effectCurves);
      double de2000 = 0.0, de76 = 0.0;
      for (std::size_t d = 0; d < effectCount; ++d) {
        de2000 += curveScoreAtOptimum[k][d].deltaE2000 / static_cast<double>(effectCount);
        de76 += curveScoreAtOptimum[k][d].deltaE76 / static_cast<double>(effectCount);
      }
      std::cout << "| " << form.name << " | " << form.formula << " | " << form.thesisEpsilon
                << " | " << form.thesisSigma << " | " << fixed(s76.mean) << " | "
                << fixed(s76.sigma) << " | " << fixed(s2000.mean) << " | " << fixed(s2000.sigma)
                << " | " << fixed(sc.mean) << " | " << fixed(sc.sigma) << " | "
                << s76.edge + s2000.edge << " | " << fixed(de2000, 3) << " / " << fixed(de76, 3)
                << " |\n";
    }
    double affine2000 = 0.0, affine76 = 0.0, identity2000 = 0.0, identity76 = 0.0;
    for (std::size_t d = 0; d < effectCount; ++d) {
      affine2000 += affine[d].deltaE2000 / static_cast<double>(effectCount);
      affine76 += affine[d].deltaE76 / static_cast<double>(effectCount);
      identity2000 += identity[d].deltaE2000 / static_cast<double>(effectCount);
      identity76 += identity[d].deltaE76 / static_cast<double>(effectCount);
    }
    std::cout << "| affine (App. A, Lab) | — | — | — | — | — | — | — | — | — | — | "
              << fixed(affine2000, 3) << " / " << fixed(affine76, 3) << " |\n"
              << "| identity (no correction) | — | — | — | — | — | — | — | — | — | — | "
              << fixed(identity2000, 3) << " / " << fixed(identity76, 3) << " |\n\n";

    // --- per dataset (Fig. 5 panels) -----------------------------------------------------
    std::cout << "## Fig. 5 panels: optimum ε of each dataset's mean curve (ΔE76) and the mean "
                 "ΔE2000 there\n\n| dataset |";
    for (const KernelForm& form : forms()) std::cout << ' ' << form.name << " ε / ΔE2000 |";
    std::cout << " affine ΔE2000 | identity ΔE2000 |\n|---|";
    for (std::size_t k = 0; k < formCount + 2; ++k) std::cout << "---|";
    std::cout << '\n';
    for (std::size_t d = 0; d < datasets.size(); ++d) {
      std::cout << "| " << datasets[d].name << " |";
      for (std::size_t k = 0; k < formCount; ++k) {
        std::cout << ' ' << fixed(curve76[k][d].epsilon) << (curve76[k][d].interior ? "" : "*")
                  << " / " << fixed(curveScoreAtOptimum[k][d].deltaE2000, 3) << " ("
                  << fixed(flatLimit2000[k][d], 3) << ") |";
      }
      std::cout << ' ' << fixed(affine[d].deltaE2000, 3) << " | "
                << fixed(identity[d].deltaE2000, 3) << " |\n";
    }
    std::cout << "\n(* optimum on the edge of the grid; in parentheses the lowest mean ΔE2000 "
                 "anywhere on the grid, the flat limit ε → 0 included)\n\n";
    std::cout << "Random walk, per-frame optima (ΔE76): ";
    for (std::size_t k = 0; k < formCount; ++k) {
      const Stats s = stats(walk76[k]);
      std::cout << forms()[k].name << " " << fixed(s.mean) << " ± " << fixed(s.sigma)
                << (k + 1 < formCount ? "; " : "\n\n");
    }

    // --- gnuplot -------------------------------------------------------------------------
    {
      std::ofstream gp(outDir / "fig5.gp");
      gp << "# Fig. 5-style curves: mean held-out ΔE76 vs ε / ε_Table1 per kernel (thesis ch. 5)\n"
            "set datafile separator ','\n"
            "set terminal pngcairo size 1500,1000 font ',9'\n"
            "set output 'fig5.png'\n"
            "set logscale x\n"
            "set multiplot layout 3,3 title 'held-out mean ΔE76 vs ε / ε(Table 1); "
            "triangles: optima; black: affine'\n";
      for (std::size_t d = 0; d < datasets.size(); ++d) {
        const std::string& n = datasets[d].name;
        gp << "set title '" << n << "'\nset xlabel 'ε / ε_{Table 1}'\nset ylabel 'mean ΔE76'\n"
           << "plot [1e-2:1e2] "
           << "'fig5_curves.csv' using (strcol(1) eq '" << n
           << "' && strcol(2) eq 'shepard' ? $4 : 1/0):6 "
              "with lines lc rgb 'red' title 'Shepard', "
           << "'' using (strcol(1) eq '" << n
           << "' && strcol(2) eq 'gaussian' ? $4 : 1/0):6 "
              "with lines lc rgb 'dark-green' title 'Gaussian', "
           << "'' using (strcol(1) eq '" << n
           << "' && strcol(2) eq 'invquadric' ? $4 : 1/0):6 "
              "with lines lc rgb 'blue' title 'inv. quadric', "
           << "'fig5_optima.csv' using (strcol(1) eq '" << n
           << "' && strcol(2) ne 'gaussian-eps-r2' && strcol(2) ne 'gaussian-eps-r' ? $4 : 1/0):6 "
              "with points pt 9 ps 1.5 lc rgb 'black' notitle, "
           << affine[d].deltaE76 << " with lines dt 2 lc rgb 'black' title 'affine'\n";
      }
      gp << "unset multiplot\n";
    }
    if (plot) {
      const std::string command = "cd '" + outDir.string() + "' && gnuplot fig5.gp";
      if (std::system(command.c_str()) != 0) std::cerr << "bench_color_epsilon: gnuplot failed\n";
    }
    std::cout << "curves: " << (outDir / "fig5_curves.csv").string()
              << ", optima: " << (outDir / "fig5_optima.csv").string()
              << ", plot: " << (outDir / "fig5.gp").string() << (plot ? " → fig5.png" : "") << '\n';
    return 0;
  });
}
