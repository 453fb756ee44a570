#pragma once
// Frame time statistics for --stats and bench_view: mean, median and minimum of the
// per-frame wall times, and the frame rate the mean corresponds to.
#include <string>
#include <vector>

namespace camctl::view {

class FrameStats {
 public:
  void add(double milliseconds) { _times.push_back(milliseconds); }
  int count() const { return static_cast<int>(_times.size()); }
  double mean() const;
  double median() const;
  double min() const;
  double fps() const;  // 1000 / mean
  // "frames 10: mean 2.31 ms, median 2.20 ms, min 2.05 ms, 432.9 fps"
  std::string summary() const;

 private:
  std::vector<double> _times;
};

}  // namespace camctl::view
