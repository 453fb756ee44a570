// osgcamctltransition: a level with the kit's TransitionManipulator (thesis ch. 3), as
// OSG's own examples show one node each. Drag to orbit, Shift + click to fly to what you
// see, 'h' for help.   osgcamctltransition [MODEL]   (default: the sample town)
#include <osgCamCtl/RoadmapNode.h>
#include <osgCamCtl/TransitionManipulator.h>
#include <osgDB/ReadFile>
#include <osgViewer/Viewer>
#include <osgViewer/ViewerEventHandlers>

int main(int argc, char** argv) {
  const std::string model = argc > 1 ? argv[1] : CAMCTL_SOURCE_DIR "/media/scenes/town.osgt";
  osg::ref_ptr<osg::Node> level = osgDB::readRefNodeFile(model);
  if (!level) return 2;
  osg::ref_ptr<osgCamCtl::RoadmapNode> roadmap = osgCamCtl::RoadmapNode::build(
      *level, camctl::RoadmapSettings{.cellSize = 2.5f, .visibilityDistance = 0.3f});
  osgViewer::Viewer viewer;
  viewer.setUpViewInWindow(40, 40, 1280, 720);
  viewer.setSceneData(level);
  viewer.setCameraManipulator(new osgCamCtl::TransitionManipulator(roadmap.get()));
  viewer.addEventHandler(new osgViewer::HelpHandler);
  viewer.addEventHandler(new osgViewer::StatsHandler);
  return viewer.run();
}
