#include "ViewerScene.h"

namespace camctl::viewer {

ViewerScene::ViewerScene(osg::ref_ptr<osg::Node> models,
                         osg::ref_ptr<osgCamCtl::RoadmapNode> roadmap,
                         osg::ref_ptr<osgCamCtl::ColorBalancePass> balance)
    : _models(std::move(models)),
      _roadmap(std::move(roadmap)),
      _balance(std::move(balance)),
      _root(new osg::Group),
      _content(new osg::Group),
      _hud(new osg::Group) {
  _content->addChild(_models.get());
  if (_roadmap) _content->addChild(_roadmap.get());
  _balanced = _balance.valid();  // given on the command line: shown from the start
  relink();
}

void ViewerScene::setStereo(bool on) {
  if (on && !_rig) {
    _rig = new osgCamCtl::StereoRig;  // a desktop monitor and its comfort range
    _rig->setOutput(osgCamCtl::StereoRig::Anaglyph);
    _rig->setComputation(osgCamCtl::StereoRig::CpuReadback);  // works with any scene state
  }
  _stereo = on;
  relink();
}

void ViewerScene::setRoadmapShown(bool on) {
  if (!_roadmap) return;
  _roadmapShown = on;
  _roadmap->setVisualization(on ? osgCamCtl::RoadmapNode::Spheres | osgCamCtl::RoadmapNode::Portals
                                : osgCamCtl::RoadmapNode::None);
}

void ViewerScene::setBalanced(bool on) {
  if (!_balance) return;
  _balanced = on;
  relink();
}

void ViewerScene::relink() {
  osg::ref_ptr<osg::Group> top = _content;
  if (_rig) _rig->removeChildren(0, _rig->getNumChildren());
  if (_balance) _balance->removeChildren(0, _balance->getNumChildren());
  if (_stereo) {
    _rig->addChild(top.get());
    top = _rig;
  }
  if (_balanced) {
    _balance->addChild(top.get());
    top = _balance;
  }
  _root->removeChildren(0, _root->getNumChildren());
  _root->addChild(top.get());
  _root->addChild(_hud.get());
}

}  // namespace camctl::viewer
