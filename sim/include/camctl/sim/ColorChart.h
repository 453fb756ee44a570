#pragma once
// The reference colors of a physical color chart (ColorChecker 24, ColorChecker Passport,
// Digital ColorChecker SG, …) read from a CGATS file such as Debian argyll-ref's
// /usr/share/color/argyll/ref/ColorChecker.cie. The published values are relative to D50
// (ICC's PCS); camctl works in D65 Lab (ch. 5 §2), so every patch also carries its
// Bradford-adapted D65 Lab value (camctl/sim/ChromaticAdaptation.h).
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "camctl/sim/CgatsTable.h"

namespace camctl {

struct ChartPatch {
  std::string id;          // SAMPLE_LOC when the file has it ("A01"), else SAMPLE_ID
  Eigen::Vector3d labD50;  // as published (or computed from XYZ with the D50 white)
  Eigen::Vector3d labD65;  // Bradford-adapted to D65: what camctl calls the patch's Lab
};

class ColorChart {
 public:
  ColorChart() = default;
  // Patch names come from SAMPLE_LOC if present, else SAMPLE_ID. Colors come from
  // LAB_L/LAB_A/LAB_B if present, else from XYZ_X/XYZ_Y/XYZ_Z (in percent, Y of the
  // perfect diffuser = 100, relative to D50). Throws camctl::Error naming the file and
  // line for a missing field, a bad number or an empty chart.
  static ColorChart fromCgats(const CgatsTable& table);
  static ColorChart read(const std::string& path);

  const std::string& name() const { return _name; }
  std::span<const ChartPatch> patches() const { return _patches; }
  std::size_t size() const { return _patches.size(); }
  const ChartPatch& patch(std::size_t i) const { return _patches.at(i); }
  // The patch called `id`; throws camctl::Error when there is none.
  const ChartPatch& patch(const std::string& id) const;

 private:
  std::string _name;
  std::vector<ChartPatch> _patches;
};

}  // namespace camctl
