#pragma once
// Progress on stderr, redrawn in place and drawn only when the stream is a terminal (so
// logs and the tests' captured stderr hold only the one-line errors). Two forms:
//   update(stage, fraction)  "spheres    [#######.............]  35%", redrawn when the
//                            percentage changes, each stage on its own line (camctl-roadmap);
//   count(done, total)       "[#######.............]  35% 12/34 frames  30.1 fps  ETA 0:01",
//                            at most ten redraws a second, rate and ETA since construction;
//                            total ≤ 0: unknown, no bar and no ETA (camctl-ar).
#include <chrono>
#include <cstdio>
#include <string>
#include <string_view>

namespace camctl::common {

class ProgressBar {
 public:
  static constexpr int kWidth = 40;

  // Draws to `stream` if `wanted` and the stream is a terminal, else stays silent.
  explicit ProgressBar(bool wanted = true, std::FILE* stream = stderr);
  ~ProgressBar();  // ends the line if anything was drawn
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  bool enabled() const { return _enabled; }
  // fraction in [0, 1] of the named stage.
  void update(std::string_view stage, float fraction);
  // `done` of `total` frames.
  void count(long done, long total);
  // Ends the current line (e.g. before a summary or an error message).
  void finish();
  // Erases the current line instead.
  void clear();

 private:
  static std::string bar(double fraction);
  void draw(const std::string& line);

  std::FILE* _stream;
  bool _enabled;
  bool _drawn = false;
  std::string _stage;
  int _percent = -1;
  std::chrono::steady_clock::time_point _start, _lastDraw;
};

}  // namespace camctl::common
