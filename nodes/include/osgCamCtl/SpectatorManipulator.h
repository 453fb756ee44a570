#pragma once
// SpectatorManipulator: a spectator camera among several tracked nodes (players), thesis
// ch. 3 §4.3 (Fig. 20, "target switching"). It follows the current target with the follow
// camera of §4.2 (FollowManipulator: local ray-cast model bridged by the dynamic planner);
// switching to another target — switchTo(index), nextTarget() or the switch key — starts a
// smooth visibility-aware transition (camctl::DynamicPlanner, ch. 3 §3.1) from the current
// eye to the follow position of the new target, looking at it, with end and focus updated
// every frame while the target keeps moving, so the new player comes into view as quickly
// as possible and the viewer sees the way between the two instead of a cut.
//
//   auto camera = new osgCamCtl::SpectatorManipulator(roadmapNode);  // or (roadmap, scene)
//   camera->addTarget(playerA);
//   camera->addTarget(playerB);
//   viewer.setCameraManipulator(camera);
//   camera->switchTo(1);                   // or press the switch key (default Tab)
#include <vector>

#include <osg/observer_ptr>
#include <osgGA/GUIEventAdapter>

#include "osgCamCtl/FollowManipulator.h"

namespace osgCamCtl {

class SpectatorManipulator : public FollowManipulator {
 public:
  // Tab: 't' is osgviewer's texture toggle (osgGA::StateSetManipulator).
  static constexpr int kDefaultSwitchKey = osgGA::GUIEventAdapter::KEY_Tab;

  SpectatorManipulator();
  // FollowManipulator's: (RoadmapNode*, maps) and (roadmap, collision scene, maps).
  using FollowManipulator::FollowManipulator;
  // Copies the settings, the targets and the current one (the tracked node).
  SpectatorManipulator(const SpectatorManipulator& other,
                       const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY);
  META_Object(osgCamCtl, SpectatorManipulator);

  // The tracked nodes (observed). The first one added becomes the current target.
  // Throws camctl::Error for a null node.
  void addTarget(osg::Node* node);
  std::size_t getNumTargets() const { return _targets.size(); }
  osg::Node* getTarget(std::size_t index) const;
  // Starts the transition to target `index` (nothing if it is already the current one).
  // Throws camctl::Error for an index out of range or a target that no longer exists.
  void switchTo(std::size_t index);
  // The next target, cyclic (as the switch key does). Throws camctl::Error without targets.
  void nextTarget();
  // The tracked node's index among the targets (-1: none, or it is not one of them).
  int getCurrentTarget() const;
  // Whether the camera is still on its way to the current target (planned motion).
  bool isSwitching() const { return isPlanning(); }

  // The key (osgGA::GUIEventAdapter::KeySymbol or character) that goes to the next target.
  void setSwitchKey(int key) { _switchKey = key; }
  int getSwitchKey() const { return _switchKey; }

 protected:
  ~SpectatorManipulator() override;
  // The switch key, then the avatar's keys.
  bool handleEvent(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter& aa) override;
  void addUsage(osg::ApplicationUsage& usage) const override;

 private:
  std::vector<osg::observer_ptr<osg::Node>> _targets;
  int _switchKey = kDefaultSwitchKey;
};

}  // namespace osgCamCtl
