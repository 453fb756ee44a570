#pragma once
// Where camctl-balance gets its color references: a PAIRS.csv file of explicit sRGB pairs,
// or a reference image of the same scene (optionally masked). Both give CIE Lab
// correspondences (camctl::ColorCorrespondence) for camctl::ColorField.
#include <filesystem>
#include <string_view>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "camctl/color/ColorCorrespondence.h"

namespace camctl::balance {

// Parses CSV text: one correspondence per line, "sr,sg,sb,tr,tg,tb", encoded sRGB in
// [0, 255] (fractions allowed), blanks around fields allowed; blank lines and lines
// starting with '#' are skipped, and the first other line may be a header (it is taken as
// one when its first field is not a number). Throws camctl::Error("NAME:LINE: ...") for a
// line without exactly six fields, a field that is not a finite number, a value outside
// [0, 255], and for text without any correspondence.
std::vector<camctl::ColorCorrespondence> parsePairs(std::string_view text,
                                                    std::string_view sourceName);
// Reads and parses a file; throws camctl::Error naming it when it cannot be read.
std::vector<camctl::ColorCorrespondence> readPairsFile(const std::filesystem::path& path);

// Correspondences from two registered 8-bit BGR images of the same size: the pixels of
// `source` (where `mask`, 8-bit gray of the same size or empty, is non-zero) are grouped
// by their color quantized to 16 levels per channel; each group gives one correspondence
// from the mean source color to the mean `reference` color of the same pixels. The
// `samples` groups with the most pixels are used (groups of fewer than 4 pixels never).
// Throws camctl::Error for mismatched sizes or a mask that selects no usable pixels.
std::vector<camctl::ColorCorrespondence> sampleReference(const cv::Mat& source,
                                                         const cv::Mat& reference,
                                                         const cv::Mat& mask, int samples);

}  // namespace camctl::balance
