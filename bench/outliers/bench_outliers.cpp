// bench_outliers: replays the sample colors that bench_ar --samples wrote (per frame and
// observed sample: truth masks, frame and digital Lab color, card position) through a
// camctl::ColorTracker, and prints the precision and recall of its step-2 outlier
// decisions (thesis ch. 5 §5.2 step 2) against the truth masks (occluded ∪ highlighted) per
// clip, with the median and the worst over the clips. The colors do not depend on the
// tracker (detection and sampling come first), so a replay with camctl-ar's settings gives
// bench_ar's figures exactly, in milliseconds instead of a re-render of the clip.
// --breakdown sorts the false positives by the rule that flagged them and by how far the
// sample's color really was from its clean true color (clean_delta_e).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "camctl/Error.h"
#include "camctl/ar/ArOptions.h"
#include "camctl/color/ColorTracker.h"
#include "common/CliApp.h"
#include "common/RunTool.h"

namespace {

struct Row {
  int frame = 0;
  std::size_t sample = 0;  // index in the card's sample order (first appearance)
  bool bad = false, touched = false;
  double cleanDeltaE = 0.0;
  Eigen::Vector3d lab, digital;
  Eigen::Vector2d position;
};

struct Clip {
  std::string path;
  std::vector<Row> rows;
  std::vector<Eigen::Vector3d> digital;
  std::vector<Eigen::Vector2d> positions;
  int frames = 0;
};

Clip readClip(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw camctl::Error("samples '" + path + "': cannot read it");
  Clip clip;
  clip.path = path;
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream s(line); std::getline(s, line, ',');) header.push_back(line);
  const auto col = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end())
      throw camctl::Error("samples '" + path + "': no column '" + name +
                          "' (written by bench_ar --samples)");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t cFrame = col("frame"), cId = col("sample"), cOcc = col("occluded"),
                    cHigh = col("highlighted"), cTouch = col("hand_touched"),
                    cClean = col("clean_delta_e"), cL = col("l"), cDl = col("digital_l"),
                    cX = col("x");
  std::map<int, std::size_t> index;  // sample id → index
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    for (std::stringstream s(line); std::getline(s, line, ',');) f.push_back(line);
    if (f.size() != header.size()) throw camctl::Error("samples '" + path + "': short row");
    const auto num = [&](std::size_t c) { return std::stod(f[c]); };
    Row r;
    r.frame = std::stoi(f[cFrame]);
    const int id = std::stoi(f[cId]);
    r.bad = f[cOcc] == "1" || f[cHigh] == "1";
    r.touched = f[cTouch] == "1";
    r.cleanDeltaE = num(cClean);
    r.lab = {num(cL), num(cL + 1), num(cL + 2)};
    r.digital = {num(cDl), num(cDl + 1), num(cDl + 2)};
    r.position = {num(cX), num(cX + 1)};
    const auto [it, added] = index.emplace(id, clip.digital.size());
    if (added) {
      clip.digital.push_back(r.digital);
      clip.positions.push_back(r.position);
    }
    r.sample = it->second;
    clip.frames = std::max(clip.frames, r.frame + 1);
    clip.rows.push_back(r);
  }
  return clip;
}

struct Counts {
  long tp = 0, fp = 0, fn = 0;
  double precision() const { return tp + fp ? 100.0 * tp / (tp + fp) : NAN; }
  double recall() const { return tp + fn ? 100.0 * tp / (tp + fn) : NAN; }
};

// The rule that made a clean sample an outlier, and how far off its color really was.
std::string cause(const camctl::ColorSampleState& s, bool wasOutlier) {
  if (!s.ransacInlier) return "RANSAC (> fixed threshold)";
  if (s.driftOutlier) return "anchor drift";
  const double r = std::isfinite(s.driftResidual) ? s.driftResidual : s.residual;
  if (r > s.threshold) return "adaptive threshold";
  return wasOutlier ? "hysteresis (held)" : "spatial neighbour";
}

std::string cleanBin(double e) {
  return e > 5.0 ? "clean ΔE > 5" : e > 3.0 ? "clean ΔE 3–5" : "clean ΔE < 3";
}

struct Replay {
  Counts step2, ransac;
  std::map<std::string, long> causes;
  std::map<std::string, std::pair<long, long>> rules;  // rule → (true, false) positives
};

Replay replay(const Clip& clip, const camctl::ColorTrackerSettings& settings) {
  camctl::ColorTracker tracker(clip.digital, settings);
  tracker.setSamplePositions(clip.positions);
  Replay out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::size_t next = 0;
  std::vector<int> sinceClear(clip.digital.size(), 1000);  // frames since a clear outlier
  for (int frame = 0; frame < clip.frames; ++frame) {
    const std::size_t begin = next;
    while (next < clip.rows.size() && clip.rows[next].frame == frame) ++next;
    if (begin == next) {  // not detected: camctl-ar skips the frame
      tracker.skipFrame();
      continue;
    }
    std::vector<bool> wasOutlier(clip.digital.size());
    for (std::size_t i = 0; i < wasOutlier.size(); ++i)
      wasOutlier[i] = tracker.samples()[i].observed && !tracker.samples()[i].inlier;
    std::vector<Eigen::Vector3d> colors(clip.digital.size(), Eigen::Vector3d::Constant(nan));
    for (std::size_t k = begin; k < next; ++k) colors[clip.rows[k].sample] = clip.rows[k].lab;
    tracker.update(colors);
    for (std::size_t k = begin; k < next; ++k) {
      const Row& r = clip.rows[k];
      const camctl::ColorSampleState& s = tracker.samples()[r.sample];
      const bool step2 = !s.inlier, rans = !s.ransacInlier;
      out.step2.tp += r.bad && step2;
      out.step2.fp += !r.bad && step2;
      out.step2.fn += r.bad && !step2;
      out.ransac.tp += r.bad && rans;
      out.ransac.fp += !r.bad && rans;
      out.ransac.fn += r.bad && !rans;
      const bool clear = !s.ransacInlier || s.driftOutlier ||
                         (std::isfinite(s.residual) && s.residual > s.threshold);
      sinceClear[r.sample] = clear ? 0 : sinceClear[r.sample] + 1;
      if (step2) {
        std::string rule = cause(s, wasOutlier[r.sample]);
        if (!clear) {
          const int age = sinceClear[r.sample];
          rule += age <= 2   ? " (clear outlier ≤ 2 frames ago)"
                  : age <= 5 ? " (clear 3–5 frames ago)"
                             : " (clear > 5 frames ago)";
        }
        auto& [t, f] = out.rules[rule];
        (r.bad ? t : f) += 1;
      }
      if (!r.bad && step2) {
        ++out.causes[cause(s, wasOutlier[r.sample]) + " | " + cleanBin(r.cleanDeltaE) +
                     (r.touched ? " | hand-touched" : "")];
      }
    }
  }
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty()      ? NAN
         : v.size() % 2 ? v[v.size() / 2]
                        : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  return camctl::cli::runTool("bench_outliers", [&]() -> int {
    std::vector<std::string> files;
    const camctl::ar::ArOptions defaults;
    camctl::ColorTrackerSettings settings;
    settings.adaptiveFactor = defaults.ransacAdaptive;
    settings.anchorSmoothing = defaults.anchorSmoothing;
    settings.hysteresis = defaults.outlierHysteresis;
    bool thesis = false, breakdown = false;
    camctl::cli::CliApp app("bench_outliers",
                            "replays bench_ar --samples dumps through the color tracker (thesis "
                            "ch. 5 §5.2 step 2): outlier precision / recall per clip");
    app.add_option("SAMPLES", files, "bench_ar --samples CSVs")->required()->type_name("CSV...");
    app.add_flag("--thesis", thesis, "step 2 exactly as in the thesis (no extensions)");
    app.add_flag("--breakdown", breakdown, "false positives by rule and true color error");
    camctl::cli::CliApp::addValue(
        app, "--outlier-hold-frames",
        camctl::cli::CliApp::integer(settings.outlierHoldFrames, 1, 1 << 20),
        "ColorTrackerSettings::outlierHoldFrames")
        ->type_name("N");
    camctl::cli::CliApp::addValue(
        app, "--carried-bound", camctl::cli::CliApp::number(settings.carriedBound, 0.0, 100.0),
        "ColorTrackerSettings::carriedBound (× the RANSAC threshold; 0: off)")
        ->type_name("B");
    if (!app.parseOrPrintHelp(argc, argv)) return 0;
    if (thesis) settings.adaptiveFactor = settings.anchorSmoothing = settings.hysteresis = 0.0;
    std::printf("| clip | precision | recall | RANSAC precision | RANSAC recall |\n");
    std::printf("|---|---:|---:|---:|---:|\n");
    std::vector<double> precisions, recalls;
    std::map<std::string, long> causes;
    std::map<std::string, std::pair<long, long>> rules;
    long fp = 0;
    for (const std::string& file : files) {
      const Replay r = replay(readClip(file), settings);
      std::printf("| %s | %.1f %% | %.1f %% | %.1f %% | %.1f %% |\n", file.c_str(),
                  r.step2.precision(), r.step2.recall(), r.ransac.precision(), r.ransac.recall());
      precisions.push_back(r.step2.precision());
      recalls.push_back(r.step2.recall());
      for (const auto& [name, count] : r.causes) causes[name] += count;
      for (const auto& [name, tf] : r.rules) {
        rules[name].first += tf.first;
        rules[name].second += tf.second;
      }
      fp += r.step2.fp;
    }
    std::printf("| **median** | %.1f %% | %.1f %% | | |\n", median(precisions), median(recalls));
    std::printf("| **worst** | %.1f %% | %.1f %% | | |\n",
                *std::min_element(precisions.begin(), precisions.end()),
                *std::min_element(recalls.begin(), recalls.end()));
    const long atLeast =
        std::count_if(precisions.begin(), precisions.end(), [](double p) { return p >= 90.0; });
    std::printf("\nprecision >= 90 %% on %ld of %zu clips\n", atLeast, precisions.size());
    if (breakdown) {
      std::printf("\n| outliers (all clips): rule | true positives | false positives |\n");
      std::printf("|---|---:|---:|\n");
      for (const auto& [name, tf] : rules)
        std::printf("| %s | %ld | %ld |\n", name.c_str(), tf.first, tf.second);
      std::printf("\n| false positives (all clips): rule | true color | share |\n|---|---:|\n");
      std::vector<std::pair<long, std::string>> sorted;
      for (const auto& [name, count] : causes) sorted.emplace_back(count, name);
      std::sort(sorted.rbegin(), sorted.rend());
      for (const auto& [count, name] : sorted)
        std::printf("| %s | %ld (%.1f %%) |\n", name.c_str(), count, 100.0 * count / fp);
    }
    return 0;
  });
}
