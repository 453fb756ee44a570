// Fuzzes the correspondence CSV parsers (COLORS.csv and PAIRS.csv) on the same text: each
// gives camctl::Error or its correspondences; anything else surfaces.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "camctl/Error.h"
#include "common/CorrespondenceFiles.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    camctl::common::parseColors(text, "<fuzz>");
  } catch (const camctl::Error&) {
  }
  try {
    camctl::common::parsePixelPairs(text, "<fuzz>");
  } catch (const camctl::Error&) {
  }
  return 0;
}
