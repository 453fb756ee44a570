#pragma once
// The planner's search latency as the dynamic benchmarks report it (thesis ch. 3 Table 1:
// path search times).
#include <utility>
#include <vector>

#include "camctl/planning/DynamicPlanner.h"

namespace camctl::scenarios {

// Median and 99th percentile (nearest rank) of the searches' wall-clock latency (with
// `cpu`: of their CPU time); zeros without searches.
std::pair<double, double> latency(const std::vector<DynamicPlanner::PlanTiming>& plans,
                                  bool cpu = false);

}  // namespace camctl::scenarios
