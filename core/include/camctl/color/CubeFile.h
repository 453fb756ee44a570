#pragma once
// The Adobe / DaVinci Resolve ".cube" 3D LUT text format (Adobe "Cube LUT Specification"
// 1.0): optional TITLE "…", LUT_3D_SIZE N, DOMAIN_MIN r g b, DOMAIN_MAX r g b, then N³
// lines "r g b" with red varying fastest; '#' starts a comment line. Read by ffmpeg's
// lut3d filter, OpenColorIO and editors.
#include <filesystem>
#include <string>
#include <string_view>

#include "camctl/color/ColorLut3d.h"

namespace camctl {

// The text of a .cube file. Numbers are written in the shortest fixed-point form that
// reads back to the same float, so a round trip is exact.
std::string formatCube(const ColorLut3d& lut, std::string_view title = {});

// Parses .cube text; `sourceName` names the input in error messages ("name:line: …").
// Throws camctl::Error for: a 1D LUT (LUT_1D_SIZE), a missing, repeated or out-of-range
// LUT_3D_SIZE, unknown keywords, keywords after the table, a data line without exactly
// three finite numbers, a malformed or empty domain, and a table with more or fewer than
// N³ lines. Resolve's LUT_3D_INPUT_RANGE lo hi is accepted as a domain.
ColorLut3d parseCube(std::string_view text, std::string_view sourceName = "<.cube text>");

// Writes atomically: the text goes to a temporary file next to `path`, which is renamed
// onto `path` only once it is completely written, so readers never see half a LUT and a
// failure leaves no partial file. Throws camctl::Error naming the path on failure.
void writeCubeFile(const std::filesystem::path& path, const ColorLut3d& lut,
                   std::string_view title = {});
// Throws camctl::Error naming the path when it cannot be read or is malformed.
ColorLut3d readCubeFile(const std::filesystem::path& path);

}  // namespace camctl
