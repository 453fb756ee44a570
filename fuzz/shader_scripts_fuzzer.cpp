// Fuzzes ShaderScripts::parse (Quake 3 shader scripts, scripts/*.shader): it must read any
// text, garbage included, in bounded time and memory, without an exception or a crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "osgCamCtl/levels/ShaderScripts.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  osgCamCtl::ShaderScripts scripts;
  scripts.parse(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
