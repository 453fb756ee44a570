#include "camctl/planning/DynamicPlanner.h"

#include <cmath>

#include "camctl/Error.h"

namespace camctl {

DynamicPlanner::DynamicPlanner(std::shared_ptr<const Roadmap> roadmap, PlannerSettings planning,
                               OcclusionMapSource* maps, Settings settings)
    : _planner(std::move(roadmap), std::move(planning), maps), _settings(settings) {
  if (!std::isfinite(settings.maxSpeed) || !(settings.maxSpeed > 0.0f) ||
      !std::isfinite(settings.safety) || settings.safety < 1.0f ||
      !std::isfinite(settings.retargetDistance) || settings.retargetDistance < 0.0f)
    throw Error("dynamic planner: need max speed > 0, safety ≥ 1 and retarget distance ≥ 0");
  _thread = std::thread([this] { run(); });
}

DynamicPlanner::~DynamicPlanner() {
  {
    std::lock_guard lock(_mutex);
    _stop = true;
  }
  _wake.notify_all();
  _thread.join();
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
    _pending.reset();
    ++_generation;
    _travelled = 0.0f;
    _started = true;
    _replan = true;
    _status.arrived = false;
  }
  _wake.notify_all();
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

void DynamicPlanner::setOccluders(std::vector<Sphere> occluders) {
  {
    std::lock_guard lock(_mutex);
    _occluders = std::move(occluders);
    _replan = true;
  }
  _wake.notify_all();
}

bool DynamicPlanner::targetsMoved() const {
  return (_end - _plannedEnd).norm() > _settings.retargetDistance ||
         (_focus - _plannedFocus).norm() > _settings.retargetDistance;
}

Eigen::Vector3f DynamicPlanner::advance(float distance) {
  std::lock_guard lock(_mutex);
  if (!_path) return _camera;
  _travelled += std::max(0.0f, distance);
  if (_pending && _pending->basedOn == _generation && _travelled >= _pending->switchAt) {
    // Switch; what the camera travelled past the switch point carries over.
    const float overshoot = _travelled - _pending->switchAt;
    _path = std::move(_pending->path);
    _status.plan = _pending->status;
    _pending.reset();
    ++_generation;
    ++_status.switches;
    _travelled = overshoot;
    _replan = _replan || targetsMoved();
    _wake.notify_all();
  }
  _travelled = std::min(_travelled, _path->length());
  _camera = _path->position(_travelled);
  _status.arrived = !_pending && !_replan && _travelled >= _path->length();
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

bool DynamicPlanner::waitForPlans(std::size_t plans, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(_mutex);
  return _planned.wait_for(lock, timeout, [&] { return _status.plans >= plans; });
}

void DynamicPlanner::run() {
  DynamicOccluders occluders(_planner.planner().freeRoadmap(),
                             _planner.planner().settings().cameraRadius);
  double lastSeconds = 0.0;
  std::unique_lock lock(_mutex);
  while (true) {
    _wake.wait(lock, [&] { return _stop || (_started && _replan && !_pending); });
    if (_stop) return;
    _replan = false;
    // Eq. 6: branch off the current path d = t·v·α ahead of the camera.
    const std::shared_ptr<const TransitionPath> base = _path;
    const std::uint64_t generation = _generation;
    float switchAt = 0.0f;
    Eigen::Vector3f from = _camera;
    if (base) {
      switchAt = std::min(base->length(), _travelled + static_cast<float>(lastSeconds) *
                                                           _settings.maxSpeed * _settings.safety);
      from = base->position(switchAt);
    }
    TransitionRequest request{from, _end, _focus};
    _plannedEnd = _end;
    _plannedFocus = _focus;
    const std::vector<Sphere> currentOccluders = _occluders;
    lock.unlock();

    std::shared_ptr<const TransitionPath> path;
    PlanStatus status = PlanStatus::Complete;
    std::string error;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      occluders.update(currentOccluders);
      request.occluders = currentOccluders.empty() ? nullptr : &occluders;
      TransitionPlan plan = _planner.plan(request);
      status = plan.status;
      path = std::make_shared<TransitionPath>(std::move(plan.path));
    } catch (const std::exception& e) {
      error = e.what();
    }
    lastSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    lock.lock();
    ++_status.plans;
    _status.lastPlanMs = 1e3 * lastSeconds;
    _status.error = error;
    if (!path) {
      // An error: keep the current path; a new request (targets, start) retries.
    } else if (generation != _generation) {
      ++_status.late;  // the camera's path changed meanwhile (a switch or a restart)
      _replan = true;
    } else if (!base) {  // the initial path: the camera starts on it right away
      _path = std::move(path);
      _status.plan = status;
      ++_generation;
      _travelled = 0.0f;
    } else if (_travelled > switchAt) {
      ++_status.late;  // the camera already passed the switch point
      _replan = true;
    } else {
      _pending = std::make_unique<Pending>(Pending{std::move(path), generation, switchAt, status});
    }
    _planned.notify_all();
  }
}

}  // namespace camctl
