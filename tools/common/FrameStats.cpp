#include "common/FrameStats.h"

#include <algorithm>
#include <cstdio>
#include <numeric>

namespace camctl::view {

double FrameStats::mean() const {
  if (_times.empty()) return 0.0;
  return std::accumulate(_times.begin(), _times.end(), 0.0) / _times.size();
}

double FrameStats::median() const {
  if (_times.empty()) return 0.0;
  std::vector<double> sorted = _times;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  return n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
}

double FrameStats::min() const {
  return _times.empty() ? 0.0 : *std::min_element(_times.begin(), _times.end());
}

double FrameStats::fps() const {
  const double m = mean();
  return m > 0.0 ? 1000.0 / m : 0.0;
}

std::string FrameStats::summary() const {
  char text[160];
  std::snprintf(text, sizeof text, "frames %d: mean %.2f ms, median %.2f ms, min %.2f ms, %.1f fps",
                count(), mean(), median(), min(), fps());
  return text;
}

}  // namespace camctl::view
