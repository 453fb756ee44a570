#pragma once
// A scene as the dynamic scenarios (thesis ch. 3 §4) need it: the Bullet collision scene
// the cameras are checked against and the roadmap the planners search.
#include <memory>

#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/Roadmap.h"

namespace camctl::scenarios {

struct Level {
  std::shared_ptr<const CollisionScene> scene;
  std::shared_ptr<const Roadmap> roadmap;
};

}  // namespace camctl::scenarios
