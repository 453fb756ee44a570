// The first code block of README.md, word for word (tests/examples checks that it is
// and runs it).
// README begin
#include <osgCamCtl/FollowManipulator.h>
#include <osgCamCtl/RoadmapNode.h>
#include <osgCamCtl/StereoRig.h>
#include <osgCamCtl/TransitionManipulator.h>
#include <osgViewer/Viewer>

// The kit in an application's viewer showing `level`, keeping `avatar` in view.
void addCamctl(osgViewer::Viewer& viewer, osg::Node* level, osg::Node* avatar) {
  // Planning (ch. 3): the level's visibility-aware roadmap as a node. Saved once, it reads
  // back with osgDB::readRefNodeFile("town.camroadmap"); its visualization is off by default.
  osg::ref_ptr<osgCamCtl::RoadmapNode> roadmap = osgCamCtl::RoadmapNode::build(
      *level, camctl::RoadmapSettings{.cellSize = 2.5f, .visibilityDistance = 0.3f});
  roadmap->saveRoadmap("town.camroadmap");

  // Stereo (ch. 4): perceived depth inside [-8, 14] cm on a desktop monitor, as an anaglyph.
  osg::ref_ptr<osgCamCtl::StereoRig> rig =
      new osgCamCtl::StereoRig(camctl::Display::pc(), camctl::DepthRange{-8.0, 14.0});
  rig->setOutput(osgCamCtl::StereoRig::Anaglyph);  // or SideBySide, TopBottom, Separate
  rig->addChild(level);
  viewer.setSceneData(rig);

  // Transitions (ch. 3 §2.2-2.3): fly to a point keeping the avatar in view; either order
  // with setCameraManipulator works. At rest the mouse orbits, pans and zooms about the
  // focus, and Shift + click flies to see what was clicked.
  osg::ref_ptr<osgCamCtl::TransitionManipulator> camera =
      new osgCamCtl::TransitionManipulator(roadmap.get());
  camera->transitionTo(osg::Vec3d(-5, -5, 2.5), avatar);
  viewer.setCameraManipulator(camera);
}

// A third-person camera (ch. 3 §4.2) behind `avatar`; without one it follows its own
// keyboard avatar (W A S D, Space, C).
osg::ref_ptr<osgCamCtl::FollowManipulator> followCamera(osgCamCtl::RoadmapNode& roadmap,
                                                        osg::Node* avatar) {
  osg::ref_ptr<osgCamCtl::FollowManipulator> follow =
      new osgCamCtl::FollowManipulator(roadmap.getRoadmap(), roadmap.getCollision());
  if (avatar) follow->setTrackedNode(avatar);
  return follow;
}
// README end
