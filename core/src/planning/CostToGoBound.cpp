#include "camctl/planning/CostToGoBound.h"

#include <algorithm>

namespace camctl {

CostToGoBound::CostToGoBound(std::span<const Sphere> spheres, std::span<const float> u,
                             const std::vector<bool>& usable, float alpha,
                             const Eigen::Vector3f& end)
    : _end(end), _alpha(alpha) {
  for (std::size_t s = 0; s < spheres.size(); ++s) {
    if (!usable[s]) continue;
    const Eigen::Vector3f r = Eigen::Vector3f::Constant(spheres[s].radius);
    for (std::size_t k = 0; k < kLevels.size(); ++k)
      if (1.0f - u[s] < kLevels[k]) {
        _visible[k].extend(spheres[s].center - r);
        _visible[k].extend(spheres[s].center + r);
      }
  }
  for (std::size_t k = 0; k < kLevels.size(); ++k)
    _endDistance[k] = _visible[k].empty() ? 0.0f : _visible[k].distance(end);
}

double CostToGoBound::operator()(const Eigen::Vector3f& x) const {
  const double direct = (_end - x).norm();
  double hidden = 0.0;  // the lower sum of the length outside V_τ over τ
  for (std::size_t k = 0; k < kLevels.size(); ++k) {
    // No sphere in V: every usable sphere costs ≥ 1 + ατ, the whole path is outside.
    const double outside =
        _visible[k].empty()
            ? direct
            : std::min(direct, static_cast<double>(_visible[k].distance(x)) + _endDistance[k]);
    hidden += outside / kLevels.size();
  }
  return direct + _alpha * hidden;
}

}  // namespace camctl
