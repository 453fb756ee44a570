#include "scenarios/CameraRecord.h"

#include <algorithm>

namespace camctl::scenarios {

void recordFrame(CameraRecord& r, const Eigen::Vector3f& eye, const Eigen::Vector3f& previous,
                 bool first, bool occluded, float clearance, float cameraRadius, double maxStep) {
  ++r.frames;
  if (occluded) ++r.occluded;
  r.minClearance = std::min(r.minClearance, clearance);
  if (clearance < cameraRadius - 1e-3f) ++r.collisions;
  if (!first) {
    const double step = (eye - previous).norm();
    r.maxStep = std::max(r.maxStep, step);
    if (step > maxStep * (1.0 + 1e-3) + 1e-6) ++r.jumps;
  }
}

}  // namespace camctl::scenarios
