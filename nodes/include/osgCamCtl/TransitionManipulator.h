#pragma once
// TransitionManipulator: an osgGA camera manipulator that flies visibility-aware camera
// transitions (thesis ch. 3 §2.2–2.3, Fig. 3): from the current eye position to an end
// point, planned with camctl::TransitionPlanner on a roadmap (coarse A* with eq. 1 costs,
// occlusion-map refinement, shrinking, Hermite smoothing) so that a focus point stays
// visible as long as possible, then travelled by arc length with a physically based
// motion model (MotionProfile: maximum speed and acceleration, easing in and out, exact
// arrival). The camera looks at the focus (a point, or a node followed through its world
// bounding-sphere centre every frame) with a rate-limited look direction and a fixed up
// axis.
//
//   auto camera = new osgCamCtl::TransitionManipulator(roadmapNode);  // CPU maps from its
//   viewer.setCameraManipulator(camera);                              // collision scene
//   camera->transitionTo(endPoint, avatarNode);
//
// Triggers: transitionTo(); inspect(point), which flies to a free viewpoint that sees the
// point from getPickDistance() (camctl::ViewpointFinder); Shift + left click, which picks
// the scene under the mouse (osgUtil::LineSegmentIntersector) and inspects the point hit,
// while the wheel during such a flight changes its distance; the station key (default
// 'n') cycles through the stations; a USER event whose user data is a
// TransitionManipulator::Target (e.g. viewer.getEventQueue()->userEvent(new Target(end,
// focus))). A transition requested while the camera moves is replanned from the current
// position and starts at the current speed, so it never jumps. Bad targets (NaN or
// infinite coordinates) make transitionTo() throw camctl::Error; from events they are
// rejected (the camera keeps its motion) and getLastError() says why, as for a click on
// the sky or on a point no free viewpoint sees. Targets outside the free roadmap are
// snapped by the planner (see the plan's warnings). At rest, the mouse orbits, pans and
// zooms about the focus (PlannedCameraManipulator), kept out of the geometry.
//
// Either order works: transitionTo() before viewer.setCameraManipulator() (whose home()
// places the camera) is replanned from the home position. home() and setByMatrix() place
// the camera; a transition that has not moved yet is replanned from there, one in flight
// ends there (the camera is where it was put, at rest, without focus).
//
// The collision scene (occlusion maps, the mouse's guard, the pick's line of sight) is
// the roadmap node's. A node read from a .camroadmap file has none: setNode() (the viewer
// calls it with the scene) finds the subgraph the roadmap was built from by its
// fingerprint and gives the node its collision. Without one the camera still plans, but
// without occlusion-map refinement: isRefining() says so, and it warns once.
//
// The first plan runs synchronously in transitionTo() (a few ms, ch. 3 Table 1), so the
// occlusion-map source must answer on the calling thread: RayCastOcclusionMapSource, or an
// OcclusionMapRenderer in Synchronous mode (a Queued renderer would wait for the frame
// that is calling it).
//
// Moving targets and occluders (ch. 3 §3.1–3.2): while occluders are set (setOccluders():
// camctl::Occluder shapes — sphere, box, compound, mesh, e.g. from makeOccluder(node) — or
// plain bounding spheres, updated by the application every frame) or the followed focus
// node moves, the transition is handed over to a camctl::DynamicPlanner: the camera keeps
// flying its path while the planner thread replans from the switch point ahead with the
// latest focus and occluders (Fig. 7), never enters an occluder, and holds still when the
// occluders block every route. The speed then eases in and out on the remaining path
// (maximum speed and acceleration as before). The map source is then also called from the
// planner thread (the default ray-cast maps are safe there); it gets the manipulator's
// occluders, exact shapes, before each plan (ch. 3 §3.2 "Extended Path Smoothing"; they
// replace any set on the source directly; a GPU source draws the occluder nodes of its
// scene instead).
//
// Time is the viewer's simulation time (viewer.frame(t)), which follows the reference
// time unless the application sets it.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <osg/Node>
#include <osg/Vec3d>
#include <osg/observer_ptr>

#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/DynamicPlanner.h"
#include "camctl/planning/Occluder.h"
#include "camctl/planning/OcclusionMapSource.h"
#include "camctl/planning/PlannerSettings.h"
#include "camctl/planning/Roadmap.h"
#include "camctl/planning/TransitionPlanner.h"
#include "osgCamCtl/MotionProfile.h"
#include "osgCamCtl/PlannedCameraManipulator.h"

namespace osgCamCtl {

class RoadmapNode;

class TransitionManipulator : public PlannedCameraManipulator {
 public:
  enum State { Idle, Moving };

  // Where the station key sends the camera and what it looks at there.
  struct Station {
    osg::Vec3d end;
    osg::Vec3d focus;
    bool operator==(const Station& o) const { return end == o.end && focus == o.focus; }
  };

  // The user data of a USER event that triggers a transition.
  class Target : public osg::Referenced {
   public:
    Target(const osg::Vec3d& end, const osg::Vec3d& focus) : end(end), focus(focus) {}
    Target(const osg::Vec3d& end, osg::Node* focusNode) : end(end), focusNode(focusNode) {}
    osg::Vec3d end;
    osg::Vec3d focus;  // used when focusNode is null
    osg::observer_ptr<osg::Node> focusNode;

   protected:
    ~Target() override = default;
  };

  static constexpr double kDefaultMaxSpeed = 5.0;                     // scene units / s
  static constexpr double kDefaultMaxAcceleration = 4.0;              // scene units / s²
  static constexpr double kDefaultTurnRate = 3.14159265358979323846;  // rad / s
  static constexpr int kDefaultStationKey = 'n';
  static constexpr double kDefaultPickDistance = 6.0;  // scene units

  TransitionManipulator();
  // `maps` (may be null: no refinement) must outlive the manipulator unless it is an
  // osg::Referenced (e.g. OcclusionMapRenderer), which the manipulator then keeps alive.
  explicit TransitionManipulator(std::shared_ptr<const camctl::Roadmap> roadmap,
                                 camctl::OcclusionMapSource* maps = nullptr);
  // The node's roadmap (read at each plan); without `maps`, occlusion maps are ray cast
  // on the node's collision scene when it has one.
  explicit TransitionManipulator(RoadmapNode* roadmap, camctl::OcclusionMapSource* maps = nullptr);
  // Copies the settings, stations, roadmap and map source; the copy is idle at the same eye.
  TransitionManipulator(const TransitionManipulator& other,
                        const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY);
  META_Object(osgCamCtl, TransitionManipulator);

  // --- roadmap and occlusion maps ----------------------------------------------------
  void setRoadmap(std::shared_ptr<const camctl::Roadmap> roadmap);
  void setRoadmapNode(RoadmapNode* node);
  std::shared_ptr<const camctl::Roadmap> getRoadmap() const;
  void setOcclusionMapSource(camctl::OcclusionMapSource* maps);
  camctl::OcclusionMapSource* getOcclusionMapSource() const;

  // --- settings (serialized); setters throw camctl::Error naming the bad value --------
  // Also from PlannedCameraManipulator: setMaxSpeed (> 0), setTurnRate (> 0, rad/s) and
  // setCameraRadius (>= 0, the planner's clearance from the geometry), with their getters.
  void setMaxAcceleration(double acceleration);  // > 0
  double getMaxAcceleration() const { return _settings.maxAcceleration; }
  // The planner's parameters (camctl::PlannerSettings; its camera radius is the one above):
  // α of ch. 3 eq. 1 (negative: automatic), refinement on/off, occlusion-map size.
  void setAlpha(float alpha);  // finite
  float getAlpha() const { return _settings.planner.alpha; }
  void setRefine(bool refine);
  bool getRefine() const { return _settings.planner.refine; }
  void setOcclusionMapSize(int size);  // 2..1024
  int getOcclusionMapSize() const { return _settings.planner.occlusionMapSize; }
  const camctl::PlannerSettings& getPlannerSettings() const { return _settings.planner; }
  // The fixed up axis of the view (non-zero; normalized).
  void setUpAxis(const osg::Vec3d& up);
  const osg::Vec3d& getUpAxis() const { return _up; }
  // The key (osgGA::GUIEventAdapter::KeySymbol or character) that goes to the next station.
  void setStationKey(int key) { _settings.stationKey = key; }
  int getStationKey() const { return _settings.stationKey; }
  // Show each planned path on the roadmap node (RoadmapNode::setHighlightedPath).
  void setHighlightPath(bool highlight) { _settings.highlightPath = highlight; }
  bool getHighlightPath() const { return _settings.highlightPath; }
  // How far from a picked point the camera ends (> 0, scene units); the wheel changes it
  // during a pick's flight.
  void setPickDistance(double distance);
  double getPickDistance() const { return _settings.pickDistance; }
  void setStations(const std::vector<Station>& stations);  // finite coordinates
  const std::vector<Station>& getStations() const { return _settings.stations; }
  void addStation(const osg::Vec3d& end, const osg::Vec3d& focus);

  // --- transitions -------------------------------------------------------------------
  // Plans from the current eye to `end` looking at `focus` and starts flying. Throws
  // camctl::Error for non-finite points, without a roadmap, or if the planner fails; the
  // current motion is kept then.
  void transitionTo(const osg::Vec3d& end, const osg::Vec3d& focus);
  void transitionTo(const osg::Vec3d& end, osg::Node* focus);
  // Flies to a free viewpoint at about getPickDistance() from `point` that sees it, and
  // looks at it; throws like transitionTo(), and when no free viewpoint sees the point.
  void inspect(const osg::Vec3d& point);
  // The point of the last inspect() while its flight lasts.
  const std::optional<osg::Vec3d>& getInspectedPoint() const { return _inspected; }
  // The next station (cyclic), as the station key does. Throws like transitionTo().
  void nextStation();
  // Ends the transition where the camera is (at rest).
  void stop();

  // --- moving occluders (ch. 3 §3.2) --------------------------------------------------
  // This frame's occluders at their current poses (none: an empty list).
  void setOccluders(std::vector<camctl::Occluder> occluders);
  // Spherical occluders, through camctl::Occluder::sphere. Throws camctl::Error for
  // non-finite spheres or radii <= 0.
  void setOccluders(const std::vector<camctl::Sphere>& occluders);
  const std::vector<camctl::Occluder>& getOccluders() const { return _occluders; }
  // The current transition runs on the dynamic planner (see above).
  bool isReplanning() const { return _dynamicMode; }
  // The dynamic planner (null until a transition needed it).
  const camctl::DynamicPlanner* getDynamicPlanner() const { return _dynamic.get(); }

  // --- state -------------------------------------------------------------------------
  State getState() const { return _state; }
  bool isMoving() const { return _state == Moving; }
  // Travelled share of the current (or last) path's length, in [0, 1].
  double getProgress() const;
  double getSpeed() const;                                   // along the path now
  double getDistanceTravelled() const { return _distance; }  // on the current path
  const MotionProfile& getProfile() const { return _profile; }
  // The current (or last) plan: status, warnings, path; null before the first transition.
  const camctl::TransitionPlan* getPlan() const { return _plan.get(); }
  int getStationIndex() const { return _stationIndex; }  // -1 before the first station
  // The point looked at now (the focus node's world bound centre when following one).
  osg::Vec3d getFocus() const;
  bool hasFocus() const { return _hasFocus; }

  // The collision scene the camera uses (the roadmap node's, or the one set here for a
  // plain roadmap); null: no refinement, unguarded mouse moves, no line of sight.
  void setCollisionScene(std::shared_ptr<const camctl::CollisionScene> scene);
  std::shared_ptr<const camctl::CollisionScene> getCollisionScene() const;
  // The planner refines with occlusion maps (a map source or a collision scene exists).
  bool isRefining() const;

  void advance(double time) override;

 protected:
  ~TransitionManipulator() override;
  // The camera radius goes to the planner settings (the planners are rebuilt).
  void motionSettingChanged(MotionSetting setting, bool changed) override;
  // The station key, USER targets, Shift + left click and the wheel during a pick's flight.
  bool handleEvent(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter& aa) override;
  bool isNavigable() const override { return _state == Idle; }
  const camctl::CollisionScene* getNavigationScene() const override;
  void addUsage(osg::ApplicationUsage& usage) const override;
  // A pan is the user taking the camera: the focus is dropped.
  void navigated(bool panned) override;
  void collisionAttached() override { invalidatePlanner(); }
  // setByMatrix(), home(): a transition that has not moved yet is replanned from the new
  // place, one in flight ends there (see above).
  void placed(bool home) override;

 private:
  // The scene point under the mouse, else an error for getLastError().
  void pick(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter& aa);

  const camctl::TransitionPlanner& planner();
  void startTransition(const osg::Vec3d& end, const osg::Vec3d& focus, osg::Node* focusNode);
  void invalidatePlanner();
  // Hands the moving camera over to the dynamic planner (ch. 3 §3.1).
  void enterDynamic();
  void advanceDynamic(double dt);

  // The settings (serialized) and what the camera plans on: both copied by the copy
  // constructor, unlike the state below.
  struct Settings {
    double maxAcceleration = kDefaultMaxAcceleration;
    camctl::PlannerSettings planner;  // cameraRadius follows getCameraRadius()
    int stationKey = kDefaultStationKey;
    double pickDistance = kDefaultPickDistance;
    bool highlightPath = false;
    std::vector<Station> stations;
  } _settings;
  struct Connections {
    std::shared_ptr<const camctl::Roadmap> roadmap;
    camctl::OcclusionMapSource* maps = nullptr;
    osg::ref_ptr<osg::Referenced> mapsHolder;                 // keeps a Referenced source alive
    std::shared_ptr<const camctl::CollisionScene> collision;  // setCollisionScene()
  } _connections;
  std::shared_ptr<camctl::OcclusionMapSource> _collisionMaps;     // from the node's collision
  std::shared_ptr<const camctl::CollisionScene> _collisionScene;  // what it ray casts
  bool _warnedUnrefined = false;
  std::unique_ptr<camctl::TransitionPlanner> _transitionPlanner;  // built on demand
  std::shared_ptr<const camctl::Roadmap> _plannedRoadmap;         // what it was built for
  camctl::OcclusionMapSource* _plannedMaps = nullptr;

  // Motion.
  State _state = Idle;
  std::shared_ptr<camctl::TransitionPlan> _plan;
  MotionProfile _profile;
  double _time = 0.0;  // of the last advance()
  bool _timeValid = false;
  double _transitionStart = 0.0;  // time the current profile started
  bool _startPending = false;     // starts at the first advance() (no time seen yet)
  double _distance = 0.0;         // travelled on the current path
  bool _hasFocus = false;
  osg::Vec3d _focus;
  osg::observer_ptr<osg::Node> _focusNode;
  int _stationIndex = -1;
  bool _advancedSincePlan = false;  // the current transition has moved
  std::optional<osg::Vec3d> _inspected;

  // Dynamic replanning (ch. 3 §3.1–3.2).
  std::vector<camctl::Occluder> _occluders;
  std::unique_ptr<camctl::DynamicPlanner> _dynamic;  // built on demand
  bool _dynamicMode = false;
  double _dynamicSpeed = 0.0;
  osg::Vec3d _end;           // of the current transition
  osg::Vec3d _plannedFocus;  // the focus the synchronous plan was made for
};

}  // namespace osgCamCtl
