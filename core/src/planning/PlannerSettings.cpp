#include "camctl/planning/PlannerSettings.h"

#include <cmath>
#include <string>

#include "camctl/Error.h"

namespace camctl {

void PlannerSettings::validate() const {
  auto check = [](bool ok, const char* what) {
    if (!ok) throw Error(std::string("planner settings: ") + what);
  };
  check(std::isfinite(alpha), "alpha must be finite (negative: automatic)");
  check(std::isfinite(cameraRadius) && cameraRadius >= 0.0f, "camera radius must be ≥ 0");
  check(occlusionMapSize >= 4 && occlusionMapSize <= 1024, "occlusion map size must be 4..1024");
  check(shrinkIterations >= 0 && shrinkIterations <= 1000, "shrink iterations must be 0..1000");
  check(std::isfinite(margin) && margin >= 0.0f && margin < 0.5f, "margin must be in [0, 0.5)");
  check(std::isfinite(mergeDistance) && mergeDistance >= 0.0f && mergeDistance < 1.0f,
        "merge distance must be in [0, 1)");
  check(std::isfinite(sampleSpacing) && sampleSpacing > 0.0f, "sample spacing must be > 0");
  for (const PlanningPenalty& p : penalties)
    check(p.cost && p.priority >= 1 && p.priority <= 8,
          "a penalty needs a cost function and a priority 1..8");
}

}  // namespace camctl
