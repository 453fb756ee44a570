#pragma once
// The build progress of camctl-roadmap on stderr: "spheres    [#######.............]  35%",
// redrawn in place when the percentage changes, only when stderr is a terminal (so logs and
// the tests' captured stderr hold only the one-line errors).
#include <cstdio>
#include <string>
#include <string_view>

namespace camctl::roadmap {

class ProgressBar {
 public:
  static constexpr int kWidth = 40;

  // Draws to `stream` if it is a terminal (or `force`), else stays silent.
  explicit ProgressBar(std::FILE* stream = stderr, bool force = false);
  ~ProgressBar();  // ends the line if anything was drawn
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  bool enabled() const { return _enabled; }
  // fraction in [0, 1] of the named stage.
  void update(std::string_view stage, float fraction);
  // Ends the current line (e.g. before a summary or an error message).
  void finish();

 private:
  std::FILE* _stream;
  bool _enabled;
  bool _drawn = false;
  std::string _stage;
  int _percent = -1;
};

}  // namespace camctl::roadmap
