// Fuzzes MarkerCard::parse (card.json): camctl::Error or a card; anything else surfaces.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "camctl/Error.h"
#include "common/MarkerCard.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const camctl::common::MarkerCard card = camctl::common::MarkerCard::parse(text, "card.json");
    card.digitalLab();
    card.toJson();
  } catch (const camctl::Error&) {
  }
  return 0;
}
