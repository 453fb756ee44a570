#include "common/StereoOptions.h"

#include <filesystem>

namespace camctl::view {

std::string StereoOptions::eyeOutput(const std::string& output, bool left) {
  const std::filesystem::path path(output);
  std::filesystem::path name = path.stem();
  name += left ? "-left" : "-right";
  name += path.extension();
  return (path.parent_path() / name).string();
}

}  // namespace camctl::view
