#pragma once
// FollowManipulator: a third-person camera following a tracked node (the avatar), thesis
// ch. 3 §4.2 (Fig. 18) with the risk prediction of §3.4 (Fig. 14, 19).
//
// The local model is the classic ray-cast camera: the desired camera sits at a fixed
// distance and elevation angle behind the avatar's heading (the horizontal direction of
// its velocity, by finite differences of its world bounding-sphere centre); if geometry
// blocks the line of sight, a ray cast from the avatar (camctl::CollisionScene) puts the
// desired camera in front of the nearest occluder: the model "jumps". Those
// discontinuities are bridged by the global planner (§3.4: the local model's current and
// next positions as start and end, the avatar as focus): while the desired position moves
// continuously and the straight way to it stays inside the free roadmap spheres, the camera
// chases it directly at no more than the maximum speed; when it jumps by more than the jump
// threshold, or the straight move is blocked or leaves the spheres, the camera travels a
// camctl::DynamicPlanner path (ch. 3 §3.1) from where it is to the desired position, with
// end and focus updated every frame, until the straight way is clear again. Either way
// the camera moves at most maxSpeed·dt per frame and stays in the free spheres (shrunk by
// the camera radius), so it never jumps nor enters geometry.
//
// Risk prediction (optional): camctl::RiskPredictor looks ahead of the moving avatar for
// the first roadmap sphere whose visibility from the camera is below p_p; when it finds
// one, the local model's heading is aligned with the projected risk direction, so the
// camera swings round before the avatar escapes behind a corner (Fig. 14).
//
//   auto camera = new osgCamCtl::FollowManipulator(roadmapNode);  // or (roadmap, scene)
//   camera->setTrackedNode(avatar);
//   viewer.setCameraManipulator(camera);
//
// Without a tracked node the camera follows its own avatar (getAvatar(): a small ball the
// application may add to its scene), driven from the keyboard as in games: W / S forward
// and back along its heading, A / D turn left and right, Space up, C down; the avatar
// is kept its radius away from the geometry (it slides along walls). It starts in the
// free roadmap nearest to the scene's centre, or, when the camera was switched in
// (setByMatrix, e.g. osgGA::KeySwitchMatrixManipulator), nearest to the point the camera
// looks at; then the camera keeps the view until a key drives the avatar, and flies a
// planned transition behind it.
//
// The camera looks at the avatar with a rate-limited look direction and the fixed up
// axis +z. Time is the viewer's simulation time (FRAME events), or advance(time) in loops
// without an osgViewer. Setters throw camctl::Error naming the bad value.
#include <memory>
#include <optional>
#include <string>

#include <osg/MatrixTransform>
#include <osg/Node>
#include <osg/Vec3d>
#include <osg/observer_ptr>

#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/DynamicPlanner.h"
#include "camctl/planning/OcclusionMapSource.h"
#include "camctl/planning/RiskPredictor.h"
#include "camctl/planning/Roadmap.h"
#include "osgCamCtl/PlannedCameraManipulator.h"

namespace osgCamCtl {

class RoadmapNode;

class FollowManipulator : public PlannedCameraManipulator {
 public:
  // How the camera moved in the last frame.
  enum Mode { Direct, Planned };

  static constexpr double kDefaultFollowDistance = 4.0;          // scene units
  static constexpr double kDefaultElevation = 0.35;              // rad above the horizontal
  static constexpr double kDefaultMaxSpeed = 8.0;                // scene units / s
  static constexpr float kDefaultCameraRadius = 0.2f;            // clearance, scene units
  static constexpr double kDefaultJumpThreshold = 1.0;           // scene units per frame
  static constexpr double kDefaultTurnRate = 6.283185307179586;  // rad / s
  static constexpr float kDefaultRiskLookahead = 1.0f;           // s (d_max = c·|v| + r_max)
  static constexpr float kDefaultRiskThreshold = 0.5f;           // p_p
  static constexpr double kDefaultAvatarSpeed = 3.0;             // scene units / s
  static constexpr double kDefaultAvatarTurnRate = 2.0;          // rad / s
  static constexpr float kDefaultAvatarRadius = 0.3f;            // scene units

  FollowManipulator();  // without roadmap and scene (e.g. read from a file): does nothing
  // Throws camctl::Error for a null roadmap or scene. `maps` (may be null: no occlusion-map
  // refinement) answers on the planning thread; an osg::Referenced one (e.g.
  // OcclusionMapRenderer) is kept alive by the manipulator, another must outlive it.
  FollowManipulator(std::shared_ptr<const camctl::Roadmap> roadmap,
                    std::shared_ptr<const camctl::CollisionScene> scene,
                    camctl::OcclusionMapSource* maps = nullptr);
  // The node's roadmap and collision scene. A node read from a .camroadmap file has no
  // collision: setNode() (the viewer calls it with the scene) finds the part of the scene
  // the roadmap was built from (RoadmapNode::attachCollision); until then frames do nothing
  // and getLastError() says why. `maps` as above. Throws camctl::Error for a null node.
  explicit FollowManipulator(RoadmapNode* roadmap, camctl::OcclusionMapSource* maps = nullptr);
  // Copies settings, roadmap, scene, maps and the tracked node; the copy starts afresh.
  FollowManipulator(const FollowManipulator& other,
                    const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY);
  META_Object(osgCamCtl, FollowManipulator);

  // --- run-time connections ---------------------------------------------------------
  // Throws camctl::Error for null pointers.
  void setRoadmap(std::shared_ptr<const camctl::Roadmap> roadmap,
                  std::shared_ptr<const camctl::CollisionScene> scene,
                  camctl::OcclusionMapSource* maps = nullptr);
  std::shared_ptr<const camctl::Roadmap> getRoadmap() const { return _roadmap; }
  std::shared_ptr<const camctl::CollisionScene> getCollisionScene() const { return _scene; }
  // The avatar (observed, not owned). Throws camctl::Error for null. A new node starts a
  // planned transition from the current eye to its follow position (see SpectatorManipulator).
  void setTrackedNode(osg::Node* node);
  osg::Node* getTrackedNode() const { return _tracked.get(); }
  // The keyboard avatar followed while no tracked node is set (see above).
  osg::Node* getAvatar() const { return _avatar.get(); }
  void setAvatarSpeed(double speed);  // > 0
  double getAvatarSpeed() const { return _avatarSpeed; }

  // --- settings (serialized) ---------------------------------------------------------
  // Also from PlannedCameraManipulator: setMaxSpeed (> 0), setTurnRate (> 0, rad/s) and
  // setCameraRadius (>= 0), with their getters.
  void setFollowDistance(double distance);  // > 0
  double getFollowDistance() const { return _distance; }
  void setElevation(double radians);  // in (-π/2, π/2)
  double getElevation() const { return _elevation; }
  // A desired position moving more than this in one frame is a jump (> 0).
  void setJumpThreshold(double threshold);
  double getJumpThreshold() const { return _jumpThreshold; }
  void setRiskPrediction(bool on) { _riskPrediction = on; }
  bool getRiskPrediction() const { return _riskPrediction; }
  // c of the risk search's reach d_max = c·|v| + r_max (ch. 3 §3.4): how many seconds of the
  // avatar's motion the search looks ahead (>= 0).
  void setRiskLookahead(float seconds);
  float getRiskLookahead() const { return _riskLookahead; }
  void setRiskThreshold(float p);  // p_p in (0, 1]
  float getRiskThreshold() const { return _riskThreshold; }

  // --- state -------------------------------------------------------------------------
  Mode getMode() const { return _mode; }
  bool isPlanning() const { return _mode == Planned; }
  // The local model of the last frame: heading (unit, horizontal), desired camera (after
  // the ray cast, before snapping into the free space), whether it was pulled in front of
  // an occluder, and the avatar's position and velocity.
  const osg::Vec3d& getHeading() const { return _heading; }
  const osg::Vec3d& getDesiredEye() const { return _desired; }
  bool isDesiredOccluded() const { return _desiredOccluded; }
  const osg::Vec3d& getTargetPosition() const { return _target; }
  const osg::Vec3d& getTargetVelocity() const { return _velocity; }
  // The risk found in the last frame (risk prediction on and the avatar moving).
  const std::optional<camctl::RiskPrediction>& getRisk() const { return _risk; }
  std::size_t getPlannedTransitions() const { return _plannedTransitions; }
  // The dynamic planner (null before the first frame with a roadmap).
  const camctl::DynamicPlanner* getDynamicPlanner() const { return _planner.get(); }

  // The local ray-cast model for an avatar at `target` with heading `heading`: the
  // desired eye; `occluded` says whether it was pulled in front of geometry.
  osg::Vec3d desiredEye(const osg::Vec3d& target, const osg::Vec3d& heading,
                        bool* occluded = nullptr) const;

  void advance(double time) override;

 protected:
  ~FollowManipulator() override;
  // Max speed and camera radius: the dynamic planner is rebuilt with them.
  void motionSettingChanged(MotionSetting setting, bool changed) override;
  // The avatar's keys.
  bool handleEvent(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter& aa) override;
  // The camera always follows (a tracked node or the avatar): the mouse does not move it.
  bool isNavigable() const override { return false; }
  bool usesMouse() const override { return false; }
  const camctl::CollisionScene* getNavigationScene() const override { return _scene.get(); }
  void addUsage(osg::ApplicationUsage& usage) const override;
  // setByMatrix(): the heading becomes the horizontal look direction and a planned move
  // ends; home(): back to the local model's position at the next frame.
  void placed(bool home) override;

  // Starts a planned transition to the follow position of the tracked node at the next
  // frame (target switching).
  void requestTransition() { _transitionRequested = true; }

 private:
  camctl::DynamicPlanner& planner();
  // The straight move a→b stays in line of sight and inside the free spheres.
  bool straightClear(const Eigen::Vector3f& a, const Eigen::Vector3f& b) const;
  void enterPlanned(const Eigen::Vector3f& end, const Eigen::Vector3f& focus);
  // Takes the roadmap node's roadmap and collision once it has both; false until then.
  bool connected();
  // The node followed now: the tracked node, else the avatar (moved by its keys first).
  osg::ref_ptr<osg::Node> followed(double dt);
  void moveAvatar(double dt);

  // Settings.
  double _distance = kDefaultFollowDistance;
  double _elevation = kDefaultElevation;
  double _jumpThreshold = kDefaultJumpThreshold;
  bool _riskPrediction = false;
  float _riskLookahead = kDefaultRiskLookahead;
  float _riskThreshold = kDefaultRiskThreshold;

  // Connections.
  std::shared_ptr<const camctl::Roadmap> _roadmap;
  std::shared_ptr<const camctl::CollisionScene> _scene;
  camctl::OcclusionMapSource* _maps = nullptr;
  osg::ref_ptr<osg::Referenced> _mapsHolder;  // keeps a Referenced source alive
  std::unique_ptr<camctl::DynamicPlanner> _planner;  // built on demand
  std::unique_ptr<camctl::RiskPredictor> _riskPredictor;
  float _sampleSpacing = 0.25f;  // of the straight-move test
  osg::observer_ptr<osg::Node> _tracked;
  osg::ref_ptr<osg::MatrixTransform> _avatar;
  double _avatarSpeed = kDefaultAvatarSpeed;
  double _avatarHeading = 0.0;  // rad about +z from +y
  bool _avatarPlaced = false;
  // Switched in (setByMatrix) while following the avatar: the camera keeps the view until
  // an avatar key is pressed, then flies a planned transition to it.
  bool _parked = false;
  unsigned _avatarKeys = 0;  // the avatar keys held (bits)

  // State.
  Mode _mode = Direct;
  bool _initialized = false;  // the eye was placed for the tracked node
  bool _transitionRequested = false;
  double _time = 0.0;
  bool _timeValid = false;
  bool _targetValid = false;  // _target holds last frame's avatar position
  osg::Vec3d _heading{0.0, 1.0, 0.0};
  osg::Vec3d _desired{0.0, 0.0, 0.0};
  bool _desiredOccluded = false;
  osg::Vec3d _target{0.0, 0.0, 0.0};
  osg::Vec3d _velocity{0.0, 0.0, 0.0};
  std::optional<camctl::RiskPrediction> _risk;
  std::size_t _plannedTransitions = 0;
};

}  // namespace osgCamCtl
