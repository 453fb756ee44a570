// osgcamctlbalance: the kit's ColorBalancePass (thesis ch. 5): the rendering pulled toward
// a warmer look by three sparse color correspondences (rendered sRGB -> wanted sRGB),
// through the normalized-RBF field in CIE Lab.   osgcamctlbalance [MODEL]   (default: town)
#include <camctl/color/ColorSpace.h>
#include <osgCamCtl/ColorBalancePass.h>
#include <osgDB/ReadFile>
#include <osgViewer/Viewer>

int main(int argc, char** argv) {
  const std::string model = argc > 1 ? argv[1] : CAMCTL_SOURCE_DIR "/media/scenes/town.osgt";
  osg::ref_ptr<osg::Node> level = osgDB::readRefNodeFile(model);
  if (!level) return 2;
  const auto pair = [](Eigen::Vector3d rendered, Eigen::Vector3d wanted) {
    return camctl::ColorCorrespondence{camctl::srgbToLab(rendered / 255.0),
                                       camctl::srgbToLab(wanted / 255.0)};
  };
  osg::ref_ptr<osgCamCtl::ColorBalancePass> balance = new osgCamCtl::ColorBalancePass;
  balance->setCorrespondences({pair({200, 200, 200}, {235, 215, 180}),
                               pair({90, 90, 90}, {110, 90, 70}),
                               pair({40, 60, 120}, {60, 60, 100})});
  balance->addChild(level);
  osgViewer::Viewer viewer;
  viewer.setUpViewInWindow(40, 40, 1280, 720);
  viewer.setSceneData(balance);
  return viewer.run();
}
