// camctl-view: an osgviewer-style headless renderer (see ViewOptions::usage()).
#include <opencv2/core/utils/logger.hpp>
#include <osg/Notify>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>

#include "TransitionShot.h"
#include "ViewOptions.h"
#include "camctl/Error.h"
#include "common/CameraPath.h"
#include "common/FrameRenderer.h"
#include "common/FrameStats.h"
#include "common/FrameWriter.h"
#include "common/PlanningScene.h"
#include "common/RunTool.h"
#include "common/SceneLoader.h"
#include "common/StereoView.h"
#include "osgCamCtl/levels/BspSpawnPoints.h"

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

// The camera the command line asks for (fixed, --path or --orbit).
CameraPath cameraPath(const ViewOptions& options, const osg::BoundingSphere& bound, double aspect) {
  const double fovy = FrameRenderer::kFovy;
  if (!options.pathFile.empty())
    return CameraPath::animation(CameraPath::readAnimationPath(options.pathFile));
  if (options.orbit) return CameraPath::orbit(bound, fovy, aspect);
  LookAt defaults = CameraPath::home(bound, fovy, aspect);
  // A Quake 3 level is seen as its first player sees it, not from outside its shell.
  if (!options.eye && !options.center)
    if (const std::optional<osgCamCtl::BspSpawnPoint> spawn =
            osgCamCtl::BspSpawnPoints::firstOf(options.models))
      defaults = {spawn->eye(), spawn->eye() + spawn->lookDirection(), osg::Vec3d(0, 0, 1)};
  return CameraPath::fixed({options.eye.value_or(defaults.eye),
                            options.center.value_or(defaults.center),
                            options.up.value_or(defaults.up)});
}

// The overview of a transition: the scene and the roadmap spheres with the path, from above.
void writeOverview(const TransitionShot& shot, osg::Group* scene, const ViewOptions& options) {
  osg::ref_ptr<osg::Group> group = new osg::Group;
  group->addChild(scene);
  group->addChild(shot.overview());
  FrameWriter writer(options.transition->overview, options.size, 1);
  FrameRenderer renderer(options.size, group.get());
  const osg::BoundingSphere bound = scene->getBound();
  const osg::Vec3d eye = bound.center() + osg::Vec3d(0, -0.35, 1) * (2.2 * bound.radius());
  renderer.render(osg::Matrixd::lookAt(eye, osg::Vec3d(bound.center()), osg::Vec3d(0, 1, 0)), 0);
  writer.write(0, renderer.color());
  writer.commit();
}

int run(ViewOptions options) {
  std::unique_ptr<TransitionShot> shot;
  osg::ref_ptr<osg::Group> scene;
  if (options.transition) {
    // The transition's duration sets the frame count, so plan before the output opens.
    scene = SceneLoader::load(options.models);
    shot = std::make_unique<TransitionShot>(
        camctl::common::PlanningScene::of(options.models, *scene), *options.transition);
    for (const std::string& warning : shot->plan().warnings)
      std::fprintf(stderr, "camctl-view: warning: %s\n", warning.c_str());
    if (shot->plan().status == camctl::PlanStatus::Partial)
      std::fprintf(stderr,
                   "camctl-view: warning: the end is unreachable; flying the best partial path\n");
    if (!options.framesGiven)
      options.frames = std::max(1, static_cast<int>(std::ceil(shot->duration() * 30.0)) + 1);
  }
  // Cheap checks first: an unwritable output is reported before models load.
  const bool separate = options.stereo && options.stereo->layout == StereoOptions::Layout::Separate;
  const std::string firstOutput =
      separate ? StereoOptions::eyeOutput(options.output, true) : options.output;
  FrameWriter writer(firstOutput, options.size, options.frames);
  std::unique_ptr<FrameWriter> rightWriter;
  if (separate)
    rightWriter = std::make_unique<FrameWriter>(StereoOptions::eyeOutput(options.output, false),
                                                options.size, options.frames);
  // An output never replaces what is read.
  std::vector<std::string> inputs = options.models;
  inputs.push_back(options.pathFile);
  if (options.transition) inputs.push_back(options.transition->roadmapFile);
  for (const std::string& input : inputs) {
    writer.refuseInput(input);
    if (rightWriter) rightWriter->refuseInput(input);
  }
  if (!scene) scene = SceneLoader::load(options.models);
  FrameRenderer renderer(options.size, scene.get());
  const CameraPath path = shot ? CameraPath::animation(shot->animation())
                               : cameraPath(options, scene->getBound(), renderer.aspect());
  std::unique_ptr<StereoView> stereo;
  if (options.stereo)
    stereo = std::make_unique<StereoView>(renderer, scene.get(), *options.stereo,
                                          path.viewMatrix(0, options.frames));
  FrameStats stats;
  for (int frame = 0; frame < options.frames; ++frame) {
    if (interrupted) return fail("interrupted; no output written", 130);
    const osg::Matrixd view = path.viewMatrix(frame, options.frames);
    if (!stereo) {
      stats.add(renderer.render(view, frame));
      writer.write(frame, renderer.color());
      continue;
    }
    stats.add(stereo->render(view, frame));
    writer.write(frame, stereo->image());
    if (rightWriter) rightWriter->write(frame, stereo->rightImage());
  }
  writer.commit();
  if (rightWriter) rightWriter->commit();
  if (shot && !options.transition->overview.empty()) writeOverview(*shot, scene.get(), options);
  if (options.stats) std::cout << stats.summary() << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  quietLibraries();
  // Ctrl-C and kill stop between frames; a hang-up or a closed pipe removes the temporaries
  // (common/RunTool).
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  return camctl::cli::runTool("camctl-view", [&] {
    const ViewOptions options = ViewOptions::parse(argc, argv);
    if (options.help) {
      std::fputs(ViewOptions::usage().c_str(), stdout);
      return 0;
    }
    return run(options);
  });
}
