#pragma once
// Where camctl-balance and camctl-viewer get color correspondences: pixel positions in
// a source and a target image (PAIRS.csv, sampled with a neighbourhood average), explicit
// sRGB or Lab color pairs (COLORS.csv), or a registered reference image (optionally
// masked). All give CIE Lab correspondences (camctl::ColorCorrespondence) for
// camctl::ColorField or camctl::AffineColorMap.
//
// CSV conventions of both files: one correspondence per line, comma-separated numbers with
// blanks around them allowed; blank lines and lines starting with '#' are skipped; the
// first other line may be a header (it is one when its first field is not a number). A
// line that repeats an earlier one exactly is an error ("duplicates line N"), and so is a
// source given a different target than on an earlier line ("conflicts with line N"):
// both are mistakes in a hand-made or exported list, and the solve would silently average
// them. Errors read "NAME:LINE: what is wrong".
#include <filesystem>
#include <string_view>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "camctl/color/ColorCorrespondence.h"

namespace camctl::common {

// COLORS.csv: "sr,sg,sb,tr,tg,tb", encoded sRGB in [0, 255] (fractions allowed) — the
// default, and what the header "sr,sg,sb,tr,tg,tb" says — or, after the header
// "sL,sa,sb,tL,ta,tb", CIE Lab (D65) with L in [0, 100] and a, b in [-128, 128]. Lab
// colors outside the sRGB gamut are accepted (results beyond the gamut are clamped when
// the image is written). Throws camctl::Error for an unknown header, a line without
// exactly six fields, a field that is not a finite number, a value outside its range,
// duplicates, conflicts, and text without any correspondence.
std::vector<camctl::ColorCorrespondence> parseColors(std::string_view text,
                                                     std::string_view sourceName);
// Reads and parses a file; throws camctl::Error naming it when it cannot be read.
std::vector<camctl::ColorCorrespondence> readColorsFile(const std::filesystem::path& path);

// One line of PAIRS.csv: a pixel of the source and the pixel of the target showing the
// same surface (column x, row y, 0-based from the top-left corner).
struct PixelPair {
  int sourceX = 0, sourceY = 0, targetX = 0, targetY = 0;
  int line = 0;  // in the file, for error messages
};

// PAIRS.csv: "sx,sy,tx,ty", whole non-negative numbers. Throws camctl::Error for lines
// without four whole numbers, duplicates, conflicts (one source position, two targets) and
// text without any pair.
std::vector<PixelPair> parsePixelPairs(std::string_view text, std::string_view sourceName);
std::vector<PixelPair> readPixelPairsFile(const std::filesystem::path& path);

// The correspondences of `pairs` between two 8-bit BGR images: each color is the mean
// encoded sRGB of the window × window neighbourhood around the position (clipped to the
// image at its border), converted to Lab. Throws camctl::Error("PAIRS:LINE: ...") for a
// position outside its image and for an even or non-positive window.
std::vector<camctl::ColorCorrespondence> samplePixelPairs(const cv::Mat& source,
                                                          const cv::Mat& target,
                                                          const std::vector<PixelPair>& pairs,
                                                          int window, std::string_view pairsName);

// Correspondences from two registered 8-bit BGR images of the same size: the pixels of
// `source` (where `mask`, 8-bit gray of the same size or empty, is non-zero) are grouped
// by their color quantized to 16 levels per channel; each group gives one correspondence
// from the mean source color to the mean `reference` color of the same pixels. The
// `samples` groups with the most pixels are used (groups of fewer than 4 pixels never).
// Throws camctl::Error for mismatched sizes or a mask that selects no usable pixels.
std::vector<camctl::ColorCorrespondence> sampleReference(const cv::Mat& source,
                                                         const cv::Mat& reference,
                                                         const cv::Mat& mask, int samples);

}  // namespace camctl::common
