#pragma once
// camctl-ar end to end: opens and checks every input (cheap checks first), decodes the
// video, runs ArPipeline on each frame, encodes the result through a temporary file (the
// decoder, the marker detection, the rest of the processing and the encoder overlap in four
// threads), writes the diagnostics
// CSV, shows progress and returns the summary.
#include <csignal>
#include <string>

#include "camctl/ar/ArOptions.h"
#include "camctl/ar/ArPipeline.h"

namespace camctl::ar {

// One pipeline thread's load over the frame loop: wall time spent in its stage (not waiting
// on a queue) and the thread's own CPU time. The larger busy time bounds the frame rate.
struct ThreadLoad {
  double busySeconds = 0.0, cpuSeconds = 0.0;
};

struct RunSummary {
  int frames = 0, detected = 0, held = 0, visible = 0;
  bool interrupted = false;
  double seconds = 0.0;         // wall time of the whole run, start-up included
  double loopSeconds = 0.0;     // wall time of the frame loop (decode, process, encode)
  double loopCpuSeconds = 0.0;  // CPU time of all threads during the frame loop
  double meanReferences = 0.0, meanInliers = 0.0, meanOutliers = 0.0, meanComebacks = 0.0;
  StageTimes meanTimes;
  ThreadLoad locateThread;   // pipeline.locate(): gray conversion, marker or target pose
  ThreadLoad composeThread;  // pipeline.compose(): sampling, tracking, render, composite
  std::string text() const;  // the summary printed at the end
  std::string output;
  int width = 0, height = 0;
  BalanceMode balance = BalanceMode::Rbf;
  std::string video;  // the video line: codecs, audio copied, corrupt frames skipped
};

// Process-wide malloc settings for a video loop, for a program's main() (camctl-ar,
// bench_ar) to call before runAr: frame-sized buffers (decoded, gray, composited: up to
// 32 MB) stay in the heap and are reused instead of being mapped, zeroed by the kernel
// and unmapped again for every frame (at 1080p that page-fault work was about 9 ms of CPU
// per frame, an eighth of the whole). glibc only; elsewhere it does nothing.
void keepFrameBuffersInTheHeap();

// Throws camctl::Error for bad input (the message names it). `interrupted` is polled
// between frames: when set, the frames written so far are finalized (or, with none, the
// output is removed) and the summary says so.
RunSummary runAr(const ArOptions& options, const volatile std::sig_atomic_t* interrupted);

}  // namespace camctl::ar
