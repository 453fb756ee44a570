#pragma once
// An avatar dashing along a route (thesis ch. 3 §4.2, Fig. 18–19): the follow camera
// (osgCamCtl::FollowManipulator) against the plain ray-cast camera it is built on (the
// same local model, teleporting) and the ray-cast camera limited to the same maximum speed
// (no teleports, no planner), frame by frame with real time passing between frames (so
// the planning thread of §3.1 runs while the camera moves; tests run in lock step instead).
#include <vector>

#include <Eigen/Core>

#include "scenarios/Level.h"
#include "scenarios/ScenarioResult.h"

namespace camctl::scenarios {

struct DashSpec {
  std::vector<Eigen::Vector3f> route;
  double avatarSpeed = 5.0;
  double cameraSpeed = 8.0;
  float cameraRadius = 0.2f;
  double followDistance = 3.0, elevation = 0.3, jumpThreshold = 0.8;
  bool riskPrediction = false;
  double frame = 1.0 / 30.0;
  double settle = 1.5;    // seconds after the avatar stopped
  double pace = 0.003;    // wall seconds slept per frame (the planner thread runs)
  bool lockStep = false;  // each frame waits until the planner caught up (LockStep.h)
};

// Cameras: the follow camera, "ray-cast camera" and "ray-cast camera, speed-limited".
ScenarioResult runDash(const Level& level, const DashSpec& spec);

}  // namespace camctl::scenarios
