#pragma once
// One run of camctl-viewer: loads what the options name (events, models, roadmap, color
// balance; cheap checks first, so bad input costs nothing), then runs one osgViewer::Viewer
// with the kit's scene, cameras and handlers, either in an X11 window or headless through
// osgCamCtl::HeadlessContext (common/FrameRenderer), injecting the scripted events, and
// writes --out and --stats at the end.
#include <memory>
#include <optional>

#include <osgGA/KeySwitchMatrixManipulator>
#include <osgViewer/Viewer>

#include "CameraPathRecorder.h"
#include "EventScript.h"
#include "ViewerOptions.h"
#include "ViewerScene.h"
#include "common/FrameStats.h"
#include "common/FrameWriter.h"

namespace camctl::viewer {

class ViewerSession {
 public:
  // Throws camctl::Error for bad input (each message names it).
  explicit ViewerSession(const ViewerOptions& options);
  ~ViewerSession();
  // The exit status (0: the frames ran, or Escape).
  int run();

 private:
  void load();
  void configure(osgViewer::Viewer& viewer, bool headless);
  // --eye/--center/--up as the home position of every camera (the viewer starts there).
  void setStartView(osgGA::KeySwitchMatrixManipulator& cameras) const;
  // A .bsp model: the home position at its first spawn point (BspSpawnPoints).
  void startAtSpawnPoint(osgGA::KeySwitchMatrixManipulator& cameras) const;
  int runHeadless();
  int runWindowed();
  // One frame at simulation time `time` (windowed: the viewer's clock): the events due by
  // then, the frame, its wall time and eye.
  void frame(osgViewer::Viewer& viewer, std::optional<double> time);
  void writeFrame(int index, const osg::Image& image);
  void finish(const osg::Image* last);

  ViewerOptions _options;
  EventScript _events;
  std::unique_ptr<ViewerScene> _scene;
  std::unique_ptr<view::FrameWriter> _sequence;  // --out with %d
  std::unique_ptr<CameraPathRecorder> _cameraPath;
  view::FrameStats _stats;
};

}  // namespace camctl::viewer
