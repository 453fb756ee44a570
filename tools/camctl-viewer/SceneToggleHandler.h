#pragma once
// The kit's toggles of camctl-viewer, as an osgGA event handler (listed by the help
// handler): F2 anaglyph stereo (osgCamCtl::StereoRig), F3 the roadmap's spheres and
// portals, F4 the color balance. Function keys, so that none collides with osgviewer's
// handlers (s f h c w l b t z) or the cameras' keys (1-7, space, n, Tab, arrows).
#include <osg/ApplicationUsage>
#include <osgGA/GUIEventHandler>

#include "ViewerScene.h"

namespace camctl::viewer {

class SceneToggleHandler : public osgGA::GUIEventHandler {
 public:
  static constexpr int kStereoKey = osgGA::GUIEventAdapter::KEY_F2;
  static constexpr int kRoadmapKey = osgGA::GUIEventAdapter::KEY_F3;
  static constexpr int kBalanceKey = osgGA::GUIEventAdapter::KEY_F4;

  explicit SceneToggleHandler(ViewerScene& scene) : _scene(scene) {}

  bool handle(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter& aa) override;
  using osgGA::GUIEventHandler::handle;
  void getUsage(osg::ApplicationUsage& usage) const override;

 private:
  ViewerScene& _scene;  // outlives the viewer's handlers (both live in main's run)
};

}  // namespace camctl::viewer
