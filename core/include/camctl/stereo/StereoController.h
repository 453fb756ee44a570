#pragma once
// The temporal stereo controller of thesis ch. 4 §4, Algorithm 1. Each frame the new
// scene depth range is mapped with the previous (b, c_cvg) to the perceived range it
// would now have (eq. 11); that range is moved linearly toward the desired range in
// perceived space (eq. 30–31), and the constraints (eq. 20, 22) give the (b, c_cvg)
// that show the scene at the moved range. Boundaries therefore travel in straight lines
// at a mean speed v (Fig. 11b), instead of the non-linear path that interpolating b and
// c_cvg directly would take (Fig. 11a), and without the jump of a per-frame solve (Fig. 9a).
//
// Fail-safe mode (§6.1) keeps tuned parameters untouched while they show the scene
// inside the target range, engages the controller only when the perceived range leaves
// it, and steers back to the tuned parameters once they fit again.
#include <optional>

#include "camctl/stereo/DepthRange.h"
#include "camctl/stereo/StereoGeometry.h"
#include "camctl/stereo/StereoParameters.h"

namespace camctl {

class StereoController {
 public:
  enum class Mode { Adaptive, FailSafe };

  // What the last update did.
  enum class Step {
    None,          // no update yet
    Snapped,       // no usable previous parameters: solved for the desired range at once
    Interpolated,  // Algorithm 1 step toward the desired range
    Held,          // fail-safe idle: the tuned parameters keep the scene in the target
    KeptPrevious,  // the scene range was invalid (nothing rendered, NaN): nothing changed
  };

  struct Settings {
    DepthRange targetRange;  // [z1, z2], display units
    // v of eq. 30: mean speed of the range boundaries in perceived space, display units
    // per second. +infinity gives the per-frame solution.
    double velocity = 10.0;
    Mode mode = Mode::Adaptive;
    // How far a boundary may lie outside the target before fail-safe engages.
    double failSafeTolerance = 1e-6;
  };

  // Throws camctl::Error for an invalid target range or velocity. The first update
  // solves for the target range directly.
  StereoController(const StereoGeometry& geometry, const Settings& settings);
  // Starts from `initial` (the tuned parameters in fail-safe mode); throws if invalid.
  StereoController(const StereoGeometry& geometry, const Settings& settings,
                   const StereoParameters& initial);

  // Algorithm 1 for the scene depth range [c1^t, c2^t] of this frame, `timeStep`
  // seconds after the previous one. Throws camctl::Error for a negative or NaN step.
  const StereoParameters& update(const DepthRange& sceneRange, double timeStep);

  const StereoParameters& parameters() const { return _current; }
  bool initialized() const { return _initialized; }
  // The last valid scene range as perceived with parameters().
  const DepthRange& perceivedRange() const { return _perceived; }
  // Fail-safe: currently steering away from the tuned parameters. Adaptive: always.
  bool engaged() const { return _engaged; }
  Step lastStep() const { return _lastStep; }

  const Settings& settings() const { return _settings; }
  const StereoGeometry& geometry() const { return _geometry; }
  // A new camera or display mid-shot (zoom, focal-length change, vertigo shot: w_i of
  // eq. 3 changes, so the same (b, c_cvg) give other parallaxes, eq. 4). Keeps the state:
  // the current and, in fail-safe mode (§6.1), the tuned b and c_cvg (scene quantities;
  // their image shifts are recomputed for the new camera), so fail-safe re-engages only if
  // the tuned parameters no longer fit and homes back to them once they do. perceivedRange()
  // is recomputed for the last scene range. Throws camctl::Error (and changes nothing)
  // when the target range does not fit the new display.
  void setGeometry(const StereoGeometry& geometry);
  void setTargetRange(const DepthRange& targetRange);  // e.g. key-framed by an artist
  void setVelocity(double velocity);
  // Forget the interpolation state: back to the tuned parameters, or to snapping.
  void reset();

  // ch. 4 eq. 30: κ = min(v Δt / mean boundary distance, 1); 1 when already there or
  // when `from` is not finite (nothing to interpolate from: jump).
  static double interpolationFactor(double timeStep, double velocity, const DepthRange& from,
                                    const DepthRange& to);
  // ch. 4 eq. 31: I_lin = (1 - κ) z^t + κ z^{t-1} on both boundaries (the thesis prints
  // α for the second κ; eq. 30 names the same factor α). A factor ≥ 1 gives `to`.
  static DepthRange interpolateLinear(const DepthRange& from, const DepthRange& to, double factor);

 private:
  // Fail-safe: where the range should go, the tuned mapping once that fits again.
  DepthRange desiredRange(const DepthRange& sceneRange, bool& homing) const;
  void snapTo(const DepthRange& sceneRange, const DepthRange& range);
  void validateSettings() const;

  StereoGeometry _geometry;
  Settings _settings;
  std::optional<StereoParameters> _tuned;
  StereoParameters _current;
  DepthRange _perceived;
  std::optional<DepthRange> _lastScene;  // the last valid scene range
  bool _initialized = false;
  bool _engaged = false;
  Step _lastStep = Step::None;
};

}  // namespace camctl
