#pragma once
// The camera's motion along a planned transition (thesis ch. 3 §2.3: the path is travelled
// by arc length): a physically based trapezoidal velocity profile. The camera accelerates
// at the maximum acceleration a, cruises at the maximum speed v_max and decelerates at a
// to rest exactly at the end of the path (ease in and out). A path too short to reach
// v_max gives a triangular profile with peak speed sqrt(a·L + v0²/2). A transition that
// replaces another one while the camera moves starts at the current speed v0 (above v_max:
// it first slows down to v_max at a).
//
// Only when the path is shorter than the stopping distance v0²/(2a) from the initial
// speed is the camera braked harder than a (uniformly, v0²/(2L)), so it still stops at the
// end; brakingAcceleration() says how hard. Starting from rest, |acceleration| ≤ a and
// speed ≤ v_max always hold.
#include <array>

namespace osgCamCtl {

class MotionProfile {
 public:
  // A profile of length 0 (at rest, duration 0).
  MotionProfile() = default;
  // Throws camctl::Error unless length ≥ 0, maxSpeed > 0, maxAcceleration > 0 and
  // initialSpeed ≥ 0 (all finite).
  MotionProfile(double length, double maxSpeed, double maxAcceleration, double initialSpeed = 0.0);

  double length() const { return _length; }
  double duration() const { return _duration; }
  double maxSpeed() const { return _maxSpeed; }
  double maxAcceleration() const { return _maxAcceleration; }
  double initialSpeed() const { return _initialSpeed; }
  // The highest speed reached (v_max, the triangular peak, or v0 if it is higher).
  double peakSpeed() const { return _peakSpeed; }
  // The deceleration of the last phase (maxAcceleration unless braking had to be harder).
  double brakingAcceleration() const;

  // Arc length travelled, speed and acceleration at time t ≥ 0 since the start; clamped:
  // t ≤ 0 is the start, t ≥ duration() is the end (distance exactly length(), speed 0).
  double distance(double t) const;
  double speed(double t) const;
  double acceleration(double t) const;

 private:
  struct Phase {
    double start = 0.0;     // time the phase begins
    double duration = 0.0;  // may be 0
    double distance = 0.0;  // arc length at its start
    double speed = 0.0;     // speed at its start
    double acceleration = 0.0;
  };
  const Phase& phaseAt(double t) const;

  double _length = 0.0;
  double _maxSpeed = 1.0;
  double _maxAcceleration = 1.0;
  double _initialSpeed = 0.0;
  double _peakSpeed = 0.0;
  double _duration = 0.0;
  std::array<Phase, 3> _phases{};  // speed change to the cruise speed, cruise, braking
};

}  // namespace osgCamCtl
