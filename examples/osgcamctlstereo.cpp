// osgcamctlstereo: the kit's StereoRig (thesis ch. 4): an anaglyph whose perceived depth
// stays inside [-8, 14] cm on a desktop monitor while you move (trackball).
//   osgcamctlstereo [MODEL]   (default: the sample house)
#include <osgCamCtl/StereoRig.h>
#include <osgDB/ReadFile>
#include <osgGA/TrackballManipulator>
#include <osgViewer/Viewer>

int main(int argc, char** argv) {
  const std::string model = argc > 1 ? argv[1] : CAMCTL_SOURCE_DIR "/media/scenes/house.osgt";
  osg::ref_ptr<osg::Node> level = osgDB::readRefNodeFile(model);
  if (!level) return 2;
  osg::ref_ptr<osgCamCtl::StereoRig> rig =
      new osgCamCtl::StereoRig(camctl::Display::pc(), camctl::DepthRange{-8.0, 14.0});
  rig->setOutput(osgCamCtl::StereoRig::Anaglyph);
  rig->addChild(level);
  osgViewer::Viewer viewer;
  viewer.setUpViewInWindow(40, 40, 1280, 720);
  viewer.setSceneData(rig);
  viewer.setCameraManipulator(new osgGA::TrackballManipulator);
  return viewer.run();
}
