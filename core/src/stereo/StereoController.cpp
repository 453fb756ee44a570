#include "camctl/stereo/StereoController.h"

#include <algorithm>
#include <cmath>

#include "StereoChecks.h"
#include "camctl/stereo/SolveStereo.h"

namespace camctl {

using stereo_checks::error;
using stereo_checks::Range;

StereoController::StereoController(const StereoGeometry& geometry, const Settings& settings)
    : _geometry(geometry), _settings(settings) {
  validateSettings();
}

StereoController::StereoController(const StereoGeometry& geometry, const Settings& settings,
                                   const StereoParameters& initial)
    : StereoController(geometry, settings) {
  if (!initial.valid())
    throw error("StereoController: initial parameters b = ", initial.interaxial,
                ", c_cvg = ", initial.convergence, " must be positive and finite");
  _tuned = _geometry.parameters(initial.interaxial, initial.convergence);
  reset();
}

void StereoController::validateSettings() const {
  const DepthRange& target = _settings.targetRange;
  if (!(target.ordered() && target.near > -_geometry.display().viewerDistance))
    throw error("StereoController: target range ", Range{target},
                " must satisfy -d_v < near < far < infinity");
  if (!(_settings.velocity > 0.0))  // +infinity is allowed: per-frame solution
    throw error("StereoController: velocity v must be positive (got ", _settings.velocity, ")");
  if (!(std::isfinite(_settings.failSafeTolerance) && _settings.failSafeTolerance >= 0.0))
    throw error("StereoController: fail-safe tolerance must be finite and >= 0 (got ",
                _settings.failSafeTolerance, ")");
}

void StereoController::setTargetRange(const DepthRange& targetRange) {
  const DepthRange previous = _settings.targetRange;
  _settings.targetRange = targetRange;
  try {
    validateSettings();
  } catch (...) {
    _settings.targetRange = previous;
    throw;
  }
}

void StereoController::setVelocity(double velocity) {
  const double previous = _settings.velocity;
  _settings.velocity = velocity;
  try {
    validateSettings();
  } catch (...) {
    _settings.velocity = previous;
    throw;
  }
}

void StereoController::setGeometry(const StereoGeometry& geometry) {
  const StereoGeometry previous = _geometry;
  _geometry = geometry;
  try {
    validateSettings();  // the target range must be perceivable on the new display
  } catch (...) {
    _geometry = previous;
    throw;
  }
  if (_tuned) _tuned = _geometry.parameters(_tuned->interaxial, _tuned->convergence);
  if (_initialized) {
    _current = _geometry.parameters(_current.interaxial, _current.convergence);
    if (_lastScene) _perceived = _geometry.perceivedRange(_current, *_lastScene);  // eq. 11
  }
}

void StereoController::reset() {
  _initialized = _tuned.has_value();
  if (_tuned) _current = *_tuned;
  _engaged = _initialized && _settings.mode == Mode::Adaptive;
  _lastStep = Step::None;
}

double StereoController::interpolationFactor(double timeStep, double velocity,
                                             const DepthRange& from, const DepthRange& to) {
  // ch. 4 eq. 30 with len(I_lin) = |z^t - z^{t-1}| for each of the two boundaries.
  const double meanLength = 0.5 * (std::abs(from.near - to.near) + std::abs(from.far - to.far));
  if (!(meanLength > 0.0) || !std::isfinite(meanLength)) return 1.0;
  return std::min(velocity * timeStep / meanLength, 1.0);
}

DepthRange StereoController::interpolateLinear(const DepthRange& from, const DepthRange& to,
                                               double factor) {
  if (factor >= 1.0) return to;  // exact, and safe when `from` is not finite
  return {(1.0 - factor) * from.near + factor * to.near,  // ch. 4 eq. 31
          (1.0 - factor) * from.far + factor * to.far};
}

DepthRange StereoController::desiredRange(const DepthRange& sceneRange, bool& homing) const {
  homing = false;
  if (_settings.mode == Mode::Adaptive || !_tuned) return _settings.targetRange;
  const DepthRange tunedRange = _geometry.perceivedRange(*_tuned, sceneRange);
  homing = _settings.targetRange.contains(tunedRange, _settings.failSafeTolerance);
  return homing ? tunedRange : _settings.targetRange;
}

void StereoController::snapTo(const DepthRange& sceneRange, const DepthRange& range) {
  const StereoSolution solution = trySolveStereo(_geometry, sceneRange, range);
  if (!solution.valid()) {
    _lastStep = Step::KeptPrevious;
    return;
  }
  _current = solution.parameters;
  _perceived = range;
  _initialized = true;
  _engaged = true;
  _lastStep = Step::Snapped;
}

const StereoParameters& StereoController::update(const DepthRange& sceneRange, double timeStep) {
  if (!(std::isfinite(timeStep) && timeStep >= 0.0))
    throw error("StereoController::update: time step must be finite and >= 0 (got ", timeStep, ")");
  // Nothing rendered or a broken depth read-back: keep the previous parameters.
  if (!(sceneRange.ordered() && sceneRange.near > 0.0)) {
    _lastStep = Step::KeptPrevious;
    return _current;
  }
  _lastScene = sceneRange;
  if (!_initialized) {
    snapTo(sceneRange, _settings.targetRange);
    if (_initialized && _settings.mode == Mode::FailSafe) {
      _tuned = _current;  // no tuned calibration given: the first frame's solution is it
      _engaged = false;
    }
    return _current;
  }
  // Algorithm 1, line 3: the new scene range as the previous parameters show it.
  const DepthRange perceivedNow = _geometry.perceivedRange(_current, sceneRange);
  const bool fitsTarget = _settings.targetRange.contains(perceivedNow, _settings.failSafeTolerance);
  if (_settings.mode == Mode::FailSafe && !_engaged && fitsTarget) {
    _perceived = perceivedNow;
    _lastStep = Step::Held;
    return _current;
  }
  bool homing = false;
  const DepthRange desired = desiredRange(sceneRange, homing);
  // Lines 4–6: eq. 30, eq. 31, then the constraints eq. 22 and eq. 20. Old parameters
  // that make the eyes diverge leave no perceived range to start from (factor 1).
  const double factor = interpolationFactor(timeStep, _settings.velocity, perceivedNow, desired);
  const DepthRange next = interpolateLinear(perceivedNow, desired, factor);
  const StereoSolution solution = trySolveStereo(_geometry, sceneRange, next);
  bool reached = factor >= 1.0;
  if (solution.valid()) {
    _current = solution.parameters;
    _perceived = next;
    _engaged = true;
    _lastStep = Step::Interpolated;
  } else {
    snapTo(sceneRange, desired);  // the interpolated range is unmappable: go straight there
    reached = _lastStep == Step::Snapped;
  }
  // Fail-safe: back at the tuned mapping, so hand the scene back to the tuned parameters.
  if (homing && reached) {
    _current = *_tuned;
    _engaged = false;
  }
  return _current;
}

}  // namespace camctl
