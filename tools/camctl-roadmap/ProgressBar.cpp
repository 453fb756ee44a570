#include "ProgressBar.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace camctl::roadmap {

ProgressBar::ProgressBar(std::FILE* stream, bool force)
    : _stream(stream), _enabled(force || ::isatty(::fileno(stream)) == 1) {}

ProgressBar::~ProgressBar() {
  finish();
}

void ProgressBar::update(std::string_view stage, float fraction) {
  if (!_enabled) return;
  const float f = std::isnan(fraction) ? 0.0f : std::clamp(fraction, 0.0f, 1.0f);
  const int percent = static_cast<int>(std::floor(f * 100.0f));
  if (stage == _stage && percent == _percent) return;
  if (stage != _stage && _drawn) std::fputc('\n', _stream);  // each stage keeps its line
  _stage = stage;
  _percent = percent;
  const int filled = percent * kWidth / 100;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(kWidth - filled), '.');
  std::fprintf(_stream, "\r%-10.*s [%s] %3d%%", static_cast<int>(_stage.size()), _stage.data(),
               bar.c_str(), percent);
  std::fflush(_stream);
  _drawn = true;
}

void ProgressBar::finish() {
  if (!_drawn) return;
  std::fputc('\n', _stream);
  std::fflush(_stream);
  _drawn = false;
  _stage.clear();
  _percent = -1;
}

}  // namespace camctl::roadmap
