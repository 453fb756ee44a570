#include "osgCamCtl/MotionProfile.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "camctl/Error.h"

namespace osgCamCtl {

MotionProfile::MotionProfile(double length, double maxSpeed, double maxAcceleration,
                             double initialSpeed) {
  auto bad = [](double v, bool ok) { return !std::isfinite(v) || !ok; };
  if (bad(length, length >= 0.0) || bad(maxSpeed, maxSpeed > 0.0) ||
      bad(maxAcceleration, maxAcceleration > 0.0) || bad(initialSpeed, initialSpeed >= 0.0)) {
    std::ostringstream message;
    message << "MotionProfile: bad parameters (length " << length << ", max speed " << maxSpeed
            << ", max acceleration " << maxAcceleration << ", initial speed " << initialSpeed
            << "): need length >= 0, speeds and acceleration > 0 (initial speed >= 0), finite";
    throw camctl::Error(message.str());
  }
  _length = length;
  _maxSpeed = maxSpeed;
  _maxAcceleration = maxAcceleration;
  _initialSpeed = initialSpeed;
  const double a = maxAcceleration, v0 = initialSpeed;
  if (length == 0.0) return;  // already there: at rest at once

  const double stoppingDistance = v0 * v0 / (2.0 * a);
  if (stoppingDistance > length) {
    // Too short to stop at a: brake uniformly, harder than a, to rest at the end.
    _peakSpeed = v0;
    _duration = 2.0 * length / v0;
    _phases[2] = Phase{0.0, _duration, 0.0, v0, -v0 * v0 / (2.0 * length)};
    return;
  }
  // Cruise speed: v_max if the path is long enough to reach it (or v0 > v_max: slow down
  // to it), else the triangular peak where speeding up and braking at a meet.
  double cruise = maxSpeed;
  if (v0 <= maxSpeed &&
      (maxSpeed * maxSpeed - v0 * v0) / (2.0 * a) + maxSpeed * maxSpeed / (2.0 * a) > length)
    cruise = std::sqrt(a * length + 0.5 * v0 * v0);
  const double d1 = std::abs(cruise * cruise - v0 * v0) / (2.0 * a);
  const double d3 = cruise * cruise / (2.0 * a);
  const double cruiseDistance = std::max(0.0, length - d1 - d3);
  _peakSpeed = std::max(v0, cruise);

  const double t1 = std::abs(cruise - v0) / a;
  const double t2 = cruise > 0.0 ? cruiseDistance / cruise : 0.0;
  const double t3 = cruise / a;
  _phases[0] = Phase{0.0, t1, 0.0, v0, cruise >= v0 ? a : -a};
  _phases[1] = Phase{t1, t2, d1, cruise, 0.0};
  _phases[2] = Phase{t1 + t2, t3, d1 + cruiseDistance, cruise, -a};
  _duration = t1 + t2 + t3;
}

double MotionProfile::brakingAcceleration() const {
  return _phases[2].acceleration < 0.0 ? -_phases[2].acceleration : _maxAcceleration;
}

const MotionProfile::Phase& MotionProfile::phaseAt(double t) const {
  if (t < _phases[0].start + _phases[0].duration) return _phases[0];
  if (t < _phases[1].start + _phases[1].duration) return _phases[1];
  return _phases[2];
}

double MotionProfile::distance(double t) const {
  if (!(t > 0.0)) return 0.0;
  if (t >= _duration) return _length;
  const Phase& p = phaseAt(t);
  const double tau = t - p.start;
  return std::min(_length, p.distance + p.speed * tau + 0.5 * p.acceleration * tau * tau);
}

double MotionProfile::speed(double t) const {
  if (t >= _duration) return 0.0;
  if (!(t > 0.0)) return _duration > 0.0 ? _initialSpeed : 0.0;
  const Phase& p = phaseAt(t);
  return std::max(0.0, p.speed + p.acceleration * (t - p.start));
}

double MotionProfile::acceleration(double t) const {
  if (t >= _duration || t < 0.0) return 0.0;
  return phaseAt(t).acceleration;
}

}  // namespace osgCamCtl
