// bench_ar: the figures of the AR application (thesis ch. 5 §5, Fig. 26–28) on a sample
// video of camctl-make-sample-video against its ground truth (VIDEO.truth.csv):
//  - color: per-pixel ΔE2000 between the rendered object balanced by rbf / affine / none
//    and the same (unbalanced) rendering passed through the video's true camera transfer
//    (camctl::CameraColorModel::transferSrgb with the frame's CameraSettings), mean and
//    95th percentile over the object's pixels in all frames where it is shown; rbf both as
//    camctl-ar composited it (ColorBalancePass's 8-bit output, LUT or per-pixel field) and
//    as the float field on the CPU;
//  - outliers: precision and recall of the tracker's outlier decisions against the truth
//    masks (occluded ∪ highlighted samples) — RANSAC (step 2) and the final reference set
//    (steps 2–3: not a trusted inlier);
//  - tracking: detection rate over the frames where the marker is visible, detections where
//    it is not, and (for a planar target, --target) the corner error in pixels against the
//    truth's c0x..c3y; run it on a clip of another image to count false detections;
//  - speed: end-to-end frames per second (decode, pipeline, encode to a temporary file)
//    with the per-stage breakdown, serially here (beside the evaluation), then as camctl-ar
//    runs it (camctl::ar::runAr: decode → locate → compose → encode in four threads) with
//    fps, CPU ms per frame over all threads and each pipeline thread's busy time.
// The balanced colors are evaluated on the CPU with the same camctl::ColorField and
// AffineColorMap that ColorBalancePass and camctl-ar use, from one extra unbalanced render
// per frame (outside the timed path).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <osg/Notify>
#include <osgDB/WriteFile>

#include "camctl/AtomicOutput.h"
#include "camctl/Error.h"
#include "camctl/ar/ArPipeline.h"
#include "camctl/ar/ArRunner.h"
#include "camctl/ar/ObjectRenderer.h"
#include "camctl/ar/TargetTracker.h"
#include "camctl/color/ColorSpace.h"
#include "camctl/color/DeltaE.h"
#include "camctl/sim/CameraColorModel.h"
#include "common/CameraIntrinsics.h"
#include "common/CliApp.h"
#include "common/MarkerCard.h"
#include "common/PlanarTarget.h"
#include "common/RunTool.h"
#include "common/ToyModel.h"
#include "common/ValueParsers.h"
#include "common/VideoFileReader.h"
#include "common/VideoFileWriter.h"

namespace fs = std::filesystem;
using namespace camctl::ar;

namespace {

using Clock = std::chrono::steady_clock;

struct Truth {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw camctl::Error("truth: no column '" + name + "'");
    return static_cast<std::size_t>(it - header.begin());
  }
  double number(std::size_t row, const std::string& name) const {
    return std::stod(rows[row][column(name)]);
  }
  std::set<int> ids(std::size_t row, const std::string& name) const {
    std::set<int> out;
    std::stringstream stream(rows[row][column(name)]);
    for (std::string id; std::getline(stream, id, ';');)
      if (!id.empty()) out.insert(std::stoi(id));
    return out;
  }
};

Truth readTruth(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw camctl::Error("truth '" + path + "': cannot read it");
  Truth truth;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream stream(line);
    for (std::string field; std::getline(stream, field, ',');) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    if (truth.header.empty())
      truth.header = fields;
    else
      truth.rows.push_back(fields);
  }
  return truth;
}

// The field of a truth column, "" where the clip has no such column.
std::string rows(const Truth& truth, std::size_t row, const std::string& name) {
  const auto it = std::find(truth.header.begin(), truth.header.end(), name);
  if (it == truth.header.end()) return {};
  return truth.rows[row][static_cast<std::size_t>(it - truth.header.begin())];
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return NAN;
  const std::size_t k = std::min(values.size() - 1, static_cast<std::size_t>(p * values.size()));
  std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
  return values[k];
}

double mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  return values.empty() ? NAN : sum / values.size();
}

struct SpeedRun {
  RunSummary summary;
  double cpuMsPerFrame() const {
    return summary.frames > 0 ? 1000.0 * summary.loopCpuSeconds / summary.frames : 0.0;
  }
  double loopFps() const {
    return summary.loopSeconds > 0.0 ? summary.frames / summary.loopSeconds : 0.0;
  }
};

// camctl-ar's own run (runAr, its threads and video I/O) on `options`, its output removed.
SpeedRun runLikeCamctlAr(const ArOptions& options) {
  SpeedRun run{runAr(options, nullptr)};
  std::error_code ignored;
  fs::remove(options.output, ignored);
  return run;
}

void printSpeedRuns(const std::vector<SpeedRun>& runs) {
  std::printf(
      "camctl-ar end to end (runAr: decode → locate → compose → encode, four threads):\n\n"
      "| run | fps (frame loop) | fps (with start-up) | CPU ms per frame, all threads | "
      "locate busy ms | compose busy ms |\n|---|---:|---:|---:|---:|---:|\n");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunSummary& s = runs[i].summary;
    const double n = std::max(s.frames, 1);
    std::printf("| %zu | %.1f | %.1f | %.1f | %.1f | %.1f |\n", i + 1, runs[i].loopFps(),
                s.seconds > 0 ? s.frames / s.seconds : 0.0, runs[i].cpuMsPerFrame(),
                1000.0 * s.locateThread.busySeconds / n, 1000.0 * s.composeThread.busySeconds / n);
  }
  std::vector<SpeedRun> sorted = runs;
  std::sort(sorted.begin(), sorted.end(),
            [](const SpeedRun& a, const SpeedRun& b) { return a.loopFps() < b.loopFps(); });
  const SpeedRun& median = sorted[sorted.size() / 2];
  const StageTimes& t = median.summary.meanTimes;
  std::printf(
      "\nmedian run: %.1f fps, %.1f ms CPU per frame; stage wall ms per frame (threads "
      "overlap): decode %.2f, detect + pose %.2f, sample %.2f, track %.2f, field %.2f, render + "
      "balance %.2f, composite %.2f, encode %.2f\n",
      median.loopFps(), median.cpuMsPerFrame(), t.decode, t.detect, t.sample, t.track, t.field,
      t.render, t.composite, t.encode);
}

void machineCheck() {
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) < 0) load[0] = -1;
  std::printf("machine: %u hardware threads, load average %.2f\n\n",
              std::thread::hardware_concurrency(), load[0]);
}

}  // namespace

int main(int argc, char** argv) {
  if (!std::getenv("OSG_NOTIFY_LEVEL")) osg::setNotifyLevel(osg::WARN);
  camctl::ar::keepFrameBuffersInTheHeap();  // as camctl-ar's main() does
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  return camctl::cli::runTool("bench_ar", [&]() -> int {
    std::string video, samplesCsv, target,
        cardPath = std::string(CAMCTL_SOURCE_DIR) + "/media/marker/card.json";
    double targetWidth = 0.21;
    int targetSamples = camctl::common::PlanarTargetSettings{}.maxSamples;
    bool akaze = false;
    int maxFrames = 0, renderSize = 256, pixelStride = 2, lutSize = ArOptions{}.lutSize;
    double threshold = camctl::RansacAffineSettings{}.threshold;
    const ArOptions defaults;
    double adaptive = defaults.ransacAdaptive, anchor = defaults.anchorSmoothing,
           hysteresis = defaults.outlierHysteresis;
    camctl::cli::CliApp app("bench_ar",
                            "the AR figures of thesis ch. 5 §5 on a sample video with ground truth "
                            "(VIDEO.mp4.truth.csv from camctl-make-sample-video)");
    app.add_option("VIDEO", video, "the sample video")->type_name("VIDEO.mp4");
    app.add_option("--card", cardPath, "the marker card")->type_name("CARD.json");
    app.add_option("--target", target, "a planar target instead of the card")->type_name("IMAGE");
    camctl::cli::CliApp::addValue(app, "--target-width",
                                  camctl::cli::CliApp::number(targetWidth, 0.001, 10.0),
                                  "the target's width, metres (default 0.21)")
        ->type_name("M");
    camctl::cli::CliApp::addValue(app, "--target-samples",
                                  camctl::cli::CliApp::integer(targetSamples, 4, 5000),
                                  "the target's color samples (default 200)")
        ->type_name("N");
    camctl::cli::CliApp::addValue(
        app, "--features",
        [&](const std::string& option, const std::string& text) {
          akaze = camctl::cli::parseChoice(option, text, {"orb", "akaze"}) == "akaze";
        },
        "the target's features (default orb)")
        ->type_name("orb|akaze");
    camctl::cli::CliApp::addValue(
        app, "--frames", camctl::cli::CliApp::integer(maxFrames, 1, 100000), "at most N frames")
        ->type_name("N");
    camctl::cli::CliApp::addValue(app, "--render-size",
                                  camctl::cli::CliApp::integer(renderSize, 16, 4096),
                                  "object render window, pixels")
        ->type_name("N");
    camctl::cli::CliApp::addValue(app, "--lut-size", camctl::cli::CliApp::integer(lutSize, 0, 129),
                                  "rbf LUT size")
        ->type_name("N");
    camctl::cli::CliApp::addValue(app, "--threshold",
                                  camctl::cli::CliApp::number(threshold, 0.5, 100.0),
                                  "RANSAC threshold, ΔE76")
        ->type_name("DE");
    camctl::cli::CliApp::addValue(app, "--adaptive",
                                  camctl::cli::CliApp::number(adaptive, 0.0, 100.0),
                                  "adaptive threshold K")
        ->type_name("K");
    camctl::cli::CliApp::addValue(app, "--anchor", camctl::cli::CliApp::number(anchor, 0.0, 1.0),
                                  "anchor smoothing A")
        ->type_name("A");
    camctl::cli::CliApp::addValue(app, "--hysteresis",
                                  camctl::cli::CliApp::number(hysteresis, 0.0, 1.0),
                                  "outlier hysteresis H")
        ->type_name("H");
    int speedRuns = 1;
    camctl::cli::CliApp::addValue(app, "--speed-runs",
                                  camctl::cli::CliApp::integer(speedRuns, 0, 50),
                                  "camctl-ar end-to-end runs after the evaluation (default 1; 0: "
                                  "none)")
        ->type_name("N");
    bool thesis = false;
    app.add_flag("--thesis", thesis, "step 2 exactly as in the thesis (no extensions)");
    camctl::cli::CliApp::addValue(app, "--pixel-stride",
                                  camctl::cli::CliApp::integer(pixelStride, 1, 64),
                                  "pixel stride of the color error")
        ->type_name("K");
    app.add_option("--samples", samplesCsv,
                   "writes one row per frame and observed sample: truth masks, tracker "
                   "decisions, RANSAC residual, the sample's distance to its clean true color, "
                   "its frame and digital Lab colors and its position on the card (enough to "
                   "replay the tracker: bench_outliers)")
        ->type_name("CSV");
    if (!app.parseOrPrintHelp(argc, argv)) return 0;
    if (thesis) adaptive = anchor = hysteresis = 0.0;
    if (video.empty()) throw camctl::Error("missing VIDEO.mp4 (see --help)");
    const Truth truth = readTruth(video + ".truth.csv");
    camctl::common::PlanarTargetSettings targetSettings;
    targetSettings.maxSamples = targetSamples;
    const camctl::common::MarkerCard card =
        target.empty() ? camctl::common::MarkerCard::load(cardPath)
                       : camctl::common::PlanarTarget::load(target, targetWidth, targetSettings);
    // camctl-ar's own video I/O (FFmpeg through common/VideoFileReader and VideoFileWriter).
    camctl::common::VideoFileReader reader(video);
    camctl::common::VideoFrame decoded;
    if (!reader.read(decoded)) throw camctl::Error("video '" + video + "': cannot decode it");
    cv::Mat frame = decoded.bgr;
    camctl::common::CameraIntrinsics k;
    k.width = frame.cols;
    k.height = frame.rows;
    k.fx = truth.number(0, "fx");
    k.fy = truth.number(0, "fy");
    k.cx = truth.number(0, "cx");
    k.cy = truth.number(0, "cy");
    osg::ref_ptr<osg::MatrixTransform> model = new osg::MatrixTransform;
    model->addChild(camctl::common::makeToyModel());
    ArPipelineSettings settings;
    settings.balance = BalanceMode::Rbf;
    settings.renderSize = renderSize;
    settings.lutSize = lutSize;
    settings.tracker.ransac.threshold = threshold;
    settings.tracker.adaptiveFactor = adaptive;
    settings.tracker.minThreshold =
        std::min(camctl::ColorTrackerSettings{}.minThreshold, threshold);
    settings.tracker.anchorSmoothing = anchor;
    settings.tracker.hysteresis = hysteresis;
    std::unique_ptr<PoseSource> source;
    int targetFeatures = 0;
    if (!target.empty()) {
      TargetTrackerSettings trackerSettings;
      trackerSettings.features = akaze ? FeatureType::Akaze : FeatureType::Orb;
      auto tracker = std::make_unique<TargetTracker>(card, trackerSettings);
      targetFeatures = tracker->targetFeatures();
      source = std::move(tracker);
    } else {
      source = std::make_unique<MarkerDetector>(card, settings.detector);
    }
    ArPipeline pipeline(card, std::move(source), model.get(), k, settings);
    // Encoded as camctl-ar does by default (H.264) into a temporary that is never kept.
    camctl::AtomicOutput encoded(fs::temp_directory_path() /
                                 ("bench_ar_" + std::to_string(getpid()) + ".mp4"));
    camctl::common::VideoEncoding encoding;
    encoding.preset = ArOptions{}.preset;
    camctl::common::VideoFileWriter writer(encoded, 30.0, pipeline.outputSize(), encoding);
    const camctl::CameraColorModel cameraModel;
    std::ofstream samplesOut;
    if (!samplesCsv.empty()) {
      samplesOut.open(samplesCsv);
      if (!samplesOut) throw camctl::Error("samples '" + samplesCsv + "': cannot write it");
      samplesOut
          << "frame,sample,region,occluded,highlighted,hand_touched,ransac_inlier,inlier,"
             "trusted,comeback,threshold,residual,drift_residual,clean_delta_e,l,a,b,digital_l,"
             "digital_a,digital_b,x,y\n";
    }

    std::vector<double> errRbf, errRendered, errAffine, errNone;
    long tpRansac = 0, fpRansac = 0, fnRansac = 0, tpFinal = 0, fpFinal = 0, fnFinal = 0;
    long tpStep2 = 0, fpStep2 = 0, fnStep2 = 0;
    int visibleFrames = 0, detectedVisible = 0, detectedInvisible = 0, frames = 0, shown = 0;
    int detectedAll = 0;
    std::vector<double> cornerErrors;  // per detected, visible frame: mean over the 4 corners
    double cornerMax = 0.0, featureSum = 0.0, inlierSum = 0.0;
    StageTimes sum;
    double wallMs = 0.0;
    const std::clock_t cpuStart = std::clock();  // all threads of the process
    cv::Mat output;
    double decodeMs = 0.0;
    while (!frame.empty() && (maxFrames == 0 || frames < maxFrames)) {
      const std::size_t row = static_cast<std::size_t>(frames);
      if (row >= truth.rows.size()) throw camctl::Error("truth has fewer rows than the video");
      auto start = Clock::now();
      FrameReport report = pipeline.process(frame, output);
      auto encodeStart = Clock::now();
      writer.write(output);
      report.times.encode =
          std::chrono::duration<double, std::milli>(Clock::now() - encodeStart).count();
      report.times.decode = decodeMs;
      wallMs += decodeMs + std::chrono::duration<double, std::milli>(Clock::now() - start).count();
      sum += report.times;

      // Tracking and outliers against the truth masks.
      const bool visible = truth.number(row, "marker_visible") > 0.5;
      visibleFrames += visible;
      detectedVisible += visible && report.detected;
      detectedInvisible += !visible && report.detected;
      detectedAll += report.detected;
      if (report.detected) {
        featureSum += report.pose.features;
        inlierSum += report.pose.inliers;
      }
      if (visible && report.detected && !rows(truth, row, "c0x").empty()) {
        double frameError = 0.0;
        for (int c = 0; c < 4; ++c) {
          const std::string i = std::to_string(c);
          const Eigen::Vector2d want(truth.number(row, "c" + i + "x"),
                                     truth.number(row, "c" + i + "y"));
          const double e = (report.corners[c] - want).norm();
          frameError += e / 4.0;
          cornerMax = std::max(cornerMax, e);
        }
        cornerErrors.push_back(frameError);
      }
      if (report.detected) {
        std::set<int> corrupt = truth.ids(row, "occluded_samples");
        const std::set<int> highlighted = truth.ids(row, "highlighted_samples");
        corrupt.insert(highlighted.begin(), highlighted.end());
        const std::set<int> touched = truth.ids(row, "hand_touched_samples");
        const auto& samples = pipeline.tracker().samples();
        const camctl::CameraSettings camera =
            camctl::CameraSettings::fromCsv(truth.header, truth.rows[row], video + ".truth.csv");
        const double illumination = truth.number(row, "illumination");
        for (std::size_t i = 0; i < samples.size(); ++i) {
          if (!samples[i].observed) continue;
          const int id = card.samples()[i].id;
          const bool bad = corrupt.count(id) > 0;
          if (samplesOut.is_open()) {
            // The sample's clean color: its digital color through the true transfer.
            const Eigen::Vector3d clean = camctl::srgbToLab(
                cameraModel.transferSrgb(card.samples()[i].srgb / 255.0, camera, illumination));
            samplesOut << frames << ',' << id << ',' << card.samples()[i].region << ','
                       << truth.ids(row, "occluded_samples").count(id) << ','
                       << highlighted.count(id) << ',' << touched.count(id) << ','
                       << samples[i].ransacInlier << ',' << samples[i].inlier << ','
                       << samples[i].trusted << ',' << samples[i].comeback << ','
                       << pipeline.tracker().lastFrame().threshold << ',' << samples[i].residual
                       << ',' << samples[i].driftResidual << ','
                       << (samples[i].frameColor - clean).norm();
            const Eigen::Vector3d& lab = samples[i].frameColor;
            const Eigen::Vector3d& digital = pipeline.tracker().digitalColors()[i];
            const Eigen::Vector2d& at = card.samples()[i].position;
            samplesOut << std::setprecision(17) << ',' << lab.x() << ',' << lab.y() << ','
                       << lab.z() << ',' << digital.x() << ',' << digital.y() << ',' << digital.z()
                       << ',' << at.x() << ',' << at.y() << std::setprecision(6) << '\n';
          }
          const bool ransacOutlier = !samples[i].ransacInlier;
          const bool finalOutlier = !samples[i].trusted;
          const bool step2Outlier = !samples[i].inlier;
          tpStep2 += bad && step2Outlier;
          fpStep2 += !bad && step2Outlier;
          fnStep2 += bad && !step2Outlier;
          tpRansac += bad && ransacOutlier;
          fpRansac += !bad && ransacOutlier;
          fnRansac += bad && !ransacOutlier;
          tpFinal += bad && finalOutlier;
          fpFinal += !bad && finalOutlier;
          fnFinal += bad && !finalOutlier;
        }
      }

      // Color accuracy of the shown object against the true camera transfer.
      if (pipeline.displayedPose()) {
        const ObjectLayer raw = pipeline.renderer().render(*pipeline.displayedPose(), nullptr);
        if (!raw.empty()) ++shown;
        const camctl::CameraSettings camera =
            camctl::CameraSettings::fromCsv(truth.header, truth.rows[row], video + ".truth.csv");
        const double illumination = truth.number(row, "illumination");
        const auto& field = pipeline.field();
        const auto& affine = pipeline.affine();
        // What camctl-ar composited (rbf through ColorBalancePass, 8 bit): the same window.
        const ObjectLayer& balanced = pipeline.lastLayer();
        const bool aligned = !balanced.empty() && balanced.rect == raw.rect &&
                             balanced.bgra.size() == raw.bgra.size();
        for (int y = 0; y < raw.bgra.rows; y += pixelStride) {
          const cv::Vec4b* p = raw.bgra.ptr<cv::Vec4b>(y);
          const cv::Vec4b* b = aligned ? balanced.bgra.ptr<cv::Vec4b>(y) : nullptr;
          for (int x = 0; x < raw.bgra.cols; x += pixelStride) {
            if (p[x][3] != 255) continue;  // interior pixels only
            const Eigen::Vector3d srgb(p[x][2] / 255.0, p[x][1] / 255.0, p[x][0] / 255.0);
            const Eigen::Vector3d lab = camctl::srgbToLab(srgb);
            const Eigen::Vector3d want =
                camctl::srgbToLab(cameraModel.transferSrgb(srgb, camera, illumination));
            const auto shown = [](const Eigen::Vector3d& l) {
              return camctl::srgbToLab(camctl::labToSrgb(l).cwiseMax(0.0).cwiseMin(1.0));
            };
            errNone.push_back(camctl::deltaE2000(lab, want));
            errRbf.push_back(camctl::deltaE2000(shown(field.apply(lab)), want));
            if (b && b[x][3] == 255) {
              const Eigen::Vector3d out(b[x][2] / 255.0, b[x][1] / 255.0, b[x][0] / 255.0);
              errRendered.push_back(camctl::deltaE2000(camctl::srgbToLab(out), want));
            }
            errAffine.push_back(camctl::deltaE2000(shown(affine ? affine->apply(lab) : lab), want));
          }
        }
      }
      ++frames;
      start = Clock::now();
      frame = reader.read(decoded) ? decoded.bgr : cv::Mat();
      decodeMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    }
    writer.finish();
    const double cpuMs = 1000.0 * double(std::clock() - cpuStart) / CLOCKS_PER_SEC;

    machineCheck();
    std::printf("video: %s, %d frames %dx%d, object %d frames, %zu object pixels evaluated\n\n",
                video.c_str(), frames, k.width, k.height, shown, errRbf.size());
    std::printf("| balancing | mean ΔE2000 | 95th percentile ΔE2000 |\n|---|---:|---:|\n");
    std::printf("| rbf as composited (ColorBalancePass, %s, 8 bit) | %.2f | %.2f |\n",
                lutSize > 0 ? (std::to_string(lutSize) + "³ LUT").c_str() : "per-pixel field",
                mean(errRendered), percentile(errRendered, 0.95));
    std::printf("| rbf field (normalized Shepard, CPU, float) | %.2f | %.2f |\n", mean(errRbf),
                percentile(errRbf, 0.95));
    std::printf("| affine (App. A, linear regression) | %.2f | %.2f |\n", mean(errAffine),
                percentile(errAffine, 0.95));
    std::printf("| none | %.2f | %.2f |\n\n", mean(errNone), percentile(errNone, 0.95));
    const auto ratio = [](long a, long b) { return b > 0 ? 100.0 * a / b : NAN; };
    std::printf("| outlier decision vs truth masks | precision | recall |\n|---|---:|---:|\n");
    std::printf("| RANSAC outliers (step 2 as in the thesis, %.0f ΔE) | %.1f %% | %.1f %% |\n",
                threshold, ratio(tpRansac, tpRansac + fpRansac),
                ratio(tpRansac, tpRansac + fnRansac));
    std::printf(
        "| step-2 outliers with the extensions (adaptive threshold, anchor, hysteresis) "
        "| %.1f %% | %.1f %% |\n",
        ratio(tpStep2, tpStep2 + fpStep2), ratio(tpStep2, tpStep2 + fnStep2));
    std::printf("| not a trusted inlier (κ_t = 3) | %.1f %% | %.1f %% |\n\n",
                ratio(tpFinal, tpFinal + fpFinal), ratio(tpFinal, tpFinal + fnFinal));
    std::printf(
        "tracking: %s detected in %d of %d frames where it is visible (%.1f %%); "
        "detected in %d frames the truth counts as not visible; in %d of %d frames in all\n",
        target.empty() ? "marker" : "target", detectedVisible, visibleFrames,
        ratio(detectedVisible, visibleFrames), detectedInvisible, detectedAll, frames);
    if (!target.empty()) {
      std::printf(
          "target: %s, %.3f x %.3f m, %zu color samples, %d %s features; per detected "
          "frame %.0f features, %.0f inliers\n",
          target.c_str(), card.size().x(), card.size().y(), card.samples().size(), targetFeatures,
          akaze ? "AKAZE" : "ORB", detectedAll ? featureSum / detectedAll : 0.0,
          detectedAll ? inlierSum / detectedAll : 0.0);
    }
    if (!cornerErrors.empty()) {
      std::printf("corner error vs truth (detected, visible frames): mean %.2f px, max %.2f px\n",
                  mean(cornerErrors), cornerMax);
    }
    std::printf("\n");
    const double n = std::max(frames, 1);
    std::printf("| stage | ms per frame |\n|---|---:|\n");
    const std::pair<const char*, double> stages[] = {
        {"decode", sum.decode},       {"detect + pose", sum.detect},
        {"sample (7x7)", sum.sample}, {"track (RANSAC, κ_t, κ_c)", sum.track},
        {"field solve", sum.field},   {"render + balance", sum.render},
        {"composite", sum.composite}, {"encode", sum.encode}};
    for (const auto& [name, ms] : stages) std::printf("| %s | %.2f |\n", name, ms / n);
    std::printf("| **end to end** | **%.2f** (%.1f fps) |\n", wallMs / n, 1000.0 * n / wallMs);
    std::printf(
        "\nCPU time of all threads (includes the extra evaluation render): %.1f ms per frame\n"
        "RANSAC threshold %.1f ΔE76; extensions: adaptive factor %.2f (min %.1f ΔE), anchor "
        "smoothing %.2f, hysteresis %.2f\n",
        cpuMs / n, threshold, adaptive, settings.tracker.minThreshold, anchor, hysteresis);
    if (speedRuns == 0) return 0;
    if (detectedAll == 0) {  // e.g. the absent-target clip: camctl-ar exits 2 on it
      std::printf("\ncamctl-ar end to end: not run (the marker is in none of the frames)\n");
      return 0;
    }

    // The same clip as camctl-ar runs it: the toy model from a file, the truth's vertical
    // field of view, the default (camctl-ar) settings but this bench's render and LUT sizes.
    const fs::path scratch = fs::temp_directory_path() / ("bench_ar_" + std::to_string(getpid()));
    fs::create_directories(scratch);
    struct Cleanup {
      fs::path path;
      ~Cleanup() {
        std::error_code ignored;
        fs::remove_all(path, ignored);
      }
    } cleanup{scratch};
    ArOptions options;
    options.video = video;
    options.model = (scratch / "toy.osgt").string();
    if (!osgDB::writeNodeFile(*model, options.model))
      throw camctl::Error("cannot write the toy model to '" + options.model + "'");
    options.output = (scratch / "out.mp4").string();
    options.card = target.empty() ? cardPath : "";
    options.target = target;
    options.targetWidth = targetWidth;
    options.targetSamples = targetSamples;
    options.akaze = akaze;
    options.fov = 2.0 * std::atan(0.5 * k.height / k.fy) * 180.0 / std::numbers::pi;
    options.renderSize = renderSize;
    options.lutSize = lutSize;
    options.maxFrames = maxFrames;
    options.progress = false;
    std::printf("\n");
    std::vector<SpeedRun> runs;
    for (int i = 0; i < speedRuns; ++i) runs.push_back(runLikeCamctlAr(options));
    printSpeedRuns(runs);
    return 0;
  });
}
