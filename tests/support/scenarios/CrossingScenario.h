#pragma once
// A DynamicPlanner transition past moving occluders (thesis ch. 3 §3.1–3.2, Fig. 16, 17),
// frame by frame with a fixed simulation step and real time passing between frames (so the
// planning thread runs while the camera moves; tests run in lock step instead), against the
// same transition planned once.
// The planner gets the blocks as Bullet boxes (camctl::Occluder at the bodies' world
// transforms): their bounding spheres for the roadmap side of §3.2, the exact boxes for the
// ray-cast occlusion maps of its refinement ("Extended Path Smoothing"); CrossingSpec::maps
// switches to bounding-sphere maps or no maps for comparison. Every frame records line of
// sight to the focus (static level by Bullet ray cast, blocks by Bullet ray test) and the
// camera's clearance (exact distances to the triangles and to the block boxes).
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "camctl/planning/Occluder.h"
#include "scenarios/BlockWorld.h"
#include "scenarios/Door.h"
#include "scenarios/Level.h"
#include "scenarios/ScenarioResult.h"

namespace camctl::scenarios {

struct CrossingSpec {
  Eigen::Vector3f start = Eigen::Vector3f::Zero(), end = Eigen::Vector3f::Zero(),
                  focus = Eigen::Vector3f::Zero();
  float speed = 4.0f;  // camera max speed
  float cameraRadius = 0.2f;
  float alpha = -1.0f;  // eq. 1 (negative: automatic)
  // Moving blocks (count 0: none) and/or a door.
  BlockWorld::Settings blocks;
  std::optional<Door> door;
  // Standing occluders of any shape (e.g. the U-shaped block of Fig. 12), given exactly;
  // line of sight and clearance are exact (see shapeDistance()).
  std::vector<Occluder> shapes;
  float occluderMargin = 0.3f;  // added to the bounding spheres the planner gets
  // What the planner's ray-cast occlusion maps see of the occluders: the exact (grown)
  // boxes, their bounding spheres (the boxes' bounding spheres are then the occluders), or
  // no maps at all (no refinement).
  enum class Maps { ExactShapes, BoundingSpheres, None };
  Maps maps = Maps::ExactShapes;
  double frame = 1.0 / 30.0;
  double maxSeconds = 30.0;  // simulation time limit
  double pace = 0.003;       // wall seconds slept per frame (the planner thread runs)
  // Each frame waits until the planner caught up (scenarios/LockStep.h): deterministic.
  bool lockStep = false;
  bool baseline = true;  // also fly the path planned once, blind to the occluders
};

// Cameras: "dynamic planner" and "planned once (blind)" (the initial path without
// occluders, flown at the same speed).
ScenarioResult runCrossing(const Level& level, const CrossingSpec& spec);

}  // namespace camctl::scenarios
