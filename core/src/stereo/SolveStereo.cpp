#include "camctl/stereo/SolveStereo.h"

#include "StereoChecks.h"
#include "camctl/stereo/DisparityConstraints.h"

namespace camctl {

using stereo_checks::Range;

namespace {

bool validSceneRange(const DepthRange& range) {
  return range.ordered() && range.near > 0.0;
}

// Perceivable: in front of the viewer's eyes and short of the divergence limit (z = ∞).
bool validTargetRange(const Display& display, const DepthRange& range) {
  return range.ordered() && range.near > -display.viewerDistance;
}

}  // namespace

const char* describe(StereoValidity validity) {
  switch (validity) {
    case StereoValidity::Valid:
      return "valid";
    case StereoValidity::InvalidSceneRange:
      return "scene range must satisfy 0 < near < far < infinity";
    case StereoValidity::InvalidTargetRange:
      return "target range must satisfy -d_v < near < far < infinity (in front of the "
             "viewer's eyes, short of the divergence limit)";
    case StereoValidity::Unmappable:
      return "no interaxial and convergence map the scene range onto the target range "
             "(a range in front of the screen cannot hold a scene with c2/c1 >= d1/d2)";
  }
  return "unknown";
}

StereoSolution trySolveStereo(const StereoGeometry& geometry, const DepthRange& sceneRange,
                              const DepthRange& targetRange) {
  if (!validSceneRange(sceneRange)) return {StereoValidity::InvalidSceneRange, {}};
  if (!validTargetRange(geometry.display(), targetRange))
    return {StereoValidity::InvalidTargetRange, {}};
  const double c1 = sceneRange.near, c2 = sceneRange.far;
  const double d1 = geometry.disparityForDepth(targetRange.near);  // eq. 5
  const double d2 = geometry.disparityForDepth(targetRange.far);
  const double f = geometry.camera().focalLength;
  const double convergence = convergenceForMinimumDisparity(c1, c2, d1, d2);  // eq. 22
  const double interaxial = interaxialForDisparityRange(f, c1, c2, d1, d2);   // eq. 29
  const StereoParameters stereo = geometry.parameters(interaxial, convergence);
  if (!stereo.valid()) return {StereoValidity::Unmappable, {}};
  return {StereoValidity::Valid, stereo};
}

StereoParameters solveStereo(const StereoGeometry& geometry, const DepthRange& sceneRange,
                             const DepthRange& targetRange) {
  const StereoSolution solution = trySolveStereo(geometry, sceneRange, targetRange);
  if (!solution.valid())
    throw stereo_checks::error("solveStereo: scene range ", Range{sceneRange}, ", target range ",
                               Range{targetRange}, " on display '", geometry.display().name,
                               "' (d_v = ", geometry.display().viewerDistance,
                               "): ", describe(solution.validity));
  return solution.parameters;
}

StereoParameters solveStereo(const Display& display, const VirtualCamera& camera,
                             const DepthRange& sceneRange, const DepthRange& targetRange) {
  return solveStereo(StereoGeometry(display, camera), sceneRange, targetRange);
}

}  // namespace camctl
