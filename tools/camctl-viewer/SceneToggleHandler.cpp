#include "SceneToggleHandler.h"

namespace camctl::viewer {

bool SceneToggleHandler::handle(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter& aa) {
  if (ea.getHandled() || ea.getEventType() != osgGA::GUIEventAdapter::KEYDOWN) return false;
  switch (ea.getKey()) {
    case kStereoKey:
      _scene.setStereo(!_scene.stereo());
      break;
    case kRoadmapKey:
      _scene.setRoadmapShown(!_scene.roadmapShown());
      break;
    case kBalanceKey:
      _scene.setBalanced(!_scene.balanced());
      break;
    default:
      return false;
  }
  aa.requestRedraw();
  return true;
}

void SceneToggleHandler::getUsage(osg::ApplicationUsage& usage) const {
  usage.addKeyboardMouseBinding("F2", "Toggle anaglyph stereo (StereoRig, red left eye)");
  if (_scene.roadmap())
    usage.addKeyboardMouseBinding("F3", "Toggle the roadmap's spheres and portals");
  if (_scene.hasBalance())
    usage.addKeyboardMouseBinding("F4", "Toggle the color balance (ColorBalancePass)");
}

}  // namespace camctl::viewer
