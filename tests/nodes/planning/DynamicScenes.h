#pragma once
// The scenes of the dynamic scenario tests, each built once per test binary: the divided
// hall and the platform hall of bench_dynamic (scenarios/Halls.h), as Bullet collision
// scenes with coarse roadmaps (Δx = 0.5).
#include "scenarios/Halls.h"
#include "scenarios/Level.h"

namespace dynamic_test {

inline const camctl::scenarios::Level& hall() {
  static const camctl::scenarios::Level level =
      camctl::scenarios::hallLevel(camctl::scenarios::dividedHall());
  return level;
}

inline const camctl::scenarios::Level& platformHall() {
  static const camctl::scenarios::Level level =
      camctl::scenarios::hallLevel(camctl::scenarios::dividedHall(6.0f, true));
  return level;
}

}  // namespace dynamic_test
