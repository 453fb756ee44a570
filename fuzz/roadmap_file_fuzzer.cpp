// Fuzzes RoadmapFile::decode (.camroadmap). Hostile bytes must give camctl::Error or a
// roadmap; anything else (another exception, a crash, UB, a huge allocation) surfaces.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <vector>

#include "camctl/Error.h"
#include "camctl/planning/RoadmapFile.h"

namespace {

// The input as a file body with a correct size field and checksum, so that mutations reach
// the parser behind the checksum instead of all failing at it.
std::vector<std::uint8_t> sealed(std::span<const std::uint8_t> body) {
  std::vector<std::uint8_t> bytes(body.begin(), body.end());
  const std::uint64_t total = bytes.size() + 4;
  if (bytes.size() >= 20)
    for (int k = 0; k < 8; ++k) bytes[12 + k] = static_cast<std::uint8_t>(total >> (8 * k));
  const std::uint32_t crc = camctl::crc32(bytes);
  for (int k = 0; k < 4; ++k) bytes.push_back(static_cast<std::uint8_t>(crc >> (8 * k)));
  return bytes;
}

void decode(std::span<const std::uint8_t> bytes) {
  try {
    const camctl::Roadmap roadmap = camctl::RoadmapFile::decode(bytes, "<fuzz>");
    // What was read must write and read back to the same roadmap.
    const std::vector<std::uint8_t> again = camctl::RoadmapFile::encode(roadmap);
    if (!(camctl::RoadmapFile::decode(again, "<re-encoded>") == roadmap)) std::abort();
  } catch (const camctl::Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  decode(bytes);
  decode(sealed(bytes));
  return 0;
}
