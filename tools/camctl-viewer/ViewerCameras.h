#pragma once
// The cameras of camctl-viewer: osgviewer's trackball (1), flight (2), drive (3) and
// terrain (4), plus the kit's transition (5), follow (6) and spectator (7) cameras when
// there is a roadmap, in an osgGA::KeySwitchMatrixManipulator (which hands the current
// view to the camera switched to through setByMatrix). Starts with the transition camera
// when there is a roadmap, else the trackball.
#include <osg/ref_ptr>
#include <osgGA/KeySwitchMatrixManipulator>

#include "osgCamCtl/RoadmapNode.h"

namespace camctl::viewer {

class ViewerCameras {
 public:
  enum Index : unsigned { Trackball, Flight, Drive, Terrain, Transition, Follow, Spectator };

  // `roadmap` may be null; with one, it needs its collision scene (RoadmapSource's have).
  static osg::ref_ptr<osgGA::KeySwitchMatrixManipulator> make(osgCamCtl::RoadmapNode* roadmap);
};

}  // namespace camctl::viewer
