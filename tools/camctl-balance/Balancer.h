#pragma once
// The two evaluation paths of camctl-balance: the field (or its baked LUT) applied on the
// CPU through the core library, and the same through osgCamCtl::ColorBalancePass
// rendered headless (the image drawn as a full-screen textured quad under the pass).
#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "camctl/color/AffineColorMap.h"
#include "camctl/color/ColorField.h"
#include "camctl/color/ColorLut3d.h"

namespace camctl::balance {

// 8-bit BGR <-> interleaved RGB floats in [0, 1] (camctl/color/SrgbPixels.h layout);
// floats are rounded to the nearest 8-bit value.
std::vector<float> toSrgbFloats(const cv::Mat& bgr);
cv::Mat fromSrgbFloats(const std::vector<float>& rgb, int width, int height);

// `lut` on an 8-bit BGR image: ColorLut3d::applyToSrgb8 (fixed point, within 1/255 per
// channel of the float ColorLut3d::applyToSrgb, rounded).
cv::Mat applyLut(const cv::Mat& bgr, const camctl::ColorLut3d& lut);

// ColorField::applyToSrgb, or applyLut when `lut` is given.
cv::Mat balanceOnCpu(const cv::Mat& bgr, const camctl::ColorField& field, double blend,
                     const camctl::ColorLut3d* lut);

// The affine map (Lab, Appendix A) blended along its displacement, e + blend·(A e + t − e),
// as an unclamped sRGB transform (what a LUT tabulates).
camctl::SrgbTransform blendedTransform(const camctl::AffineColorMap& map, double blend);
// The affine map on the CPU, or through `lut` when given.
cv::Mat balanceOnCpu(const cv::Mat& bgr, const camctl::AffineColorMap& map, double blend,
                     const camctl::ColorLut3d* lut);

// ColorBalancePass in Field mode, or Lut3d mode with lutSize³ nodes.
cv::Mat balanceOnGpu(const cv::Mat& bgr, const camctl::ColorField& field, double blend,
                     std::optional<int> lutSize);

}  // namespace camctl::balance
