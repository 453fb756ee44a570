#pragma once
// The scene graph of camctl-viewer and its three toggles (SceneToggleHandler):
//
//   root ─┬─ [ColorBalancePass] ─ [StereoRig] ─ content ─┬─ the models
//         │   (F4, when given)     (F2, anaglyph)         └─ RoadmapNode (F3: spheres, portals)
//         └─ hud: the handlers' on-screen cameras when rendering headless (HeadlessHud)
//
// A toggle re-links the chain (the nodes persist, so the rig's controller and the
// balance's field are made once).
#include <osg/Group>
#include <osg/ref_ptr>

#include "osgCamCtl/ColorBalancePass.h"
#include "osgCamCtl/RoadmapNode.h"
#include "osgCamCtl/StereoRig.h"

namespace camctl::viewer {

class ViewerScene {
 public:
  // `roadmap` and `balance` may be null (their toggles then do nothing).
  ViewerScene(osg::ref_ptr<osg::Node> models, osg::ref_ptr<osgCamCtl::RoadmapNode> roadmap,
              osg::ref_ptr<osgCamCtl::ColorBalancePass> balance);

  osg::Group* root() const { return _root.get(); }
  osg::Node* models() const { return _models.get(); }
  osg::Group* hud() const { return _hud.get(); }
  osgCamCtl::RoadmapNode* roadmap() const { return _roadmap.get(); }
  // Shown with the models (e.g. the follow camera's keyboard avatar), not part of them.
  void addExtra(osg::Node* node) { _content->addChild(node); }
  bool hasBalance() const { return _balance.valid(); }

  void setStereo(bool on);
  bool stereo() const { return _stereo; }
  void setRoadmapShown(bool on);
  bool roadmapShown() const { return _roadmapShown; }
  void setBalanced(bool on);
  bool balanced() const { return _balanced; }

 private:
  void relink();

  osg::ref_ptr<osg::Node> _models;
  osg::ref_ptr<osgCamCtl::RoadmapNode> _roadmap;
  osg::ref_ptr<osgCamCtl::ColorBalancePass> _balance;
  osg::ref_ptr<osgCamCtl::StereoRig> _rig;  // made at the first F2
  osg::ref_ptr<osg::Group> _root, _content, _hud;
  bool _stereo = false, _roadmapShown = false, _balanced = false;
};

}  // namespace camctl::viewer
