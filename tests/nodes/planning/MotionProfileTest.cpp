// The camera's motion model along a planned path (osgCamCtl::MotionProfile): trapezoidal
// and triangular speed profiles that never exceed the maximum speed and acceleration,
// start and end at rest and arrive exactly at the path's end.
#include "osgCamCtl/MotionProfile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "camctl/Error.h"

using osgCamCtl::MotionProfile;

namespace {

// Samples the profile densely: speed and acceleration stay within the limits, the
// distance is monotone, and the speed is the derivative of the distance.
void expectPhysical(const MotionProfile& p, double maxSpeed, double maxAcceleration) {
  const int steps = 4000;
  const double dt = p.duration() / steps;
  double previous = p.distance(0.0);
  for (int i = 1; i <= steps; ++i) {
    const double t = i * dt;
    const double s = p.distance(t);
    EXPECT_GE(s, previous - 1e-12) << "t " << t;
    EXPECT_LE(p.speed(t), maxSpeed * (1 + 1e-9)) << "t " << t;
    EXPECT_LE(std::abs(p.acceleration(t)), maxAcceleration * (1 + 1e-9)) << "t " << t;
    // Mean speed over the step lies between the speeds at its ends (piecewise linear v).
    const double mean = (s - previous) / dt;
    EXPECT_LE(mean, maxSpeed * (1 + 1e-6) + 1e-9) << "t " << t;
    EXPECT_NEAR(mean, 0.5 * (p.speed(t - dt) + p.speed(t)), maxAcceleration * dt) << "t " << t;
    // Speed changes by at most a·dt per step.
    EXPECT_LE(std::abs(p.speed(t) - p.speed(t - dt)), maxAcceleration * dt * (1 + 1e-6) + 1e-12);
    previous = s;
  }
}

}  // namespace

TEST(MotionProfile, LongPathIsTrapezoidal) {
  const MotionProfile p(30.0, 5.0, 2.0);
  EXPECT_DOUBLE_EQ(p.peakSpeed(), 5.0);
  // 2.5 s up, 2.5 s down (6.25 m each), 17.5 m at 5 m/s: 3.5 s.
  EXPECT_NEAR(p.duration(), 2.5 + 3.5 + 2.5, 1e-12);
  EXPECT_EQ(p.speed(0.0), 0.0);
  EXPECT_EQ(p.distance(0.0), 0.0);
  EXPECT_DOUBLE_EQ(p.acceleration(1.0), 2.0);
  EXPECT_DOUBLE_EQ(p.speed(4.0), 5.0);
  EXPECT_DOUBLE_EQ(p.acceleration(4.0), 0.0);
  EXPECT_DOUBLE_EQ(p.acceleration(7.0), -2.0);
  EXPECT_NEAR(p.distance(2.5), 6.25, 1e-12);
  // Arrives exactly, at rest, and stays there.
  EXPECT_EQ(p.distance(p.duration()), 30.0);
  EXPECT_EQ(p.distance(p.duration() + 10.0), 30.0);
  EXPECT_EQ(p.speed(p.duration()), 0.0);
  EXPECT_NEAR(p.speed(p.duration() - 1e-9), 0.0, 1e-8);
  expectPhysical(p, 5.0, 2.0);
}

TEST(MotionProfile, ShortPathIsTriangularBelowMaxSpeed) {
  const MotionProfile p(4.0, 5.0, 2.0);  // would need 12.5 m to reach 5 m/s
  EXPECT_NEAR(p.peakSpeed(), std::sqrt(2.0 * 4.0), 1e-12);
  EXPECT_LT(p.peakSpeed(), 5.0);
  EXPECT_NEAR(p.duration(), 2.0 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(p.distance(p.duration() / 2), 2.0, 1e-12);
  EXPECT_EQ(p.distance(p.duration()), 4.0);
  expectPhysical(p, 5.0, 2.0);
}

TEST(MotionProfile, ManyLengthsAndLimits) {
  for (const double length : {1e-4, 0.3, 1.0, 6.25, 12.5, 12.6, 100.0})
    for (const double speed : {0.5, 5.0})
      for (const double acceleration : {0.7, 4.0}) {
        const MotionProfile p(length, speed, acceleration);
        EXPECT_EQ(p.distance(p.duration()), length);
        EXPECT_EQ(p.speed(p.duration()), 0.0);
        EXPECT_LE(p.peakSpeed(), speed);
        EXPECT_DOUBLE_EQ(p.brakingAcceleration(), acceleration);
        expectPhysical(p, speed, acceleration);
      }
}

TEST(MotionProfile, StartsAtTheCurrentSpeedWhenReplanning) {
  // Below v_max: speeds up to it, cruises, brakes.
  const MotionProfile a(40.0, 5.0, 2.0, 3.0);
  EXPECT_DOUBLE_EQ(a.speed(0.0), 3.0);
  EXPECT_DOUBLE_EQ(a.peakSpeed(), 5.0);
  EXPECT_NEAR(a.duration(), 1.0 + (40.0 - 4.0 - 6.25) / 5.0 + 2.5, 1e-12);
  EXPECT_EQ(a.distance(a.duration()), 40.0);
  expectPhysical(a, 5.0, 2.0);
  // Short: triangular from v0 (peak sqrt(a L + v0²/2)).
  const MotionProfile b(5.0, 5.0, 2.0, 3.0);
  EXPECT_NEAR(b.peakSpeed(), std::sqrt(2.0 * 5.0 + 4.5), 1e-12);
  EXPECT_EQ(b.distance(b.duration()), 5.0);
  expectPhysical(b, 5.0, 2.0);
  // Above v_max (the limit was lowered): slows down to it first.
  const MotionProfile c(40.0, 5.0, 2.0, 7.0);
  EXPECT_DOUBLE_EQ(c.acceleration(0.5), -2.0);
  EXPECT_DOUBLE_EQ(c.speed(1.0), 5.0);
  EXPECT_EQ(c.distance(c.duration()), 40.0);
  expectPhysical(c, 7.0, 2.0);
  // Shorter than the stopping distance v0²/(2a) = 2.25: brakes harder, still stops there.
  const MotionProfile d(1.0, 5.0, 2.0, 3.0);
  EXPECT_NEAR(d.brakingAcceleration(), 4.5, 1e-12);
  EXPECT_NEAR(d.duration(), 2.0 / 3.0, 1e-12);
  EXPECT_EQ(d.distance(d.duration()), 1.0);
  EXPECT_EQ(d.speed(d.duration()), 0.0);
  expectPhysical(d, 3.0, 4.5);
}

TEST(MotionProfile, ZeroLengthIsAtRest) {
  const MotionProfile p(0.0, 5.0, 2.0);
  EXPECT_EQ(p.duration(), 0.0);
  EXPECT_EQ(p.distance(1.0), 0.0);
  EXPECT_EQ(p.speed(0.0), 0.0);
  const MotionProfile empty;
  EXPECT_EQ(empty.duration(), 0.0);
  EXPECT_EQ(empty.length(), 0.0);
}

TEST(MotionProfile, BadParametersThrow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(MotionProfile(-1.0, 5.0, 2.0), camctl::Error);
  EXPECT_THROW(MotionProfile(nan, 5.0, 2.0), camctl::Error);
  EXPECT_THROW(MotionProfile(inf, 5.0, 2.0), camctl::Error);
  EXPECT_THROW(MotionProfile(1.0, 0.0, 2.0), camctl::Error);
  EXPECT_THROW(MotionProfile(1.0, 5.0, -2.0), camctl::Error);
  EXPECT_THROW(MotionProfile(1.0, 5.0, 2.0, -1.0), camctl::Error);
  try {
    MotionProfile(1.0, 5.0, nan);
    FAIL() << "no error";
  } catch (const camctl::Error& error) {
    EXPECT_NE(std::string(error.what()).find("max acceleration nan"), std::string::npos)
        << error.what();
  }
}
