// camctl-view: an osgviewer-style headless renderer (see ViewOptions::usage()).
#include <opencv2/core/utils/logger.hpp>
#include <osg/Notify>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "CameraPath.h"
#include "FrameRenderer.h"
#include "FrameStats.h"
#include "FrameWriter.h"
#include "SceneLoader.h"
#include "ViewOptions.h"
#include "camctl/Error.h"

using namespace camctl::view;

namespace {

volatile std::sig_atomic_t interrupted = 0;

// Ctrl-C stops between frames, so the FrameWriter can remove its temporary files.
void onSignal(int) {
  interrupted = 1;
}

// OSG's notices and OpenCV's info logs would bury our one-line error; their warnings and
// errors stay. The usual environment variables still override this.
void quietLibraries() {
  if (!std::getenv("OSG_NOTIFY_LEVEL")) osg::setNotifyLevel(osg::WARN);
  if (!std::getenv("OPENCV_LOG_LEVEL"))
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
}

int fail(std::string message, int status) {
  std::replace(message.begin(), message.end(), '\n', ' ');  // always exactly one line
  std::fprintf(stderr, "camctl-view: %s\n", message.c_str());
  return status;
}

int run(const ViewOptions& options) {
  // Cheap checks first: an unwritable output is reported before models load.
  FrameWriter writer(options.output, options.size, options.frames);
  osg::ref_ptr<osg::Group> scene = SceneLoader::load(options.models);
  FrameRenderer renderer(options.size, scene.get());
  const CameraPath path =
      CameraPath::fromOptions(options, scene->getBound(), FrameRenderer::kFovy, renderer.aspect());
  FrameStats stats;
  for (int frame = 0; frame < options.frames; ++frame) {
    if (interrupted) return fail("interrupted; no output written", 130);
    stats.add(renderer.render(path.viewMatrix(frame, options.frames), frame));
    writer.write(frame, renderer.color());
  }
  writer.commit();
  if (options.stats) std::cout << stats.summary() << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  quietLibraries();
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  try {
    const ViewOptions options = ViewOptions::parse(argc, argv);
    if (options.help) {
      std::fputs(ViewOptions::usage(), stdout);
      return 0;
    }
    return run(options);
  } catch (const camctl::Error& e) {
    return fail(e.what(), 2);  // bad input: the message names it
  } catch (const std::exception& e) {
    return fail(std::string("internal error: ") + e.what(), 1);
  }
}
