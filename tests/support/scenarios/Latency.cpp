#include "scenarios/Latency.h"

#include <algorithm>
#include <cmath>

namespace camctl::scenarios {

std::pair<double, double> latency(const std::vector<DynamicPlanner::PlanTiming>& plans, bool cpu) {
  if (plans.empty()) return {0.0, 0.0};
  std::vector<double> ms;
  for (const auto& p : plans) ms.push_back(cpu ? p.cpuMs : p.wallMs);
  std::sort(ms.begin(), ms.end());
  const auto rank = [&](double q) {
    return ms[std::min(
        ms.size() - 1,
        static_cast<std::size_t>(std::ceil(q * static_cast<double>(ms.size()))) - 1)];
  };
  return {rank(0.5), rank(0.99)};
}

}  // namespace camctl::scenarios
