#include "common/ProgressBar.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace camctl::common {

ProgressBar::ProgressBar(bool wanted, std::FILE* stream, std::chrono::milliseconds logInterval)
    : _stream(stream),
      _enabled(wanted),
      _terminal(wanted && ::isatty(::fileno(stream)) == 1),
      _logInterval(logInterval) {
  _start = _lastDraw = _stageStart = _lastLog = std::chrono::steady_clock::now();
}

std::string ProgressBar::clock(double seconds) {
  const long s = static_cast<long>(std::max(0.0, seconds) + 0.5);
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

void ProgressBar::log(const std::string& what, double fraction, double stageSeconds) {
  const auto now = std::chrono::steady_clock::now();
  if (now - _lastLog < _logInterval) return;
  _lastLog = now;
  const double elapsed = std::chrono::duration<double>(now - _start).count();
  // ETA: the stage's rate so far (stages differ too much to share one).
  if (fraction < 0.0) {  // unknown total: no percentage, no ETA
    std::fprintf(_stream, "%s (elapsed %s)\n", what.c_str(), clock(elapsed).c_str());
    std::fflush(_stream);
    return;
  }
  // A stage that has just begun says nothing about its rate yet.
  std::string eta = "?";
  if (fraction > 0.0 && stageSeconds >= 0.2)
    eta = clock(stageSeconds * (1.0 - fraction) / fraction);
  std::fprintf(_stream, "%s %3d%% (elapsed %s, ETA %s)\n", what.c_str(),
               static_cast<int>(std::floor(fraction * 100.0)), clock(elapsed).c_str(), eta.c_str());
  std::fflush(_stream);
}

ProgressBar::~ProgressBar() {
  finish();
}

std::string ProgressBar::bar(double fraction) {
  const int filled = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * kWidth);
  return std::string("[").append(filled, '#').append(kWidth - filled, '.').append("]");
}

void ProgressBar::draw(const std::string& line) {
  std::fprintf(_stream, "\r%s\033[K", line.c_str());
  std::fflush(_stream);
  _drawn = true;
}

void ProgressBar::update(std::string_view stage, float fraction) {
  if (!_enabled) return;
  const float f = std::isnan(fraction) ? 0.0f : std::clamp(fraction, 0.0f, 1.0f);
  if (!_terminal) {
    const auto now = std::chrono::steady_clock::now();
    if (stage != _stage) _stage = stage, _stageStart = now;
    log(_stage, f, std::chrono::duration<double>(now - _stageStart).count());
    return;
  }
  const int percent = static_cast<int>(std::floor(f * 100.0f));
  if (stage == _stage && percent == _percent) return;
  if (stage != _stage && _drawn) std::fputc('\n', _stream);  // each stage keeps its line
  _stage = stage;
  _percent = percent;
  char line[128];
  std::snprintf(line, sizeof line, "%-10.*s %s %3d%%", static_cast<int>(_stage.size()),
                _stage.data(), bar(percent / 100.0).c_str(), percent);
  draw(line);
}

void ProgressBar::count(long done, long total) {
  if (!_enabled) return;
  const auto now = std::chrono::steady_clock::now();
  if (!_terminal) {
    const double seconds = std::chrono::duration<double>(now - _start).count();
    char frames[64];
    if (total > 0)
      std::snprintf(frames, sizeof frames, "%ld/%ld frames", done, total);
    else
      std::snprintf(frames, sizeof frames, "%ld frames", done);
    log(frames, total > 0 ? std::clamp(double(done) / double(total), 0.0, 1.0) : -1.0, seconds);
    return;
  }
  if (_drawn && now - _lastDraw < std::chrono::milliseconds(100)) return;
  _lastDraw = now;
  const double seconds = std::chrono::duration<double>(now - _start).count();
  const double rate = seconds > 0.0 ? done / seconds : 0.0;
  char line[160];
  if (total > 0) {
    const double fraction = std::clamp(double(done) / double(total), 0.0, 1.0);
    const long eta = rate > 0.0 ? static_cast<long>((total - done) / rate + 0.5) : 0;
    std::snprintf(line, sizeof line, "%s %3d%% %ld/%ld frames  %.1f fps  ETA %ld:%02ld",
                  bar(fraction).c_str(), static_cast<int>(fraction * 100.0), done, total, rate,
                  eta / 60, eta % 60);
  } else {
    std::snprintf(line, sizeof line, "%ld frames  %.1f fps", done, rate);
  }
  draw(line);
}

void ProgressBar::finish() {
  if (!_drawn) return;
  std::fputc('\n', _stream);
  std::fflush(_stream);
  _drawn = false;
  _stage.clear();
  _percent = -1;
}

void ProgressBar::clear() {
  if (!_drawn) return;
  std::fprintf(_stream, "\r\033[K");
  std::fflush(_stream);
  _drawn = false;
  _stage.clear();
  _percent = -1;
}

}  // namespace camctl::common
