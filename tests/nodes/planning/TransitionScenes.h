#pragma once
// The scene of the transition node tests: the divided hall of the planning tests
// (tests/core/planning/PlanningScenes.h: a 24 x 12 x 4 hall split by a wall at y ≈ 7 from
// x = 6 to 18) as OSG geometry, with its roadmap built through RoadmapNode::build (which
// keeps the Bullet scene for CPU occlusion maps), with the planning tests' coarse
// settings (camctl::test::coarseSettings). Built once per test binary (~1 s).
#include <osg/Geode>
#include <osg/Group>
#include <osg/Matrixd>
#include <osg/Vec3d>
#include <osg/Vec4>
#include <osg/Vec4d>
#include <osgGA/EventQueue>

#include <cmath>

#include "../../core/planning/PlanningScenes.h"
#include "PlannerLockStep.h"
#include "TriangleGeode.h"
#include "osgCamCtl/HeadlessContext.h"
#include "osgCamCtl/RoadmapNode.h"
#include "osgCamCtl/TransitionManipulator.h"

namespace transition_test {

struct Hall {
  osg::ref_ptr<osg::Geode> node =
      camctl_test::geodeOf(camctl::test::dividedHall(), osg::Vec4(0.8f, 0.8f, 0.8f, 1.0f));
  osg::ref_ptr<osgCamCtl::RoadmapNode> roadmap =
      osgCamCtl::RoadmapNode::build(*node, camctl::test::coarseSettings());
};

constexpr double kFrame = 1.0 / 30.0;

inline Hall& hall() {
  static Hall instance;
  return instance;
}

// Where `p` lands in normalized device coordinates of a camera (w > 0: in front).
inline osg::Vec4d clipOf(const osg::Vec3d& p, const osg::Matrixd& view,
                         const osg::Matrixd& projection) {
  return osg::Vec4d(p, 1.0) * view * projection;
}

// A viewer rendering the hall through a headless context, frames at 30 Hz simulation time.
// A TransitionManipulator's dynamic planner runs in lock step with the frames
// (PlannerLockStep.h): each frame waits until it has caught up.
class Flight {
 public:
  // `scene`: the hall unless given (e.g. an empty group: nothing to pick).
  explicit Flight(osgGA::CameraManipulator* manipulator, osg::Node* scene = nullptr)
      : _context(48, 48),
        _root(new osg::Group),
        _transition(dynamic_cast<osgCamCtl::TransitionManipulator*>(manipulator)) {
    _root->addChild(scene ? scene : hall().node.get());
    _context.setSceneData(_root.get());
    _context.camera()->setProjectionMatrixAsPerspective(70.0, 1.0, 0.05, 100.0);
    _context.viewer().setCameraManipulator(manipulator);
    events().windowResize(0, 0, 48, 48);  // window coordinates of the mouse events
    frame();
  }
  void frame() {
    _time += kFrame;
    _context.makeCurrent();
    _context.viewer().frame(_time);
    catchUp();
  }
  osg::Group* root() { return _root.get(); }
  osgCamCtl::HeadlessContext& context() { return _context; }
  osgGA::EventQueue& events() { return *_context.viewer().getEventQueue(); }
  // Whether `p` projects inside the view of the last frame (in front of the camera).
  bool inView(const osg::Vec3d& p) {
    const osg::Vec4d clip =
        clipOf(p, _context.camera()->getViewMatrix(), _context.camera()->getProjectionMatrix());
    if (!(clip.w() > 0.0)) return false;
    return std::abs(clip.x() / clip.w()) <= 1.0 && std::abs(clip.y() / clip.w()) <= 1.0;
  }

 private:
  void catchUp() {
    if (!_transition) return;
    ASSERT_TRUE(camctl_test::plannerCaughtUp(_transition->getDynamicPlanner()))
        << "at t = " << _time << " s";
  }

  osgCamCtl::HeadlessContext _context;
  osg::ref_ptr<osg::Group> _root;
  osgCamCtl::TransitionManipulator* _transition;  // null: another manipulator
  double _time = 0.0;
};

}  // namespace transition_test
