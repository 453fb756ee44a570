// Fuzzes CameraPath::parseAnimationPath (osgviewer's recorded camera paths) and samples the
// path it reads; camctl::Error is the only failure allowed.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "camctl/Error.h"
#include "common/CameraPath.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const auto path = camctl::view::CameraPath::animation(
        camctl::view::CameraPath::parseAnimationPath(in, "<fuzz>"));
    for (int frame = 0; frame < 3; ++frame) path.viewMatrix(frame, 3);
  } catch (const camctl::Error&) {
  }
  return 0;
}
