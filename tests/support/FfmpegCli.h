#pragma once
// Debian's ffmpeg and ffprobe programs (the ffmpeg package, scripts/install-deps.sh) for the
// video tests: they make the clips at test time (an audio track, a variable frame rate,
// MJPEG, PCM audio) and probe what camctl wrote, independently of its own reader.
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "TestFiles.h"
#include "ToolProcess.h"

namespace camctl_test {

// `name` found on PATH; empty when missing.
inline std::string findProgram(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream folders(path ? path : "/usr/bin:/bin");
  for (std::string folder; std::getline(folders, folder, ':');) {
    const std::filesystem::path candidate = std::filesystem::path(folder) / name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return {};
}

// ffmpeg -y with only errors on stderr; status 0 on success.
inline ToolResult runFfmpeg(const std::vector<std::string>& args,
                            const std::filesystem::path& logs) {
  std::vector<std::string> all{"-hide_banner", "-loglevel", "error", "-nostdin", "-y"};
  all.insert(all.end(), args.begin(), args.end());
  return runTool(findProgram("ffmpeg"), all, logs);
}

// ffprobe's `entries` (e.g. "stream=codec_name,nb_read_packets") of the stream `select`
// (e.g. "a:0") of `file`, packets counted; empty when the file has no such stream.
inline std::map<std::string, std::string> ffprobe(const std::filesystem::path& file,
                                                  const std::string& select,
                                                  const std::string& entries,
                                                  const std::filesystem::path& logs) {
  const ToolResult result =
      runTool(findProgram("ffprobe"),
              {"-v", "error", "-select_streams", select, "-count_packets", "-show_entries", entries,
               "-of", "default=noprint_wrappers=1", file.string()},
              logs);
  std::map<std::string, std::string> values;
  std::istringstream lines(result.out);
  for (std::string line; std::getline(lines, line);)
    if (const auto equals = line.find('='); equals != std::string::npos)
      values[line.substr(0, equals)] = line.substr(equals + 1);
  return values;
}

// Copies the MJPEG .avi `clip` to `corrupt` with frame `frame`'s JPEG data destroyed (the
// payload of its '00dc' chunk after 'movi' overwritten); false when the clip has no such
// frame.
inline bool corruptAviFrame(const std::filesystem::path& clip, const std::filesystem::path& corrupt,
                            int frame) {
  std::string bytes = readText(clip);
  std::size_t at = bytes.find("movi");
  for (int chunk = 0; chunk <= frame && at != std::string::npos; ++chunk)
    at = bytes.find("00dc", at + 1);
  if (at == std::string::npos || at + 8 > bytes.size()) return false;
  std::uint32_t size = 0;
  for (int i = 3; i >= 0; --i) size = size << 8 | static_cast<unsigned char>(bytes[at + 4 + i]);
  if (at + 8 + size >= bytes.size()) return false;
  std::fill_n(bytes.begin() + static_cast<std::ptrdiff_t>(at + 8), size, '\x55');
  std::ofstream(corrupt, std::ios::binary) << bytes;
  return true;
}

}  // namespace camctl_test
