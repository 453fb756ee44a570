#pragma once
// Progress on stderr. On a terminal, a bar redrawn in place. Elsewhere (a log, CI, a pipe),
// a plain line every kLogInterval — "spheres 35% (elapsed 0:05, ETA 0:09)" — and nothing
// for a run shorter than that (so the tests' captured stderr of quick runs holds only the
// one-line errors). Two forms:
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

  static constexpr std::chrono::milliseconds kLogInterval{5000};

  // Reports to `stream` if `wanted`: a bar on a terminal, else a plain line every
  // `logInterval` (the first one a whole interval after construction).
  explicit ProgressBar(bool wanted = true, std::FILE* stream = stderr,
                       std::chrono::milliseconds logInterval = kLogInterval);
  ~ProgressBar();  // ends the line if anything was drawn
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  bool enabled() const { return _enabled; }
  bool terminal() const { return _terminal; }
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
  static std::string clock(double seconds);  // "m:ss"
  void draw(const std::string& line);
  // The plain line of a non-terminal, at most every _logInterval.
  void log(const std::string& what, double fraction, double stageSeconds);

  std::FILE* _stream;
  bool _enabled;
  bool _terminal;
  std::chrono::milliseconds _logInterval;
  std::chrono::steady_clock::time_point _stageStart, _lastLog;
  bool _drawn = false;
  std::string _stage;
  int _percent = -1;
  std::chrono::steady_clock::time_point _start, _lastDraw;
};

}  // namespace camctl::common
