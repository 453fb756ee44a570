#pragma once
// The memory a camctl program may plan to use: work whose size an option sets (a grid
// spacing, a frame size, a correspondence set) is estimated before it is allocated and
// refused beyond the budget, with one line that names the estimate, the option and
// --max-memory, instead of the machine swapping or the program being killed. The budget
// is process-wide, like a ulimit: `--max-memory SIZE` (CliApp::addMaxMemory), by default
// half of the machine's physical memory.
#include <cstdint>
#include <string>
#include <string_view>

#include "camctl/geometry/Aabb.h"
#include "camctl/planning/RoadmapSettings.h"

namespace CLI {
class App;
}

namespace camctl::cli {

class MemoryBudget {
 public:
  static double limit();
  static void setLimit(double bytes);
  // Half of the physical memory (sysconf), the default limit.
  static double machineDefault();

  // Throws camctl::Error("WHAT would need about X, more than the memory limit of Y; raise
  // it with --max-memory or OPTION") when `bytes` exceeds the limit.
  static void require(double bytes, std::string_view what, std::string_view advice);

  // require() for a roadmap build of `region` with `settings` (camctl::RoadmapEstimate):
  // "the roadmap at Δx D (N grid cells, about M spheres) would need about ...".
  static void requireRoadmap(const camctl::Aabb& region, const camctl::RoadmapSettings& settings);

  // "1.4 GiB", "310 MiB".
  static std::string format(double bytes);

  // Adds --max-memory SIZE (parseByteSize) to `app`; its value sets the limit.
  static void addOption(CLI::App& app);
};

}  // namespace camctl::cli
