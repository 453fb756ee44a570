#include "ViewerSession.h"

#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>
#include <osgGA/StateSetManipulator>
#include <osgViewer/ViewerEventHandlers>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "BalanceSource.h"
#include "HeadlessHud.h"
#include "RoadmapSource.h"
#include "SceneToggleHandler.h"
#include "ViewerCameras.h"
#include "WindowCapture.h"
#include "camctl/Error.h"
#include "common/FrameRenderer.h"
#include "common/PlanningScene.h"
#include "common/SceneLoader.h"
#include "osgCamCtl/FollowManipulator.h"
#include "osgCamCtl/levels/BspSpawnPoints.h"

namespace camctl::viewer {

namespace {

// One file per frame or a video, as opposed to a single image of the last frame.
bool isSequence(const std::string& output) {
  const std::string extension = osgDB::getLowerCaseFileExtension(output);
  return output.find('%') != std::string::npos || extension == "mp4" || extension == "avi";
}

osgGA::EventQueue& windowEvents(osgViewer::Viewer& viewer) {
  auto* window = dynamic_cast<osgViewer::GraphicsWindow*>(viewer.getCamera()->getGraphicsContext());
  if (!window) throw camctl::Error("the viewer has no window to send events to");
  return *window->getEventQueue();
}

}  // namespace

ViewerSession::ViewerSession(const ViewerOptions& options) : _options(options) {
  load();
}

ViewerSession::~ViewerSession() = default;

void ViewerSession::load() {
  if (!_options.eventsFile.empty()) _events = EventScript::read(_options.eventsFile);
  // An unwritable output is reported before anything loads; a single image is written
  // at the end at the size the window has then.
  if (!_options.output.empty()) {
    auto writer = std::make_unique<view::FrameWriter>(_options.output, _options.window.size,
                                                      _options.frameCount());
    if (isSequence(_options.output)) _sequence = std::move(writer);
  }
  if (!_options.cameraPathFile.empty())
    _cameraPath = std::make_unique<CameraPathRecorder>(_options.cameraPathFile);
  osg::ref_ptr<osg::Group> models = view::SceneLoader::load(_options.models);
  const common::PlanningScene planning = common::PlanningScene::of(_options.models, *models);
  osg::ref_ptr<osgCamCtl::RoadmapNode> roadmap;
  if (!_options.roadmapFile.empty()) {
    roadmap = RoadmapSource::load(planning, _options.roadmapFile);
  } else {
    try {
      roadmap = RoadmapSource::build(planning, _options.cellSize);
    } catch (const camctl::Error& error) {  // e.g. a model without triangles: still viewable
      std::fprintf(stderr, "camctl-viewer: warning: no roadmap, cameras 5-7 are off (%s)\n",
                   error.what());
    }
  }
  osg::ref_ptr<osgCamCtl::ColorBalancePass> balance;
  if (!_options.cubeFile.empty()) balance = BalanceSource::fromCube(_options.cubeFile);
  if (!_options.colorsFile.empty()) balance = BalanceSource::fromColors(_options.colorsFile);
  _scene = std::make_unique<ViewerScene>(models, roadmap, balance);
}

void ViewerSession::configure(osgViewer::Viewer& viewer, bool headless) {
  viewer.setSceneData(_scene->root());
  osg::ref_ptr<osgGA::KeySwitchMatrixManipulator> cameras = ViewerCameras::make(_scene->roadmap());
  cameras->setNode(_scene->models());  // homes and terrain picks on the models alone
  // The ball the follow camera (6) follows; W A S D, Space and C drive it.
  if (auto* follow = dynamic_cast<osgCamCtl::FollowManipulator*>(
          cameras->getMatrixManipulatorWithIndex(ViewerCameras::Follow)))
    _scene->addExtra(follow->getAvatar());
  if (_options.eye || _options.center || _options.up)
    setStartView(*cameras);
  else
    startAtSpawnPoint(*cameras);
  viewer.setCameraManipulator(cameras.get());
  // osgviewer's handlers, then the kit's toggles.
  viewer.addEventHandler(new osgViewer::StatsHandler);
  viewer.addEventHandler(new osgViewer::WindowSizeHandler);
  viewer.addEventHandler(new osgViewer::HelpHandler(new osg::ApplicationUsage(
      "camctl-viewer: osgviewer with the camctl kit (keys below; camctl-viewer --help)")));
  viewer.addEventHandler(new osgViewer::ScreenCaptureHandler);
  viewer.addEventHandler(new osgViewer::RecordCameraPathHandler);
  viewer.addEventHandler(new osgViewer::LODScaleHandler);
  // 'm' changes the threading model; HeadlessContext's EGL context is current on the main
  // thread only, so headless runs stay single-threaded.
  if (!headless) viewer.addEventHandler(new osgViewer::ThreadingHandler);
  viewer.addEventHandler(new osgGA::StateSetManipulator(viewer.getCamera()->getOrCreateStateSet()));
  viewer.addEventHandler(new SceneToggleHandler(*_scene));
  if (headless) viewer.addEventHandler(new HeadlessHud(_scene->hud()));
  viewer.setKeyEventSetsDone(osgGA::GUIEventAdapter::KEY_Escape);
}

void ViewerSession::setStartView(osgGA::KeySwitchMatrixManipulator& cameras) const {
  osgGA::CameraManipulator& current = *cameras.getCurrentMatrixManipulator();
  osg::Vec3d eye, center, up;
  current.computeHomePosition();
  current.getHomePosition(eye, center, up);
  // Forwarded to every camera, without automatic home positions from now on.
  cameras.setHomePosition(_options.eye.value_or(eye), _options.center.value_or(center),
                          _options.up.value_or(osg::Vec3d(0, 0, 1)));
}

void ViewerSession::startAtSpawnPoint(osgGA::KeySwitchMatrixManipulator& cameras) const {
  // A Quake 3 level opens where its first player starts, looking where the player looks.
  if (const std::optional<osgCamCtl::BspSpawnPoint> spawn =
          osgCamCtl::BspSpawnPoints::firstOf(_options.models))
    cameras.setHomePosition(spawn->eye(), spawn->eye() + spawn->lookDirection(), {0, 0, 1});
}

int ViewerSession::run() {
  return _options.headless ? runHeadless() : runWindowed();
}

int ViewerSession::runHeadless() {
  view::FrameRenderer renderer(_options.window.size, nullptr);
  osgViewer::Viewer& viewer = renderer.context().viewer();
  configure(viewer, true);
  windowEvents(viewer).syncWindowRectangleWithGraphicsContext();  // pixels as in a window
  for (int index = 0; index < _options.frameCount() && !viewer.done(); ++index) {
    renderer.context().makeCurrent();
    frame(viewer, view::FrameRenderer::simulationTime(index));
    writeFrame(index, renderer.color());
  }
  finish(&renderer.color());
  return 0;
}

int ViewerSession::runWindowed() {
  osgViewer::Viewer viewer;
  viewer.setThreadingModel(osgViewer::ViewerBase::SingleThreaded);  // frame() = the frame's time
  const WindowRect& w = _options.window;
  if (_options.fullscreen)
    viewer.setUpViewOnSingleScreen(_options.screen);
  else
    viewer.setUpViewInWindow(w.x, w.y, w.size.width, w.size.height, _options.screen);
  configure(viewer, false);
  viewer.realize();
  if (!viewer.isRealized())
    throw camctl::Error(std::string("cannot open a window on display '") + std::getenv("DISPLAY") +
                        "' screen " + std::to_string(_options.screen));
  osg::ref_ptr<WindowCapture> capture;
  if (!_options.output.empty()) {
    capture = new WindowCapture;
    viewer.getCamera()->getGraphicsContext()->setSwapCallback(capture.get());
  }
  for (int index = 0; !viewer.done() && (!_options.frames || index < *_options.frames); ++index) {
    frame(viewer, std::nullopt);
    if (capture) writeFrame(index, capture->image());
  }
  finish(capture ? &capture->image() : nullptr);
  return 0;
}

void ViewerSession::frame(osgViewer::Viewer& viewer, std::optional<double> time) {
  // Windowed: the reference time since the viewer started, which frame() stamps next.
  _events.dispatchUntil(time.value_or(viewer.elapsedTime()), windowEvents(viewer));
  const auto start = std::chrono::steady_clock::now();
  if (time)
    viewer.frame(*time);
  else
    viewer.frame();
  const auto end = std::chrono::steady_clock::now();
  _stats.add(std::chrono::duration<double, std::milli>(end - start).count());
  if (_cameraPath)
    _cameraPath->record(viewer.getFrameStamp()->getSimulationTime(), *viewer.getCamera());
}

void ViewerSession::writeFrame(int index, const osg::Image& image) {
  if (_sequence) _sequence->write(index, image);
}

void ViewerSession::finish(const osg::Image* last) {
  if (_sequence) _sequence->commit();
  if (_cameraPath) _cameraPath->commit();
  if (!_sequence && !_options.output.empty() && last && last->data()) {
    view::FrameWriter writer(_options.output, {last->s(), last->t()}, 1);
    writer.write(0, *last);
    writer.commit();
  }
  if (_options.stats) std::cout << _stats.summary() << std::endl;
}

}  // namespace camctl::viewer
