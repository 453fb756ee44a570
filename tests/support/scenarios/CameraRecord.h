#pragma once
// What one camera did in a scenario, frame by frame: line of sight to the focus, clearance
// and step length (thesis ch. 3 §4: occlusion share, collisions, jumps).
#include <limits>
#include <string>

#include <Eigen/Core>

namespace camctl::scenarios {

struct CameraRecord {
  std::string name;
  int frames = 0;
  int occluded = 0;    // frames the focus was hidden (level or moving occluders)
  int collisions = 0;  // frames the camera was closer than its radius to anything
  int jumps = 0;       // frames the camera moved more than maxSpeed·dt
  double maxStep = 0.0;
  float minClearance = std::numeric_limits<float>::infinity();
  double occludedShare() const { return frames ? static_cast<double>(occluded) / frames : 0.0; }
};

// Counts one frame of the camera at `eye` (from `previous`, unless `first`).
void recordFrame(CameraRecord& r, const Eigen::Vector3f& eye, const Eigen::Vector3f& previous,
                 bool first, bool occluded, float clearance, float cameraRadius, double maxStep);

}  // namespace camctl::scenarios
