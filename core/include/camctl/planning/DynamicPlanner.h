#pragma once
// Dynamic planning (thesis ch. 3 §3.1, Fig. 7): transitions replanned in a thread of their
// own while the camera travels, so moving start, end, focus or occluders never stall the
// application's frame loop. The state machine of Fig. 7:
//   1. an initial path from the camera to the end, looking at the focus;
//   2. a predicted switch point at distance d = t·v·α (eq. 6) ahead of the camera on the
//      current path (t: the last planning time, v: the camera's maximum speed, α: the
//      safety buffer, 1.5 by default);
//   3. a new search from that point with the latest end, focus and occluders;
//   4. the camera switches to the new path when it reaches the switch point; the distance
//      it travelled past the point carries over onto the new path, so buffers never add up;
//      a path that arrives after the camera passed its switch point is dropped and replanned.
// Occluders (§3.2) are Bullet shapes (camctl::Occluder: sphere, box, compound, mesh) moving
// every frame. Their bounding spheres invalidate roadmap edges and cast the shadow cones of
// eq. 7 (DynamicOccluders); their exact shapes go to the occlusion-map source before each
// search ("Extended Path Smoothing", Fig. 12), so the refinement sees the focus through
// gaps that the bounding spheres would close. The camera never steps into the latest
// occluders' bounding spheres (inflated by the camera radius) even while it is still on a path
// planned for older positions — it holds where it is and a new search starts; a search that finds
// no route past the occluders (a Partial plan while occluders are set) reports `blocked` and keeps
// the camera still instead of flying a partial path (Settings::holdWhenBlocked). The main thread
// calls advance() every frame; everything else may be called from any thread. GPU occlusion maps
// come through the OcclusionMapSource (e.g. the queued osgCamCtl::OcclusionMapRenderer, executed by
// the draw thread before it draws).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "camctl/planning/Occluder.h"
#include "camctl/planning/TransitionPlanner.h"

namespace camctl {

class DynamicPlanner {
 public:
  struct Settings {
    float maxSpeed = 1.0f;  // v, scene units per second
    float safety = 1.5f;    // α of eq. 6
    // Targets that move less than this (scene units) do not trigger a new search.
    float retargetDistance = 1e-3f;
    // A search that reaches the end only partially because of occluders keeps the camera
    // where it is (until a later search finds a route) instead of flying the partial path.
    bool holdWhenBlocked = true;
  };

  // One finished search: wall-clock latency and the planning thread's CPU time.
  struct PlanTiming {
    double wallMs = 0.0;
    double cpuMs = 0.0;
  };

  struct Status {
    std::size_t plans = 0;     // searches finished
    std::size_t switches = 0;  // paths taken over by the camera
    std::size_t late = 0;      // paths dropped because the camera had passed their start
    double lastPlanMs = 0.0;
    PlanStatus plan = PlanStatus::Complete;  // of the path the camera is on
    bool arrived = false;                    // at the end of the current (final) path
    // The last search found no route past the occluders; the camera is held.
    bool blocked = false;
    // Frames in which advance() refused a step into an occluder (the camera stood still).
    std::size_t holds = 0;
    double totalPlanCpuMs = 0.0;  // planning thread CPU time over all searches
    std::string error;            // the last planning error, if any
  };

  // `maps` (may be null) must outlive the planner and may be called from the planning thread.
  DynamicPlanner(std::shared_ptr<const Roadmap> roadmap, PlannerSettings planning,
                 OcclusionMapSource* maps, Settings settings);
  // Stops the thread (requestStop(), then waits for it).
  ~DynamicPlanner();
  DynamicPlanner(const DynamicPlanner&) = delete;
  DynamicPlanner& operator=(const DynamicPlanner&) = delete;

  // Places the camera and starts planning toward end, looking at focus. Throws
  // camctl::Error for non-finite points.
  void start(const Eigen::Vector3f& camera, const Eigen::Vector3f& end,
             const Eigen::Vector3f& focus);
  // Asks the thread to stop without waiting for it: an ongoing search is abandoned at its
  // next occlusion map (the map being rendered finishes first; an A* search without maps
  // runs to its end) and no new one starts. advance() keeps flying the current path. Lets
  // a program (or a test holding the thread at a slow map) shut several planners down at once.
  void requestStop();
  // Takes over a camera already flying `path` (e.g. a synchronously planned transition
  // whose focus started to move), `travelled` along it: the camera keeps flying it and the
  // next search branches off at the switch point ahead (Fig. 7), so the handover is seamless.
  // Throws camctl::Error for an empty path or non-finite targets.
  void follow(std::shared_ptr<const TransitionPath> path, float travelled,
              const Eigen::Vector3f& end, const Eigen::Vector3f& focus);
  void setTargets(const Eigen::Vector3f& end, const Eigen::Vector3f& focus);
  // The camera's maximum speed v of eq. 6 for the next searches' switch points (the camera's
  // steps are what advance() is given). Throws camctl::Error unless finite and > 0.
  void setMaxSpeed(float speed);
  float maxSpeed() const;
  // The occluders for the next searches (§3.2), at their current poses; none: an empty
  // std::vector<Occluder>(). Once they were set, the map source gets them before each
  // search, from the planning thread (the only thread that calls the source while the
  // planner lives); a planner never given occluders leaves the source's own alone.
  void setOccluders(std::vector<Occluder> occluders);
  // Spherical occluders: the same, through Occluder::sphere (throws camctl::Error for
  // non-finite spheres or radii ≤ 0).
  void setOccluders(const std::vector<Sphere>& spheres);

  // Main thread: moves the camera `distance` along its path (switching at the predicted
  // point) and returns where it is. Before the first path exists the camera stays put.
  Eigen::Vector3f advance(float distance);
  Eigen::Vector3f position() const;
  // Arc length left on the camera's current path (0 before the first path).
  float remaining() const;
  std::shared_ptr<const TransitionPath> path() const;
  Status status() const;

  // Per finished search, oldest first (the latest 100000).
  std::vector<PlanTiming> timings() const;

  // Blocks until `plans` searches have finished or the timeout passed; true if they have.
  bool waitForPlans(std::size_t plans, std::chrono::milliseconds timeout) const;
  // Blocks until the planning thread has caught up with every request made so far: no
  // search running and none due (a new path waiting for the camera at its switch point
  // counts as caught up: only advance() brings the camera there). True if it has, false
  // after `timeout`. Frame loops that must not depend on the machine's speed (tests,
  // replays, offline renders) call it after each frame to run the planner in lock step;
  // a real-time loop never waits for the thread (Fig. 7). After requestStop(): true once
  // the thread has left its search.
  bool waitUntilIdle(std::chrono::milliseconds timeout) const;

  const TransitionPlanner& transitionPlanner() const { return _planner; }

 private:
  struct Pending {
    std::shared_ptr<const TransitionPath> path;
    std::uint64_t basedOn = 0;  // generation of the path it branches off
    float switchAt = 0.0f;      // arc length on that path
    PlanStatus status = PlanStatus::Complete;
    Eigen::Vector3f end = Eigen::Vector3f::Zero();  // the end it was planned for
  };
  // The user's map source, checked for a stop request before and after every map.
  class StoppableMaps : public OcclusionMapSource {
   public:
    struct Stopped {};
    StoppableMaps(OcclusionMapSource* maps, const std::atomic<bool>& stop)
        : _maps(maps), _stop(stop) {}
    OcclusionMap render(const OcclusionMapView& view) override;
    std::optional<OcclusionMap::Pixel> pixel(const OcclusionMapView& view, int x, int y) override;
    void setOccluders(std::span<const Occluder> occluders) override;
    OcclusionMapSource* inner() const { return _maps; }

   private:
    OcclusionMapSource* _maps;
    const std::atomic<bool>& _stop;
  };

  void run();
  bool targetsMoved() const;  // with _mutex held
  // Drops any pending path and asks the thread for a new search (with _mutex held).
  void restartLocked();

  std::atomic<bool> _stopRequested{false};
  StoppableMaps _maps;
  TransitionPlanner _planner;
  Settings _settings;

  mutable std::mutex _mutex;
  mutable std::condition_variable _wake, _planned;
  bool _stop = false, _started = false, _replan = false;
  bool _searching = false;  // the thread works on a request (outside the lock)
  Eigen::Vector3f _camera = Eigen::Vector3f::Zero(), _end = Eigen::Vector3f::Zero(),
                  _focus = Eigen::Vector3f::Zero();
  Eigen::Vector3f _plannedEnd = Eigen::Vector3f::Zero(), _plannedFocus = Eigen::Vector3f::Zero();
  std::vector<Occluder> _occluders;      // exact shapes, for the map source
  std::vector<Sphere> _occluderSpheres;  // their bounding spheres
  bool _occludersGiven = false;          // setOccluders() was called: the source gets them
  std::vector<PlanTiming> _timings;
  std::shared_ptr<const TransitionPath> _path;         // the camera's
  std::uint64_t _generation = 0;                       // of _path
  Eigen::Vector3f _pathEnd = Eigen::Vector3f::Zero();  // the end _path was planned for
  float _travelled = 0.0f;                             // arc length on _path
  bool _held = false;                                  // the last advance() refused its step
  std::unique_ptr<Pending> _pending;
  Status _status;
  std::thread _thread;
};

}  // namespace camctl
