// osgcamctlfollow: the kit's FollowManipulator (thesis ch. 3 §4.2) behind its keyboard
// avatar: W / S walk, A / D turn, Space / C up and down; the dynamic planner bridges
// every jump of the ray-cast camera.   osgcamctlfollow [MODEL]   (default: the arena)
#include <osgCamCtl/FollowManipulator.h>
#include <osgCamCtl/RoadmapNode.h>
#include <osgDB/ReadFile>
#include <osgViewer/Viewer>

int main(int argc, char** argv) {
  const std::string model = argc > 1 ? argv[1] : CAMCTL_SOURCE_DIR "/media/scenes/arena.osgt";
  osg::ref_ptr<osg::Node> level = osgDB::readRefNodeFile(model);
  if (!level) return 2;
  osg::ref_ptr<osgCamCtl::RoadmapNode> roadmap = osgCamCtl::RoadmapNode::build(
      *level, camctl::RoadmapSettings{.cellSize = 1.0f, .visibilityDistance = 0.5f});
  osg::ref_ptr<osgCamCtl::FollowManipulator> camera =
      new osgCamCtl::FollowManipulator(roadmap->getRoadmap(), roadmap->getCollision());
  osg::ref_ptr<osg::Group> scene = new osg::Group;
  scene->addChild(level);
  scene->addChild(camera->getAvatar());  // the ball the keys drive
  osgViewer::Viewer viewer;
  viewer.setUpViewInWindow(40, 40, 1280, 720);
  viewer.setSceneData(scene);
  viewer.setCameraManipulator(camera);
  return viewer.run();
}
