#include "camctl/planning/DynamicPlanner.h"

#include <algorithm>
#include <cmath>
#include <ctime>

#include "camctl/Error.h"
#include "camctl/geometry/ClosestPoint.h"

namespace camctl {

namespace {

double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// The (inflated) occluder the camera would enter, or be pushed deeper into, moving a→b.
bool entersOccluder(const std::vector<Sphere>& occluders, float cameraRadius,
                    const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  for (const Sphere& o : occluders) {
    const float r = o.radius + cameraRadius;
    const float closest = (closestPointOnSegment(o.center, a, b) - o.center).norm();
    if (closest > r) continue;
    // Already inside (the occluder moved onto the camera): moving away is allowed.
    if ((a - o.center).norm() <= r && (b - o.center).norm() > (a - o.center).norm()) continue;
    return true;
  }
  return false;
}

}  // namespace

DynamicPlanner::DynamicPlanner(std::shared_ptr<const Roadmap> roadmap, PlannerSettings planning,
                               OcclusionMapSource* maps, Settings settings)
    : _maps(maps, _stopRequested),
      _planner(std::move(roadmap), std::move(planning), maps ? &_maps : nullptr),
      _settings(settings) {
  if (!std::isfinite(settings.maxSpeed) || !(settings.maxSpeed > 0.0f) ||
      !std::isfinite(settings.safety) || settings.safety < 1.0f ||
      !std::isfinite(settings.retargetDistance) || settings.retargetDistance < 0.0f)
    throw Error("dynamic planner: need max speed > 0, safety ≥ 1 and retarget distance ≥ 0");
  _thread = std::thread([this] { run(); });
}

OcclusionMap DynamicPlanner::StoppableMaps::render(const OcclusionMapView& view) {
  if (_stop.load()) throw Stopped{};
  OcclusionMap map = _maps->render(view);
  if (_stop.load()) throw Stopped{};
  return map;
}

std::optional<OcclusionMap::Pixel> DynamicPlanner::StoppableMaps::pixel(
    const OcclusionMapView& view, int x, int y) {
  if (_stop.load()) throw Stopped{};
  return _maps->pixel(view, x, y);
}

void DynamicPlanner::StoppableMaps::setOccluders(std::span<const Occluder> occluders) {
  if (_maps) _maps->setOccluders(occluders);
}

DynamicPlanner::~DynamicPlanner() {
  requestStop();
  _thread.join();
}

void DynamicPlanner::requestStop() {
  _stopRequested = true;
  {
    std::lock_guard lock(_mutex);
    _stop = true;
  }
  _wake.notify_all();
  _planned.notify_all();  // waitUntilIdle() returns: nothing more will be planned
}

void DynamicPlanner::start(const Eigen::Vector3f& camera, const Eigen::Vector3f& end,
                           const Eigen::Vector3f& focus) {
  if (!camera.allFinite() || !end.allFinite() || !focus.allFinite())
    throw Error("dynamic planner: camera, end and focus must be finite");
  {
    std::lock_guard lock(_mutex);
    _camera = camera;
    _end = end;
    _focus = focus;
    _path.reset();
    _travelled = 0.0f;
    restartLocked();
  }
  _wake.notify_all();
}

void DynamicPlanner::follow(std::shared_ptr<const TransitionPath> path, float travelled,
                            const Eigen::Vector3f& end, const Eigen::Vector3f& focus) {
  if (!path || path->empty()) throw Error("dynamic planner: the path to follow is empty");
  if (!std::isfinite(travelled) || !end.allFinite() || !focus.allFinite())
    throw Error("dynamic planner: travelled distance, end and focus must be finite");
  {
    std::lock_guard lock(_mutex);
    _travelled = std::clamp(travelled, 0.0f, path->length());
    _camera = path->position(_travelled);
    _pathEnd = path->position(path->length());
    _path = std::move(path);
    _end = end;
    _focus = focus;
    restartLocked();
  }
  _wake.notify_all();
}

void DynamicPlanner::restartLocked() {
  _pending.reset();
  ++_generation;
  _started = true;
  _replan = true;
  _held = false;
  _status.arrived = false;
  _status.blocked = false;
}

float DynamicPlanner::remaining() const {
  std::lock_guard lock(_mutex);
  return _path ? std::max(0.0f, _path->length() - _travelled) : 0.0f;
}

void DynamicPlanner::setTargets(const Eigen::Vector3f& end, const Eigen::Vector3f& focus) {
  if (!end.allFinite() || !focus.allFinite())
    throw Error("dynamic planner: end and focus must be finite");
  {
    std::lock_guard lock(_mutex);
    _end = end;
    _focus = focus;
    if (targetsMoved()) _replan = true;
  }
  _wake.notify_all();
}

void DynamicPlanner::setOccluders(std::vector<Occluder> occluders) {
  std::vector<Sphere> spheres = boundingSpheres(occluders);
  {
    std::lock_guard lock(_mutex);
    _occluders = std::move(occluders);
    _occluderSpheres = std::move(spheres);
    _occludersGiven = true;
    _replan = true;
  }
  _wake.notify_all();
}

void DynamicPlanner::setOccluders(const std::vector<Sphere>& spheres) {
  setOccluders(sphereOccluders(spheres));
}

void DynamicPlanner::setMaxSpeed(float speed) {
  if (!std::isfinite(speed) || !(speed > 0.0f)) throw Error("dynamic planner: need max speed > 0");
  std::lock_guard lock(_mutex);
  _settings.maxSpeed = speed;
}

float DynamicPlanner::maxSpeed() const {
  std::lock_guard lock(_mutex);
  return _settings.maxSpeed;
}

bool DynamicPlanner::targetsMoved() const {
  return (_end - _plannedEnd).norm() > _settings.retargetDistance ||
         (_focus - _plannedFocus).norm() > _settings.retargetDistance;
}

Eigen::Vector3f DynamicPlanner::advance(float distance) {
  std::lock_guard lock(_mutex);
  if (!_path) return _camera;
  const float before = _travelled;
  _travelled += std::max(0.0f, distance);
  bool switched = false;
  if (_pending && _pending->basedOn == _generation && _travelled >= _pending->switchAt) {
    // Switch; what the camera travelled past the switch point carries over.
    const float overshoot = _travelled - _pending->switchAt;
    _path = std::move(_pending->path);
    _pathEnd = _pending->end;
    _status.plan = _pending->status;
    _pending.reset();
    ++_generation;
    ++_status.switches;
    _travelled = overshoot;
    switched = true;
    _replan = _replan || targetsMoved();
    _wake.notify_all();
  }
  _travelled = std::min(_travelled, _path->length());
  Eigen::Vector3f next = _path->position(_travelled);
  // The arc-length parametrisation of the smoothed path is approximate, and a new path may
  // start a little off the switch point (a snapped start): never let the camera move more
  // than `distance` in space (the maximum speed per frame).
  const float limit = std::max(0.0f, distance);
  for (int k = 0; k < 3 && (next - _camera).norm() > limit; ++k) {
    _travelled = std::max(switched ? 0.0f : before, _travelled - ((next - _camera).norm() - limit));
    next = _path->position(_travelled);
  }
  if (!_occluderSpheres.empty() &&
      entersOccluder(_occluderSpheres, _planner.coarsePlanner().settings().cameraRadius, _camera,
                     next)) {
    // §3.2: never fly into an occluder that moved onto a path planned for older positions:
    // hold and replan from where the camera stands. A pending path branching off further
    // ahead cannot be reached any more.
    _travelled = switched ? 0.0f : before;
    if (_pending && _pending->switchAt > _travelled) _pending.reset();
    _held = true;
    ++_status.holds;
    _replan = true;
    _wake.notify_all();
  } else {
    _camera = next;
    _held = false;
  }
  // At the end of a path planned for the current end (a moving focus or occluder updates
  // keep the thread searching, but the camera is where it was sent). The path's own end
  // counts, not the last search's: a search for a new end that came too late and was
  // dropped leaves the camera on the old path.
  _status.arrived = !_pending && (_end - _pathEnd).norm() <= _settings.retargetDistance &&
                    !_status.blocked && _travelled >= _path->length();
  return _camera;
}

Eigen::Vector3f DynamicPlanner::position() const {
  std::lock_guard lock(_mutex);
  return _camera;
}

std::shared_ptr<const TransitionPath> DynamicPlanner::path() const {
  std::lock_guard lock(_mutex);
  return _path;
}

DynamicPlanner::Status DynamicPlanner::status() const {
  std::lock_guard lock(_mutex);
  return _status;
}

std::vector<DynamicPlanner::PlanTiming> DynamicPlanner::timings() const {
  std::lock_guard lock(_mutex);
  return _timings;
}

bool DynamicPlanner::waitForPlans(std::size_t plans, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(_mutex);
  return _planned.wait_for(lock, timeout, [&] { return _status.plans >= plans; });
}

bool DynamicPlanner::waitUntilIdle(std::chrono::milliseconds timeout) const {
  std::unique_lock lock(_mutex);
  // Not searching, and (unless stopped) the thread's wake-up condition in run() is false.
  return _planned.wait_for(
      lock, timeout, [&] { return !_searching && (_stop || !(_started && _replan && !_pending)); });
}

void DynamicPlanner::run() {
  DynamicOccluders occluders(_planner.coarsePlanner().freeRoadmap(),
                             _planner.coarsePlanner().settings().cameraRadius);
  double lastSeconds = 0.0;
  std::unique_lock lock(_mutex);
  while (true) {
    _wake.wait(lock, [&] { return _stop || (_started && _replan && !_pending); });
    if (_stop) return;
    _replan = false;
    _searching = true;
    // Eq. 6: branch off the current path d = t·v·α ahead of the camera.
    const std::shared_ptr<const TransitionPath> base = _path;
    const std::uint64_t generation = _generation;
    float switchAt = 0.0f;
    Eigen::Vector3f from = _camera;
    if (base && _held) {
      switchAt = _travelled;  // the camera stands still: branch off where it is
    } else if (base) {
      switchAt = std::min(base->length(), _travelled + static_cast<float>(lastSeconds) *
                                                           _settings.maxSpeed * _settings.safety);
      from = base->position(switchAt);
    }
    _plannedEnd = _end;
    _plannedFocus = _focus;
    // §3.2: search around the occluders grown by a clearance skin of 5 % of their grown
    // radius, while advance() refuses steps into the exact grown ball. Without it a path
    // smoothed along the ball's boundary dips into it between the smoother's samples, the
    // camera is held at the boundary, the search from there finds the same tangent path,
    // and the camera stalls in front of the ball. Where the camera already stands inside
    // the skin (the ball moved), the skin shrinks so that the search can start there.
    const float cameraRadius = _planner.coarsePlanner().settings().cameraRadius;
    std::vector<Sphere> currentOccluders = _occluderSpheres;
    // The exact shapes for the occlusion maps (§3.2 "Extended Path Smoothing", Fig. 12).
    const std::vector<Occluder> shapes = _occluders;
    const bool handShapes = _occludersGiven;
    for (Sphere& o : currentOccluders) {
      const float skin = 0.05f * (o.radius + cameraRadius);
      // A camera held at the boundary: start the search just outside the skin, straight
      // away from the ball (the camera's first step there moves away from it, which
      // advance() allows); from the boundary itself every route would graze the ball again.
      const Eigen::Vector3f away = from - o.center;
      const float d = away.norm();
      if (base && _held && d > 0.0f && d >= o.radius + cameraRadius &&
          d < o.radius + cameraRadius + skin)
        from = o.center + away * ((o.radius + cameraRadius + 1.2f * skin) / d);
      const float room = (from - o.center).norm() - cameraRadius - 0.1f * skin;
      o.radius = std::max(0.0f, std::min(o.radius + skin, std::max(room, o.radius)));
    }
    TransitionRequest request{from, _end, _focus};
    lock.unlock();

    std::shared_ptr<const TransitionPath> path;
    PlanStatus status = PlanStatus::Complete;
    std::string error;
    bool blocked = false;
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = threadCpuMs();
    try {
      occluders.update(currentOccluders);
      request.occluders = currentOccluders.empty() ? nullptr : &occluders;
      if (handShapes) _maps.setOccluders(shapes);  // only this thread touches the source
      TransitionPlan plan = _planner.plan(request);
      status = plan.status;
      blocked = status == PlanStatus::Partial && request.occluders;
      if (blocked && _settings.holdWhenBlocked)
        path = std::make_shared<TransitionPath>(TransitionPath::stationary(from, 0.0f));
      else
        path = std::make_shared<TransitionPath>(std::move(plan.path));
    } catch (const StoppableMaps::Stopped&) {
      lock.lock();  // asked to stop mid-search: the result is abandoned
      _searching = false;
      _planned.notify_all();
      return;
    } catch (const std::exception& e) {
      error = e.what();
    }
    lastSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpuMs = threadCpuMs() - cpu0;

    lock.lock();
    _searching = false;
    ++_status.plans;
    _status.lastPlanMs = 1e3 * lastSeconds;
    _status.totalPlanCpuMs += cpuMs;
    _status.blocked = blocked;
    if (_timings.size() >= 100000) _timings.erase(_timings.begin(), _timings.begin() + 50000);
    _timings.push_back({1e3 * lastSeconds, cpuMs});
    _status.error = error;
    if (!path) {
      // An error: keep the current path; a new request (targets, start) retries.
    } else if (generation != _generation) {
      ++_status.late;  // the camera's path changed meanwhile (a switch or a restart)
      _replan = true;
    } else if (!base) {  // the initial path: the camera starts on it right away
      _path = std::move(path);
      _pathEnd = request.end;
      _status.plan = status;
      ++_generation;
      _travelled = 0.0f;
    } else if (_travelled > switchAt) {
      ++_status.late;  // the camera already passed the switch point
      _replan = true;
    } else {
      _pending = std::make_unique<Pending>(
          Pending{std::move(path), generation, switchAt, status, request.end});
    }
    _planned.notify_all();
  }
}

}  // namespace camctl
