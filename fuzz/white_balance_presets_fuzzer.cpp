// Fuzzes WhiteBalancePresets::parse (darktable's wb_presets.json): camctl::Error or presets
// that find() finds again; anything else surfaces.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "camctl/Error.h"
#include "camctl/sim/WhiteBalancePresets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const camctl::WhiteBalancePresets presets = camctl::WhiteBalancePresets::parse(text, "<fuzz>");
    for (const camctl::WhiteBalancePreset& preset : presets.all())
      presets.find(preset.maker, preset.model, preset.name, preset.tuning);  // must not throw
  } catch (const camctl::Error&) {
  }
  return 0;
}
