// Fuzzes CgatsTable::parse (CGATS .cie/.ti3 text) and the accessors a chart reader uses on
// every cell; camctl::Error is the only failure allowed.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "camctl/Error.h"
#include "camctl/sim/CgatsTable.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const camctl::CgatsTable table = camctl::CgatsTable::parse(text, "<fuzz>");
    table.keyword("DESCRIPTOR");
    for (std::size_t row = 0; row < table.rowCount(); ++row) {
      table.lineOf(row);
      for (const std::string& field : table.fields()) {
        try {
          table.number(row, field);
        } catch (const camctl::Error&) {
        }
      }
    }
  } catch (const camctl::Error&) {
  }
  return 0;
}
