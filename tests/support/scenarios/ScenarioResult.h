#pragma once
// What a scenario run gives (runCrossing, runDash): the cameras' records, the planner's
// searches and the cost figures of thesis ch. 3 §4.
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "camctl/planning/DynamicPlanner.h"
#include "scenarios/CameraRecord.h"

namespace camctl::scenarios {

struct ScenarioResult {
  std::vector<CameraRecord> cameras;
  std::vector<DynamicPlanner::PlanTiming> plans;  // the planner's searches
  double followCpuMsPerFrame = 0.0;      // runDash: local model + planner thread CPU per frame
  double followMainCpuMsPerFrame = 0.0;  // runDash: the main thread's share of it
  double occluderUpdateMs = 0.0;         // per occluder per frame (DynamicOccluders::update)
  std::size_t occluders = 0;
  std::size_t holds = 0;  // steps refused because an occluder moved onto the path
  bool arrived = false;   // the transition reached its end
  bool blocked = false;   // the last search found no route past the occluders
  PlanStatus status = PlanStatus::Complete;
  std::size_t plannedTransitions = 0;  // runDash: planner takeovers of the follow camera
  Eigen::Vector3f finalCamera = Eigen::Vector3f::Zero();
  std::vector<Eigen::Vector3f> trail;  // the planner camera's positions
  std::string error;
};

}  // namespace camctl::scenarios
