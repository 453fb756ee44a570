#include "scenarios/DashScenario.h"

#include <osg/ref_ptr>

#include <algorithm>
#include <chrono>
#include <thread>

#include "camctl/planning/DynamicPlanner.h"
#include "osgCamCtl/EigenOsg.h"
#include "osgCamCtl/FollowManipulator.h"
#include "scenarios/LockStep.h"
#include "scenarios/RouteAvatar.h"
#include "scenarios/ThreadCpuTime.h"

namespace camctl::scenarios {
namespace {

osg::ref_ptr<osgCamCtl::FollowManipulator> followCamera(const Level& level, const DashSpec& spec,
                                                        RouteAvatar& avatar) {
  osg::ref_ptr<osgCamCtl::FollowManipulator> follow =
      new osgCamCtl::FollowManipulator(level.roadmap, level.scene);
  follow->setMaxSpeed(spec.cameraSpeed);
  follow->setCameraRadius(spec.cameraRadius);
  follow->setFollowDistance(spec.followDistance);
  follow->setElevation(spec.elevation);
  follow->setJumpThreshold(spec.jumpThreshold);
  follow->setRiskPrediction(spec.riskPrediction);
  follow->setTrackedNode(avatar.node());
  return follow;
}

// The planner's searches and the follow camera's CPU per frame (main thread `mainCpu` ms
// in all, plus the planning thread's).
void addPlannerFigures(ScenarioResult& result, const osgCamCtl::FollowManipulator& follow,
                       double mainCpu) {
  result.plannedTransitions = follow.getPlannedTransitions();
  const DynamicPlanner* planner = follow.getDynamicPlanner();
  if (!planner) return;
  result.plans = planner->timings();
  const DynamicPlanner::Status status = planner->status();
  if (result.error.empty()) result.error = status.error;
  const double n = std::max(1, result.cameras.front().frames);
  result.followMainCpuMsPerFrame = mainCpu / n;
  result.followCpuMsPerFrame = (mainCpu + status.totalPlanCpuMs) / n;
}

}  // namespace

ScenarioResult runDash(const Level& level, const DashSpec& spec) {
  ScenarioResult result;
  RouteAvatar avatar(spec.route, spec.avatarSpeed);
  osg::ref_ptr<osgCamCtl::FollowManipulator> follow = followCamera(level, spec, avatar);

  CameraRecord ours{spec.riskPrediction ? "follow camera (risk prediction)" : "follow camera"},
      rayCast{"ray-cast camera"}, limited{"ray-cast camera, speed-limited"};
  Eigen::Vector3f previous = Eigen::Vector3f::Zero(), previousRay = previous,
                  previousLimited = previous;
  const double maxStep = spec.cameraSpeed * spec.frame;
  double mainCpu = 0.0;
  const int frames = static_cast<int>((avatar.duration() + spec.settle) / spec.frame);
  for (int i = 0; i <= frames; ++i) {
    const double time = i * spec.frame;
    avatar.moveTo(time);
    const double t0 = threadCpuMs();
    follow->advance(time);
    mainCpu += threadCpuMs() - t0;
    if (!follow->getLastError().empty()) {
      result.error = follow->getLastError();
      break;
    }
    const Eigen::Vector3f target = avatar.at(time);
    const Eigen::Vector3f eye = osgCamCtl::toEigen(osg::Vec3f(follow->getEye()));
    // The plain ray-cast camera: the local model's desired eye, every frame (it teleports).
    const Eigen::Vector3f ray = osgCamCtl::toEigen(osg::Vec3f(follow->getDesiredEye()));
    // The same, chasing the desired eye in a straight line at the follow camera's speed.
    Eigen::Vector3f chase = ray;
    if (i > 0) {
      Eigen::Vector3f delta = ray - previousLimited;
      if (delta.norm() > maxStep) delta *= static_cast<float>(maxStep / delta.norm());
      chase = previousLimited + delta;
    }
    const auto hidden = [&](const Eigen::Vector3f& p) { return level.scene->anyHit(p, target); };
    recordFrame(ours, eye, previous, i == 0, hidden(eye), level.scene->distance(eye),
                spec.cameraRadius, maxStep);
    recordFrame(rayCast, ray, previousRay, i == 0, hidden(ray), level.scene->distance(ray),
                spec.cameraRadius, maxStep);
    recordFrame(limited, chase, previousLimited, i == 0, hidden(chase),
                level.scene->distance(chase), spec.cameraRadius, maxStep);
    previous = eye, previousRay = ray, previousLimited = chase;
    if (spec.pace > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(spec.pace));
    if (spec.lockStep) {
      result.error = catchUp(follow->getDynamicPlanner(), i);
      if (!result.error.empty()) break;
    }
  }
  result.cameras = {ours, rayCast, limited};
  addPlannerFigures(result, *follow, mainCpu);
  return result;
}

}  // namespace camctl::scenarios
