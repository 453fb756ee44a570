// camctl-ar: marker-tracked color references and compositing of rendered objects into
// recorded video (thesis ch. 5 §5); see camctl-ar --help (ArCommandLine.cpp).
#include <opencv2/core/utils/logger.hpp>
#include <osg/Notify>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>

#include "ar_app/ArCommandLine.h"
#include "camctl/ar/ArRunner.h"
#include "common/RunTool.h"

namespace {

volatile std::sig_atomic_t interrupted = 0;

// Ctrl-C stops between frames; the frames written so far are finalized.
void onSignal(int) {
  interrupted = 1;
}

// OSG's reader complaints, OpenCV's logs and FFmpeg's demuxer messages would bury the
// one-line error (camctl-ar reports every failure itself). The usual environment
// variables still override this.
void quietLibraries() {
  if (!std::getenv("OSG_NOTIFY_LEVEL")) osg::setNotifyLevel(osg::FATAL);
  if (!std::getenv("OPENCV_LOG_LEVEL"))
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", 0);  // AV_LOG_QUIET
}

}  // namespace

int main(int argc, char** argv) {
  quietLibraries();
  camctl::ar::keepFrameBuffersInTheHeap();
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  return camctl::cli::runTool("camctl-ar", [&]() -> int {
    const std::optional<camctl::ar::ArOptions> options = camctl::ar::parseCommandLine(argc, argv);
    if (!options) return 0;  // the help, printed by the parser
    const camctl::ar::RunSummary summary = camctl::ar::runAr(*options, &interrupted);
    std::cout << summary.text() << std::flush;
    return summary.interrupted ? 130 : 0;
  });
}
