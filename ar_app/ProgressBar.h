#pragma once
// A one-line progress bar with rate and ETA on stderr, drawn only when stderr is a
// terminal (so logs and test captures stay clean).
#include <chrono>
#include <cstdio>

namespace camctl::ar {

class ProgressBar {
 public:
  // `total` ≤ 0: unknown (no percentage, no ETA). `enabled` false: never draws.
  ProgressBar(long total, bool enabled);
  ~ProgressBar();
  void update(long done);
  // Clears the line.
  void finish();
  bool active() const { return _active; }

 private:
  long _total;
  bool _active;
  bool _drawn = false;
  std::chrono::steady_clock::time_point _start, _lastDraw;
};

}  // namespace camctl::ar
