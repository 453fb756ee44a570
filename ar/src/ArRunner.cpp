#include "camctl/ar/ArRunner.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include <opencv2/core.hpp>

#include "camctl/AtomicOutput.h"
#include "camctl/Error.h"
#include "camctl/ar/BoundedQueue.h"
#include "camctl/ar/ObjectRenderer.h"
#include "camctl/ar/TargetTracker.h"
#include "common/CameraIntrinsics.h"
#include "common/MarkerCard.h"
#include "common/PlanarTarget.h"
#include "common/ProgressBar.h"
#include "common/VideoFileReader.h"
#include "common/VideoFileWriter.h"

namespace camctl::ar {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// CPU time of all threads of the process (ours, the decoder's and encoder's, llvmpipe's).
double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// CPU time of the calling thread only.
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string lowerExtension(const std::string& name) {
  std::string extension = std::filesystem::path(name).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

const char* kDiagnosticsHeader =
    "frame,detected,confidence,c0x,c0y,c1x,c1y,c2x,c2y,c3x,c3y,features,feature_inliers,pose_held,"
    "object_visible,tags,reprojection_px,observed,inliers,outliers,trusted,comebacks,references,"
    "warm_up,ransac_iterations,mean_inlier_residual,decode_ms,"
    "detect_ms,sample_ms,track_ms,field_ms,render_ms,composite_ms,encode_ms,total_ms\n";

// The corners as c0x,c0y,...,c3y (empty fields when not detected).
std::string cornerFields(const FrameReport& r) {
  std::string text;
  char value[32];
  for (const Eigen::Vector2d& c : r.corners) {
    for (int i = 0; i < 2; ++i) {
      if (r.detected && std::isfinite(c[i])) {
        std::snprintf(value, sizeof value, "%.3f,", c[i]);
        text += value;
      } else {
        text += ',';
      }
    }
  }
  return text;
}

std::string diagnosticsRow(const FrameReport& r) {
  char line[768];
  const auto& t = r.tracking;
  const auto& s = r.times;
  std::snprintf(line, sizeof line,
                "%d,%d,%.3f,%s%d,%d,%d,%d,%d,%.3f,%zu,%zu,%zu,%zu,%zu,%zu,%d,%d,%.3f,%.3f,%.3f,"
                "%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f\n",
                r.frame, r.detected, r.pose.confidence, cornerFields(r).c_str(), r.pose.features,
                r.pose.inliers, r.poseHeld, r.objectVisible, r.tags, r.reprojectionError,
                t.observed, t.inliers, t.outliers, t.trusted, t.comebacks, t.references, t.warmUp,
                t.ransacIterations, t.meanInlierResidual, s.decode, s.detect, s.sample, s.track,
                s.field, s.render, s.composite, s.encode, s.total());
  return line;
}

// "  video: h264 ultrafast crf 20 (from h264, 29.97 fps), 1 audio stream copied (47 packets), 1
// corrupt input frame skipped".
std::string videoSummary(const common::VideoFileReader& reader,
                         const common::VideoFileWriter& writer,
                         const common::VideoEncoding& encoding) {
  char buffer[256];
  const std::size_t audio = reader.copiedStreams().size();
  std::snprintf(buffer, sizeof buffer, "  video: %s%s (from %s, %.2f fps)",
                common::videoCodecName(encoding.codec),
                encoding.codec == common::VideoCodec::H264
                    ? (" " + encoding.preset + " crf " + std::to_string(encoding.crf)).c_str()
                    : "",
                reader.codecName().c_str(), reader.fps());
  std::string text = buffer;
  if (audio == 0)
    text += ", no audio";
  else if (writer.copiedPackets() == 0)
    text += ", audio dropped";
  else
    text += ", " + std::to_string(audio) + " audio stream" + (audio > 1 ? "s" : "") + " copied (" +
            std::to_string(writer.copiedPackets()) + " packets)";
  if (reader.rotation() != 0)
    text += ", rotation " + std::to_string(reader.rotation()) + " deg kept as metadata";
  const long skipped = reader.skippedFrames();
  text += ", " + std::to_string(skipped) + " corrupt input frame" + (skipped == 1 ? "" : "s") +
          " skipped";
  return text;
}

}  // namespace

std::string RunSummary::text() const {
  std::ostringstream out;
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, "camctl-ar: %s '%s' (%d frames, %dx%d, balance %s)%s\n",
                interrupted && frames == 0 ? "interrupted; removed" : "wrote", output.c_str(),
                frames, width, height, balanceName(balance),
                interrupted ? ", interrupted: finalized the frames so far" : "");
  out << buffer;
  const double n = std::max(frames, 1);
  std::snprintf(buffer, sizeof buffer,
                "  marker: detected in %d/%d frames (%.1f %%), pose held %d, object shown %d\n",
                detected, frames, 100.0 * detected / n, held, visible);
  out << buffer;
  std::snprintf(buffer, sizeof buffer,
                "  colors: %.1f references per frame (%.1f comebacks), RANSAC %.1f inliers / %.1f "
                "outliers\n",
                meanReferences, meanComebacks, meanInliers, meanOutliers);
  out << buffer;
  const StageTimes& t = meanTimes;
  std::snprintf(buffer, sizeof buffer,
                "  speed: %.1f fps end to end (%.1f s); ms per frame: decode %.1f, detect %.1f, "
                "sample %.2f, track %.2f, field %.2f, render %.1f, composite %.1f, encode %.1f\n",
                seconds > 0.0 ? frames / seconds : 0.0, seconds, t.decode, t.detect, t.sample,
                t.track, t.field, t.render, t.composite, t.encode);
  out << buffer;
  std::snprintf(buffer, sizeof buffer,
                "  frame loop: %.1f fps, %.1f ms CPU per frame (all threads; %.2f s CPU over "
                "%.2f s)\n",
                loopSeconds > 0.0 ? frames / loopSeconds : 0.0,
                frames > 0 ? 1000.0 * loopCpuSeconds / frames : 0.0, loopCpuSeconds, loopSeconds);
  out << buffer;
  const auto perFrame = [&](double seconds) {
    return frames > 0 ? 1000.0 * seconds / frames : 0.0;
  };
  std::snprintf(buffer, sizeof buffer,
                "  threads: locate %.1f ms busy (%.1f ms CPU), compose %.1f ms busy (%.1f ms CPU; "
                "llvmpipe's rasterizer threads not included) per frame\n",
                perFrame(locateThread.busySeconds), perFrame(locateThread.cpuSeconds),
                perFrame(composeThread.busySeconds), perFrame(composeThread.cpuSeconds));
  out << buffer;
  out << video << "\n";
  return out.str();
}

void keepFrameBuffersInTheHeap() {
#if defined(__GLIBC__)
  // 32 MB is glibc's largest mmap threshold (a 3840 × 2160 BGR frame is 24.9 MB); freed
  // heap memory is kept rather than trimmed, since the next frame needs it again.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
#endif
}

RunSummary runAr(const ArOptions& options, const volatile std::sig_atomic_t* interrupted) {
  const auto started = Clock::now();
  // Cheap checks first: an unwritable output is reported before anything loads.
  const std::string extension = lowerExtension(options.output);
  if (extension != ".mp4" && extension != ".mkv" && extension != ".avi")
    throw Error("cannot write output '" + options.output + "': use a .mp4, .mkv or .avi name");
  camctl::AtomicOutput output(options.output);
  for (const std::string& input :
       {options.video, options.card, options.target, options.model, options.intrinsics})
    if (!input.empty()) output.refuseInput(input);
  std::unique_ptr<camctl::AtomicOutput> diagnosticsFile;
  std::ofstream diagnostics;
  if (!options.diagnostics.empty()) {
    diagnosticsFile = std::make_unique<camctl::AtomicOutput>(options.diagnostics);
    diagnostics.open(diagnosticsFile->temporary());
    if (!diagnostics) diagnosticsFile->fail("cannot open it for writing");
    diagnostics << kDiagnosticsHeader;
  }
  // The card, or a planar target as a tag-less card and its tracker (whose features are
  // checked here, before the video is opened).
  common::PlanarTargetSettings targetSettings;
  targetSettings.maxSamples = options.targetSamples;
  const common::MarkerCard card =
      options.target.empty()
          ? common::MarkerCard::load(options.card)
          : common::PlanarTarget::load(options.target, options.targetWidth, targetSettings);
  std::unique_ptr<PoseSource> poseSource;
  if (!options.target.empty()) {
    TargetTrackerSettings tracker;
    tracker.features = options.akaze ? FeatureType::Akaze : FeatureType::Orb;
    poseSource = std::make_unique<TargetTracker>(card, tracker);
  }

  // The video (FFmpeg): it must open and decode at least one frame.
  common::VideoFileReader reader(options.video);
  common::VideoFrame first;
  if (!reader.read(first))
    throw Error("video '" + options.video + "': cannot decode it (no frame of its " +
                reader.codecName() + " stream decodes)");
  const int width = first.bgr.cols, height = first.bgr.rows;
  double fps = reader.fps();
  if (!(fps > 0.0 && fps < 1000.0)) fps = 30.0;
  const long frameCount = reader.frameCount();

  const common::CameraIntrinsics intrinsics =
      options.intrinsics.empty()
          ? common::CameraIntrinsics::fromVerticalFov(options.fov.value_or(ArOptions::kDefaultFov),
                                                      width, height)
          : common::CameraIntrinsics::readOpenCv(options.intrinsics, width, height);
  osg::ref_ptr<osg::MatrixTransform> model =
      ObjectRenderer::loadModel(options.model, options.modelScale, options.modelOffset);

  ArPipelineSettings settings;
  settings.balance = options.balance;
  settings.sideBySide = options.sideBySide;
  settings.renderSize = options.renderSize;
  settings.lutSize = options.lutSize;
  settings.holdFrames = options.holdFrames;
  settings.detector.decimate = static_cast<float>(options.decimate);
  settings.detector.threads = options.threads;
  settings.tracker.ransac.threshold = options.ransacThreshold;
  settings.tracker.adaptiveFactor = options.ransacAdaptive;
  settings.tracker.minThreshold =
      std::min(camctl::ColorTrackerSettings{}.minThreshold, options.ransacThreshold);
  settings.tracker.anchorSmoothing = options.anchorSmoothing;
  settings.tracker.hysteresis = options.outlierHysteresis;
  if (!poseSource) poseSource = std::make_unique<MarkerDetector>(card, settings.detector);
  ArPipeline pipeline(card, std::move(poseSource), model.get(), intrinsics, settings);

  const cv::Size outputSize = pipeline.outputSize();
  // Output frame i at input frame i's timestamp; the audio copied unchanged.
  common::VideoWriterSettings video;
  video.encoding.codec =
      options.codec == "mpeg4" ? common::VideoCodec::Mpeg4 : common::VideoCodec::H264;
  video.encoding.crf = options.crf;
  video.encoding.preset = options.preset;
  video.fps = fps;
  video.timeBaseNum = reader.timeBaseNum();
  video.timeBaseDen = reader.timeBaseDen();
  video.copyFrom = options.audio ? &reader : nullptr;
  common::VideoFileWriter writer(output, outputSize, video);

  RunSummary summary;
  summary.output = options.output;
  summary.width = outputSize.width;
  summary.height = outputSize.height;
  summary.balance = options.balance;
  const long total =
      options.maxFrames > 0
          ? (frameCount > 0 ? std::min<long>(frameCount, options.maxFrames) : options.maxFrames)
          : frameCount;
  common::ProgressBar progress(options.progress);
  const double cpuStart = processCpuSeconds();
  const auto loopStart = Clock::now();

  // Four threads (decode → locate → compose → encode; thesis ch. 5 §5, Fig. 25), so that
  // decoding frame k + 2, detecting the marker in frame k + 1 and encoding frame k − 1
  // overlap the sampling, tracking, render and composite of frame k: on two cores the
  // detection and the render, the two largest stages, no longer add up on one thread. The
  // composing (OSG, GL) stays on this thread; the encoder thread also keeps the per-frame
  // books (diagnostics, summary, progress), which this thread reads only after joining it.
  struct Decoded {
    cv::Mat frame;
    std::int64_t pts = 0;
    double decodeMs = 0.0;
  };
  struct Located {
    Decoded decoded;
    LocatedFrame located;
  };
  struct Processed {
    cv::Mat composed;
    std::int64_t pts = 0;
    FrameReport report;
  };
  BoundedQueue<Decoded> decoded(3);
  BoundedQueue<Located> located(2);
  BoundedQueue<Processed> processed(3);
  const long readLimit = options.maxFrames > 0 ? options.maxFrames : -1;
  std::exception_ptr decodeError, locateError;
  std::thread decoder([&, first = std::move(first)]() mutable {
    try {
      Decoded item{std::move(first.bgr), first.pts, 0.0};  // the first frame was decoded above
      for (long read = 1;; ++read) {
        // The audio demuxed on the way to this frame (the muxer interleaves it by time).
        writer.copy(reader.takeCopiedPackets());
        if (!decoded.push(std::move(item))) return;  // the consumer stopped
        if (readLimit > 0 && read >= readLimit) break;
        const auto start = Clock::now();
        common::VideoFrame next;
        if (!reader.read(next)) {
          writer.copy(reader.takeCopiedPackets());  // the audio after the last frame
          break;
        }
        item = Decoded{std::move(next.bgr), next.pts, millisecondsSince(start)};
      }
    } catch (...) {
      decodeError = std::current_exception();
    }
    decoded.close();
  });
  ThreadLoad locateLoad, composeLoad;
  std::thread locator([&]() {
    try {
      const double cpuStart = threadCpuSeconds();
      int index = 0;
      while (std::optional<Decoded> item = decoded.pop()) {
        const cv::Mat& current = item->frame;
        if (current.cols != width || current.rows != height || current.type() != CV_8UC3)
          throw Error("video '" + options.video + "': frame " + std::to_string(index) +
                      " changes size or type");
        const auto start = Clock::now();
        LocatedFrame pose = pipeline.locate(current);
        locateLoad.busySeconds += 1e-3 * millisecondsSince(start);
        locateLoad.cpuSeconds = threadCpuSeconds() - cpuStart;
        if (!located.push(Located{std::move(*item), std::move(pose)})) break;  // stopped
        ++index;
      }
    } catch (...) {
      locateError = std::current_exception();
      decoded.close();
    }
    located.close();
  });
  StageTimes sum;
  double references = 0, inliers = 0, outliers = 0, comebacks = 0;
  std::exception_ptr encodeError;
  std::thread encoder([&]() {
    try {
      while (std::optional<Processed> item = processed.pop()) {
        FrameReport& report = item->report;
        const auto start = Clock::now();
        writer.write(item->composed, item->pts);
        report.times.encode = millisecondsSince(start);
        if (diagnostics.is_open()) diagnostics << diagnosticsRow(report);
        ++summary.frames;
        summary.detected += report.detected;
        summary.held += report.poseHeld;
        summary.visible += report.objectVisible;
        references += report.tracking.references;
        inliers += report.tracking.inliers;
        outliers += report.tracking.outliers;
        comebacks += report.tracking.comebacks;
        sum += report.times;
        progress.count(summary.frames, total);
      }
    } catch (...) {
      encodeError = std::current_exception();
      processed.close();
    }
  });
  const auto stopThreads = [&]() {
    decoded.close();
    located.close();
    processed.close();
    for (std::thread* t : {&decoder, &locator, &encoder})
      if (t->joinable()) t->join();
  };
  bool interruptedHere = false;
  try {
    const double cpuStart = threadCpuSeconds();
    while (std::optional<Located> item = located.pop()) {
      if (interrupted && *interrupted) {
        interruptedHere = true;
        break;
      }
      Processed out;
      out.pts = item->decoded.pts;
      const auto start = Clock::now();
      out.report = pipeline.compose(item->decoded.frame, item->located, out.composed);
      composeLoad.busySeconds += 1e-3 * millisecondsSince(start);
      out.report.times.decode = item->decoded.decodeMs;
      if (!processed.push(std::move(out))) break;  // the encoder failed
    }
    composeLoad.cpuSeconds = threadCpuSeconds() - cpuStart;
  } catch (...) {
    stopThreads();
    throw;
  }
  // Let the encoder drain what was composed, then stop the locator and the decoder.
  processed.close();
  encoder.join();
  located.close();
  decoded.close();
  locator.join();
  decoder.join();
  if (encodeError) std::rethrow_exception(encodeError);
  if (locateError) std::rethrow_exception(locateError);
  if (decodeError) std::rethrow_exception(decodeError);
  summary.locateThread = locateLoad;
  summary.composeThread = composeLoad;
  summary.video = videoSummary(reader, writer, video.encoding);
  summary.interrupted = interruptedHere;
  progress.clear();
  summary.loopSeconds = std::chrono::duration<double>(Clock::now() - loopStart).count();
  summary.loopCpuSeconds = processCpuSeconds() - cpuStart;

  if (summary.interrupted && summary.frames == 0) {
    summary.seconds = std::chrono::duration<double>(Clock::now() - started).count();
    return summary;  // the AtomicOutputs remove their temporaries
  }
  if (summary.detected == 0 && !options.target.empty()) {
    throw Error("video '" + options.video + "': the target '" + options.target +
                "' is not found in any of its " + std::to_string(summary.frames) + " frames");
  }
  if (summary.detected == 0) {
    std::string ids;
    for (const common::MarkerTag& tag : card.tags())
      ids += (ids.empty() ? "" : ", ") + std::to_string(tag.id);
    throw Error("video '" + options.video + "': no marker card (tag36h11 id " + ids +
                ") found in any of its " + std::to_string(summary.frames) + " frames");
  }
  writer.finish();
  if (diagnosticsFile) {
    diagnostics.close();
    if (!diagnostics) diagnosticsFile->fail("writing failed (disk full?)");
  }
  output.commit();
  if (diagnosticsFile) diagnosticsFile->commit();

  const double n = std::max(summary.frames, 1);
  summary.meanReferences = references / n;
  summary.meanInliers = inliers / n;
  summary.meanOutliers = outliers / n;
  summary.meanComebacks = comebacks / n;
  summary.meanTimes = sum / n;
  summary.seconds = std::chrono::duration<double>(Clock::now() - started).count();
  return summary;
}

}  // namespace camctl::ar
