#pragma once
// What VideoFileReader and VideoFileWriter share about FFmpeg's C libraries: its error
// codes as text, a quiet log (the programs print one line of their own per error, naming
// the file), fourcc codes as text.
extern "C" {
#include <libavutil/error.h>
#include <libavutil/log.h>
}

#include <cstdint>
#include <mutex>
#include <string>

namespace camctl::common::ffmpeg {

inline std::string errorText(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

// FFmpeg logs to stderr by default (x264's banner, a decoder's complaint about a corrupt
// frame); the callers report what matters themselves.
inline void quietLog() {
  static std::once_flag once;
  std::call_once(once, [] { av_log_set_level(AV_LOG_QUIET); });
}

inline std::string fourcc(std::uint32_t tag) {
  std::string text;
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((tag >> (8 * i)) & 0xff);
    text += c >= 32 && c < 127 ? c : '?';
  }
  return text;
}

}  // namespace camctl::common::ffmpeg
