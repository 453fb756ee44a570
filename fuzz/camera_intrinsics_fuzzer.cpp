// Fuzzes CameraIntrinsics::parseOpenCv (OpenCV FileStorage YAML/XML/JSON, read from
// memory): camctl::Error or intrinsics; anything else surfaces.
#include <cstddef>
#include <cstdint>
#include <string>

#include "camctl/Error.h"
#include "common/CameraIntrinsics.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    camctl::common::CameraIntrinsics::parseOpenCv(text, "<fuzz>", 640, 480);
  } catch (const camctl::Error&) {
  }
  return 0;
}
