// Fuzzes parseCube (.cube 3D LUT text): camctl::Error or a LUT that formats and parses
// back to itself; anything else surfaces.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "camctl/Error.h"
#include "camctl/color/CubeFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const camctl::ColorLut3d lut = camctl::parseCube(text, "<fuzz>");
    if (!(camctl::parseCube(camctl::formatCube(lut), "<formatted>") == lut)) std::abort();
  } catch (const camctl::Error&) {
  }
  return 0;
}
