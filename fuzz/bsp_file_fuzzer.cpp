// Fuzzes BspFile::problem (Quake 3 .bsp validation) on a stream: it must answer, in bounded
// memory, with a problem or none; any exception, crash or UB surfaces.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "osgCamCtl/levels/BspFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  osgCamCtl::BspFile::problem(in);
  return 0;
}
