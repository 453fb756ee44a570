#include "ProgressBar.h"

#include <unistd.h>

#include <algorithm>
#include <string>

namespace camctl::ar {

ProgressBar::ProgressBar(long total, bool enabled)
    : _total(total), _active(enabled && ::isatty(STDERR_FILENO)) {
  _start = _lastDraw = std::chrono::steady_clock::now();
}

ProgressBar::~ProgressBar() {
  finish();
}

void ProgressBar::update(long done) {
  if (!_active) return;
  const auto now = std::chrono::steady_clock::now();
  if (_drawn && now - _lastDraw < std::chrono::milliseconds(100)) return;
  _lastDraw = now;
  const double seconds = std::chrono::duration<double>(now - _start).count();
  const double rate = seconds > 0.0 ? done / seconds : 0.0;
  constexpr int kWidth = 30;
  std::string bar;
  char tail[96];
  if (_total > 0) {
    const double fraction = std::clamp(double(done) / double(_total), 0.0, 1.0);
    const int filled = static_cast<int>(fraction * kWidth);
    bar = std::string("[").append(filled, '#').append(kWidth - filled, '.').append("]");
    const long eta = rate > 0.0 ? static_cast<long>((_total - done) / rate + 0.5) : 0;
    std::snprintf(tail, sizeof tail, " %3d%% %ld/%ld frames  %.1f fps  ETA %ld:%02ld",
                  static_cast<int>(fraction * 100.0), done, _total, rate, eta / 60, eta % 60);
  } else {
    std::snprintf(tail, sizeof tail, "%ld frames  %.1f fps", done, rate);
  }
  std::fprintf(stderr, "\r%s%s\033[K", bar.c_str(), tail);
  std::fflush(stderr);
  _drawn = true;
}

void ProgressBar::finish() {
  if (_active && _drawn) {
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
  }
  _drawn = false;
}

}  // namespace camctl::ar
