#include "camctl/sim/ColorChart.h"

#include "camctl/Error.h"
#include "camctl/sim/ChromaticAdaptation.h"

namespace camctl {

ColorChart ColorChart::fromCgats(const CgatsTable& table) {
  const char* idField = table.hasField("SAMPLE_LOC")  ? "SAMPLE_LOC"
                        : table.hasField("SAMPLE_ID") ? "SAMPLE_ID"
                                                      : nullptr;
  if (idField == nullptr) {
    throw Error(table.source() + ": the data format has neither SAMPLE_LOC nor SAMPLE_ID");
  }
  const bool hasLab = table.hasField("LAB_L") && table.hasField("LAB_A") && table.hasField("LAB_B");
  const bool hasXyz = table.hasField("XYZ_X") && table.hasField("XYZ_Y") && table.hasField("XYZ_Z");
  if (!hasLab && !hasXyz) {
    throw Error(table.source() +
                ": the data format has neither LAB_L/LAB_A/LAB_B nor XYZ_X/XYZ_Y/XYZ_Z");
  }
  if (table.rowCount() == 0) throw Error(table.source() + ": the chart holds no patches");
  ColorChart chart;
  chart._name = table.keyword("DESCRIPTOR").value_or(table.source());
  for (std::size_t row = 0; row < table.rowCount(); ++row) {
    ChartPatch patch;
    patch.id = table.text(row, idField);
    if (hasLab) {
      patch.labD50 = Eigen::Vector3d(table.number(row, "LAB_L"), table.number(row, "LAB_A"),
                                     table.number(row, "LAB_B"));
    } else {
      const Eigen::Vector3d xyz(table.number(row, "XYZ_X"), table.number(row, "XYZ_Y"),
                                table.number(row, "XYZ_Z"));
      patch.labD50 = xyzD50ToLab(xyz / 100.0);
    }
    patch.labD65 = adaptLabD50ToD65(patch.labD50);
    chart._patches.push_back(std::move(patch));
  }
  return chart;
}

ColorChart ColorChart::read(const std::string& path) {
  return fromCgats(CgatsTable::read(path));
}

const ChartPatch& ColorChart::patch(const std::string& id) const {
  for (const ChartPatch& p : _patches) {
    if (p.id == id) return p;
  }
  throw Error(_name + ": no patch " + id);
}

}  // namespace camctl
